// The ANSYS element catalog (names, node counts and physics from the MAPDL element reference).
#include "parser/cdb/element_types.hpp"

#include <array>

#include <fmt/format.h>

namespace valsalva::cdb {

namespace {
using T = Topology;
using I = ElementInfo;
// Translated by shape: every 3-D brick, tetrahedron and 4-/8-node shell. The ANSYS degenerate forms
// of the 8-node bricks (tet K=L, M=N=O=P; prism K=L, O=P; pyramid M=N=O=P) and of the shells
// (triangle K=L) are common to the whole family, so one mapping serves every type of a shape.
constexpr std::array kCatalog = {
    // 8-node bricks.
    I{185, "SOLID185", T::Hex8, 8}, I{45, "SOLID45", T::Hex8, 8}, I{164, "SOLID164", T::Hex8, 8},
    I{46, "SOLID46", T::Hex8, 8, "layered structural brick"},
    I{190, "SOLSH190", T::Hex8, 8, "structural solid shell"},
    I{5, "SOLID5", T::Hex8, 8, "coupled-field brick"},
    I{65, "SOLID65", T::Hex8, 8, "reinforced-concrete brick"},
    I{69, "SOLID69", T::Hex8, 8, "thermal-electric brick"},
    I{70, "SOLID70", T::Hex8, 8, "thermal brick"},
    I{96, "SOLID96", T::Hex8, 8, "magnetic scalar brick"},
    I{97, "SOLID97", T::Hex8, 8, "magnetic brick"},
    I{278, "SOLID278", T::Hex8, 8, "thermal brick"},
    I{30, "FLUID30", T::Hex8, 8, "acoustic fluid brick"},
    // 20-node bricks.
    I{186, "SOLID186", T::Hex20, 20}, I{95, "SOLID95", T::Hex20, 20},
    I{191, "SOLID191", T::Hex20, 20, "layered structural brick"},
    I{90, "SOLID90", T::Hex20, 20, "thermal brick"},
    I{279, "SOLID279", T::Hex20, 20, "thermal brick"},
    I{226, "SOLID226", T::Hex20, 20, "coupled-field brick"},
    I{122, "SOLID122", T::Hex20, 20, "electrostatic brick"},
    I{220, "FLUID220", T::Hex20, 20, "acoustic fluid brick"},
    // Tetrahedra.
    I{285, "SOLID285", T::Tet4, 4}, I{187, "SOLID187", T::Tet10, 10},
    I{92, "SOLID92", T::Tet10, 10}, I{168, "SOLID168", T::Tet10, 10},
    I{87, "SOLID87", T::Tet10, 10, "thermal tetrahedron"},
    I{98, "SOLID98", T::Tet10, 10, "coupled-field tetrahedron"},
    I{227, "SOLID227", T::Tet10, 10, "coupled-field tetrahedron"},
    I{123, "SOLID123", T::Tet10, 10, "electrostatic tetrahedron"},
    I{221, "FLUID221", T::Tet10, 10, "acoustic fluid tetrahedron"},
    // Shells (the thickness from SECDATA or real constants TK(I)..TK(L), see the translator).
    I{181, "SHELL181", T::Quad4, 4}, I{63, "SHELL63", T::Quad4, 4},
    I{163, "SHELL163", T::Quad4, 4}, I{43, "SHELL43", T::Quad4, 4},
    I{41, "SHELL41", T::Quad4, 4, "membrane shell, no bending stiffness"},
    I{57, "SHELL57", T::Quad4, 4, "thermal shell"},
    I{131, "SHELL131", T::Quad4, 4, "layered thermal shell"},
    I{281, "SHELL281", T::Quad8, 8}, I{93, "SHELL93", T::Quad8, 8},
    I{132, "SHELL132", T::Quad8, 8, "layered thermal shell"},
    // Skipped: no solid or shell shape (beams, links, axisymmetric shells, 2-D planes, points),
    // overlays on the faces of other elements (surface effect, contact, target), MESH200 (its
    // shape is a KEYOPT), SHELL91/99 (real constants start with the layer count, not a thickness).
    I{188, "BEAM188", T::Unsupported, 3}, I{189, "BEAM189", T::Unsupported, 4},
    I{180, "LINK180", T::Unsupported, 2}, I{8, "LINK8", T::Unsupported, 2},
    I{4, "BEAM4", T::Unsupported, 3}, I{161, "BEAM161", T::Unsupported, 3},
    I{91, "SHELL91", T::Unsupported, 8}, I{99, "SHELL99", T::Unsupported, 8},
    I{208, "SHELL208", T::Unsupported, 2}, I{209, "SHELL209", T::Unsupported, 3},
    I{200, "MESH200", T::Unsupported, 20}, I{152, "SURF152", T::Unsupported, 9},
    I{153, "SURF153", T::Unsupported, 3}, I{154, "SURF154", T::Unsupported, 8},
    I{156, "SURF156", T::Unsupported, 4}, I{169, "TARGE169", T::Unsupported, 3},
    I{170, "TARGE170", T::Unsupported, 8}, I{171, "CONTA171", T::Unsupported, 3},
    I{172, "CONTA172", T::Unsupported, 3}, I{173, "CONTA173", T::Unsupported, 4},
    I{174, "CONTA174", T::Unsupported, 8}, I{175, "CONTA175", T::Unsupported, 1},
    I{177, "CONTA177", T::Unsupported, 3}, I{178, "CONTA178", T::Unsupported, 2},
    I{21, "MASS21", T::Unsupported, 1}, I{14, "COMBIN14", T::Unsupported, 2},
    I{39, "COMBIN39", T::Unsupported, 2}, I{184, "MPC184", T::Unsupported, 3},
    I{182, "PLANE182", T::Unsupported, 4}, I{183, "PLANE183", T::Unsupported, 8},
    I{42, "PLANE42", T::Unsupported, 4}, I{55, "PLANE55", T::Unsupported, 4},
    I{77, "PLANE77", T::Unsupported, 8},
};
}  // namespace

const ElementInfo* element_info(int number) {
  for (const ElementInfo& e : kCatalog)
    if (e.number == number) return &e;
  return nullptr;
}

std::string element_name(int number) {
  if (const ElementInfo* e = element_info(number)) return std::string(e->name);
  return fmt::format("ELEMENT{}", number);
}

bool is_solid(Topology t) {
  return t == T::Hex8 || t == T::Hex20 || t == T::Tet4 || t == T::Tet10;
}
bool is_shell(Topology t) { return t == T::Quad4 || t == T::Quad8; }
bool is_quadratic(Topology t) { return t == T::Hex20 || t == T::Tet10 || t == T::Quad8; }

int corner_count(Topology t) {
  if (t == T::Hex8 || t == T::Hex20) return 8;
  return t == T::Unsupported ? 0 : 4;
}

std::string_view dyna_kind(Topology t) {
  if (t == T::Hex8 || t == T::Hex20) return "8-node solids";
  if (t == T::Tet4 || t == T::Tet10) return "4-node tetrahedra";
  return is_shell(t) ? "4-node shells" : "nothing";
}

std::string_view dyna_form(Topology t) {
  if (t == T::Hex8 || t == T::Hex20) return "*ELEMENT_SOLID n1..n8";
  if (t == T::Tet4 || t == T::Tet10) return "*ELEMENT_SOLID n1 n2 n3 n4 n4 n4 n4 n4";
  return is_shell(t) ? "*ELEMENT_SHELL n1..n4" : "nothing";
}

}  // namespace valsalva::cdb
