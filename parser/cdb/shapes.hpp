// Element shapes across the two conventions: ANSYS's degenerate orderings (SOLID185 tet I J K K
// M M M M, prism I J K K M N O O, pyramid I J K L M M M M) become LS-DYNA's repeated-node forms
// (tet n1 n2 n3 n4 n4 n4 n4 n4, wedge n1 n2 n3 n4 n5 n5 n6 n6, pyramid n1..n5 n5 n5 n5), quadratic
// elements keep their corners, and the faces of an LS-DYNA solid are listed with outward normals.
// The mapping depends on the shape only, so it is the same for every ANSYS type of that shape.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parser/cdb/element_types.hpp"
#include "parser/cdb/model.hpp"

namespace valsalva::cdb {

enum class SolidShape : unsigned char { Hex, Wedge, Pyramid, Tet, Irregular };
std::string_view shape_name(SolidShape s);

/// An LS-DYNA solid: 8 node ids and the shape its repeated nodes encode.
struct DynaSolid {
  std::array<Id, 8> n{};
  SolidShape shape = SolidShape::Hex;
};

/// The LS-DYNA form of an ANSYS solid from its node list in ANSYS order (mid-side nodes after the
/// corners are ignored). Returns nullopt and says why if a corner node is missing (0) or there are
/// too few nodes. A degenerate pattern that is neither an ANSYS nor an LS-DYNA form is kept as
/// written with shape Irregular.
std::optional<DynaSolid> dyna_solid(Topology t, const std::vector<Id>& ansys_nodes,
                                    std::string* why);

/// The LS-DYNA form of an ANSYS shell (4 corners; a triangle repeats K as L).
std::optional<std::array<Id, 4>> dyna_shell(Topology t, const std::vector<Id>& ansys_nodes,
                                            std::string* why);

/// The shape an LS-DYNA 8-node solid encodes by its repeated nodes.
SolidShape dyna_shape(const std::array<Id, 8>& n);

/// The faces of an LS-DYNA solid, each with its nodes ordered so that the right-hand rule gives the
/// outward normal of a positively oriented element; triangles repeat their third node.
std::vector<std::array<Id, 4>> dyna_faces(const DynaSolid& s);

}  // namespace valsalva::cdb
