// ANSYS element types translated by their shape: bricks, tetrahedra and shells of any physics
// (thermal, coupled-field, acoustic, ...) become LS-DYNA solids and shells with the same node
// mapping as the structural types, with one warning per non-structural type naming its physics.
#include <gtest/gtest.h>

#include <unordered_map>

#include "cdb_text.hpp"
#include "parser/cdb/element_types.hpp"
#include "parser/cdb/geometry.hpp"
#include "parser/cdb/reader.hpp"
#include "parser/cdb/translate.hpp"
#include "test_data.hpp"

namespace {

using namespace valsalva::cdb;
using valsalva::cdbtest::E;
using valsalva::cdbtest::N;
using valsalva::cdbtest::unit_cube_nodes;
using valsalva::cdbtest::with_midside;

/// The warnings that mention `what`.
std::vector<std::string> warnings_with(const Translation& t, const std::string& what) {
  std::vector<std::string> w;
  for (const Message& m : t.warnings)
    if (m.text.find(what) != std::string::npos) w.push_back(m.text);
  return w;
}

TEST(CdbElementTypes, CatalogByShape) {
  // Every 3-D brick, tetrahedron and 4-/8-node shell of the MAPDL element reference we list is
  // translated by its shape; structural types carry no physics note, the others name theirs.
  struct Want {
    std::vector<int> numbers;
    Topology topology;
    int max_nodes;
  };
  const std::vector<Want> want = {
      {{5, 30, 45, 46, 65, 69, 70, 96, 97, 164, 185, 190, 278}, Topology::Hex8, 8},
      {{90, 95, 122, 186, 191, 220, 226, 279}, Topology::Hex20, 20},
      {{285}, Topology::Tet4, 4},
      {{87, 92, 98, 123, 168, 187, 221, 227}, Topology::Tet10, 10},
      {{41, 43, 57, 63, 131, 163, 181}, Topology::Quad4, 4},
      {{93, 132, 281}, Topology::Quad8, 8},
  };
  for (const Want& w : want)
    for (int n : w.numbers) {
      const ElementInfo* info = element_info(n);
      ASSERT_NE(info, nullptr) << n;
      EXPECT_EQ(info->topology, w.topology) << info->name;
      EXPECT_EQ(info->max_nodes, w.max_nodes) << info->name;
    }
  for (int structural : {45, 164, 185, 95, 186, 285, 92, 168, 187, 43, 63, 163, 181, 93, 281})
    EXPECT_TRUE(element_info(structural)->physics.empty()) << structural;
  EXPECT_EQ(element_info(70)->physics, "thermal brick");
  EXPECT_EQ(element_info(57)->physics, "thermal shell");
  // No solid or shell shape, or an overlay on other elements' faces: skipped.
  for (int skipped : {188, 180, 182, 152, 154, 170, 174, 200, 21})
    EXPECT_EQ(element_info(skipped)->topology, Topology::Unsupported) << skipped;
}

TEST(CdbElementTypes, ThermalAndOtherPhysicsTranslateByShape) {
  const std::string text =
      "ET,1,70\nET,2,185\nET,3,285\nET,4,90\nET,5,87\nET,6,57\nET,7,41\nET,8,152\n"
      "R,1,0.5\nMP,EX,1,1e6\nMP,DENS,1,1e-9\nMP,NUXY,1,0.45\n" +
      valsalva::cdbtest::nblock(unit_cube_nodes()) +
      valsalva::cdbtest::eblock({
          {1, 1, {1, 2, 3, 4, 5, 6, 7, 8}},                // SOLID70 hexahedron
          {2, 1, {1, 2, 4, 4, 5, 6, 8, 8}},                // SOLID70 prism K=L, O=P
          {3, 1, {1, 2, 4, 4, 5, 5, 5, 5}},                // SOLID70 tet K=L, M..P
          {4, 1, {1, 2, 3, 4, 5, 5, 5, 5}},                // SOLID70 pyramid M..P
          {5, 2, {1, 2, 4, 4, 5, 6, 8, 8}},                // SOLID185 prism: the same mapping
          {6, 3, {1, 2, 4, 5}},                            // SOLID285 4-node tet
          {7, 4, with_midside({1, 2, 3, 4, 5, 6, 7, 8}, 12)},  // SOLID90 20-node brick
          {8, 5, with_midside({1, 2, 4, 5}, 6)},               // SOLID87 10-node tet
          {9, 6, {1, 2, 3, 4}},                            // SHELL57 quadrilateral
          {10, 6, {5, 6, 7, 7}},                           // SHELL57 triangle K=L
          {11, 7, {5, 6, 7, 8}},                           // SHELL41 membrane
          {12, 8, {1, 2, 3, 4, 9, 10, 11, 12, 13}},        // SURF152: skipped
      });
  Translation t = translate(read_cdb_text(text, "t.cdb"), {});

  const auto& s = t.deck.solids;
  ASSERT_EQ(s.size(), 8u);
  using A = std::array<Id, 8>;
  EXPECT_EQ(s.n[0], (A{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(s.n[1], (A{2, 1, 5, 6, 4, 4, 8, 8}));  // wedge n1 n2 n3 n4 n5 n5 n6 n6
  EXPECT_EQ(s.n[2], (A{1, 2, 4, 5, 5, 5, 5, 5}));  // tet n1 n2 n3 n4 n4 n4 n4 n4
  EXPECT_EQ(s.n[3], (A{1, 2, 3, 4, 5, 5, 5, 5}));  // pyramid n1..n5 n5 n5 n5
  EXPECT_EQ(s.n[4], s.n[1]);                        // SOLID185 prism = SOLID70 prism
  EXPECT_EQ(s.n[5], s.n[2]);                        // SOLID285 = the collapsed tet
  EXPECT_EQ(s.n[6], s.n[0]);                        // SOLID90's corners
  EXPECT_EQ(s.n[7], s.n[2]);                        // SOLID87's corners
  // Volumes of the unit cube's pieces (closed form), all positively oriented.
  std::unordered_map<Id, Point> x;
  for (std::size_t i = 0; i < t.deck.nodes.size(); ++i) x[t.deck.nodes.id[i]] = t.deck.nodes.x[i];
  const double want_volume[8] = {1, 0.5, 1.0 / 6, 1.0 / 3, 0.5, 1.0 / 6, 1, 1.0 / 6};
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::array<Point, 8> p;
    for (int k = 0; k < 8; ++k) p[k] = x.at(s.n[i][k]);
    const SolidShape shape = dyna_shape(s.n[i]);
    EXPECT_NEAR(solid_volume(p, shape), want_volume[i], 1e-14) << "element " << s.id[i];
    EXPECT_TRUE(positively_oriented(p, shape)) << "element " << s.id[i];
  }
  EXPECT_EQ(t.report.flipped, 0u);

  const auto& q = t.deck.shells;
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.n[0], (std::array<Id, 4>{1, 2, 3, 4}));
  EXPECT_EQ(q.n[1], (std::array<Id, 4>{5, 6, 7, 7}));
  EXPECT_EQ(q.n[2], (std::array<Id, 4>{5, 6, 7, 8}));
  EXPECT_EQ(t.deck.section(q.pid[0])->num("T1"), 0.5);  // SHELL57's TK from R

  EXPECT_EQ(t.report.translated.at("SOLID70"), 4u);
  EXPECT_EQ(t.report.skipped, (std::map<std::string, std::size_t>{{"SURF152", 1}}));
  EXPECT_EQ(t.report.reduced, 2u);  // SOLID90, SOLID87

  // One warning per non-structural type, naming its physics and what it became; none for the
  // structural linear SOLID185 and SOLID285.
  auto one = [&](const std::string& name) {
    std::vector<std::string> w = warnings_with(t, name);
    EXPECT_EQ(w.size(), 1u) << name;
    return w.empty() ? std::string() : w[0];
  };
  EXPECT_EQ(one("SOLID70"),
            "SOLID70 (thermal brick): 4 elements translated by their shape as 8-node solids "
            "(*ELEMENT_SOLID n1..n8); what ANSYS models with them (degrees of freedom, KEYOPTs, "
            "real constants other than a shell thickness) does not carry over, the deck's "
            "material and section decide");
  EXPECT_EQ(one("SOLID90").rfind("SOLID90 (thermal brick): 1 elements translated by their shape "
                                 "as 8-node solids, reduced to their 8 corner nodes "
                                 "(*ELEMENT_SOLID n1..n8); mid-side nodes stay in *NODE",
                                 0),
            0u);
  EXPECT_EQ(one("SOLID87").rfind("SOLID87 (thermal tetrahedron): 1 elements translated by their "
                                 "shape as 4-node tetrahedra, reduced to their 4 corner nodes "
                                 "(*ELEMENT_SOLID n1 n2 n3 n4 n4 n4 n4 n4)",
                                 0),
            0u);
  EXPECT_EQ(one("SHELL57").rfind("SHELL57 (thermal shell): 2 elements translated by their shape "
                                 "as 4-node shells (*ELEMENT_SHELL n1..n4)",
                                 0),
            0u);
  EXPECT_EQ(one("SHELL41").rfind("SHELL41 (membrane shell, no bending stiffness): 1 elements", 0),
            0u);
  EXPECT_EQ(one("SURF152").rfind("SURF152: 1 elements skipped", 0), 0u);
  EXPECT_TRUE(warnings_with(t, "SOLID185").empty());
  EXPECT_TRUE(warnings_with(t, "SOLID285").empty());
}

TEST(CdbElementTypes, CorpusSolid70MeshIsTranslated) {
  // pymapdl's erno example: 27 SOLID70 bricks and 9 SURF152 surface-effect elements; it gave 0
  // solids while the thermal brick was skipped.
  VALSALVA_DATA_FILE(path, "corpus/ansys/pymapdl_erno_solid70_surf152.cdb");
  CdbModel m = read_cdb(path);
  Translation t = translate(m, {});
  EXPECT_EQ(t.deck.solids.size(), 27u);
  EXPECT_EQ(t.report.skipped, (std::map<std::string, std::size_t>{{"SURF152", 9}}));
  EXPECT_EQ(warnings_with(t, "SOLID70 (thermal brick): 27 elements translated").size(), 1u);
}

}  // namespace
