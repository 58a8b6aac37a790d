// The ANSYS element catalog the translator needs: element number -> name, node count, the shape it
// becomes in LS-DYNA (if any) and, for a type that is not a structural solid or shell, the physics
// ANSYS gives it. Keeping it one table means the reader's names, the translator's mapping and its
// warnings cannot disagree.
#pragma once

#include <string>
#include <string_view>

namespace valsalva::cdb {

/// How an ANSYS element maps onto *ELEMENT_SOLID / *ELEMENT_SHELL: by its shape, whatever its
/// physics (a mesh translator carries the mesh; the deck gives it its physics).
enum class Topology : unsigned char {
  Unsupported,  ///< skipped by the translator (beams, 2-D, surface effect, contact, mesh-only, ...)
  Hex8,         ///< I..P; tet, wedge and pyramid as repeated nodes
  Hex20,        ///< 8 corners I..P, then 12 mid-side nodes (dropped)
  Tet4,         ///< I, J, K, L
  Tet10,        ///< 4 corners I, J, K, L, then 6 mid-side nodes (dropped)
  Quad4,        ///< I, J, K, L; triangle with K = L
  Quad8,        ///< 4 corners, then 4 mid-side nodes (dropped)
};

struct ElementInfo {
  int number = 0;         ///< ANSYS element number, e.g. 185
  std::string_view name;  ///< e.g. "SOLID185"
  Topology topology = Topology::Unsupported;
  int max_nodes = 0;  ///< nodes of the full element (for the EBLOCK form without node counts)
  /// What the ANSYS element models where that is not a structural solid or shell, e.g. "thermal
  /// brick" for SOLID70; empty for structural types. A translated type with one is warned about.
  std::string_view physics = {};
};

/// Catalog entry for an element number, nullptr if we do not know it.
const ElementInfo* element_info(int number);

/// "SOLID185", or "ELEMENT<number>" for a number not in the catalog.
std::string element_name(int number);

/// True for Hex8/Hex20/Tet4/Tet10 (-> *ELEMENT_SOLID), false otherwise.
bool is_solid(Topology t);
/// True for Quad4/Quad8 (-> *ELEMENT_SHELL).
bool is_shell(Topology t);
/// True for Hex20/Tet10/Quad8, whose mid-side nodes are dropped.
bool is_quadratic(Topology t);
/// Corner nodes the translated element keeps: 8, 4 (tets, shells), 0 for Unsupported.
int corner_count(Topology t);
/// What a translated type becomes, in the plural: "8-node solids", "4-node tetrahedra", ...
std::string_view dyna_kind(Topology t);
/// Its LS-DYNA node list, e.g. "*ELEMENT_SOLID n1..n8".
std::string_view dyna_form(Topology t);

}  // namespace valsalva::cdb
