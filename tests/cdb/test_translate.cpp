// CDB -> deck translation: the corpus (counts against expectations.json, the written deck read back
// with the deck reader, geometry against the CDB), element shapes, sections, parts, sets, segments,
// and malformed input through translate_main (message, line, no deck left behind).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "cdb_text.hpp"
#include "json.hpp"
#include "parser/cdb/command.hpp"
#include "parser/cdb/element_types.hpp"
#include "parser/cdb/geometry.hpp"
#include "parser/cdb/reader.hpp"
#include "parser/cdb/segments.hpp"
#include "parser/cdb/translate.hpp"
#include "parser/diagnostics.hpp"
#include "parser/reader.hpp"
#include "test_data.hpp"

namespace {

using namespace valsalva::cdb;
using valsalva::cdbtest::E;
using valsalva::cdbtest::N;
using valsalva::cdbtest::unit_cube_nodes;
using valsalva::cdbtest::with_midside;
namespace deck = valsalva::deck;
namespace fs = std::filesystem;
namespace json = valsalva::testjson;

/// A fresh folder for one test's files.
fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / fmt::format("valsalva_cdb_{}_{}", name, ::getpid());
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Translation translate_text(const std::string& text, TranslateOptions opt = {}) {
  return translate(read_cdb_text(text, "t.cdb"), opt);
}

std::string translate_error(const std::string& text, TranslateOptions opt = {},
                            std::uint32_t* line = nullptr) {
  try {
    translate_text(text, opt);
  } catch (const CdbError& e) {
    if (line) *line = e.message().line;
    return e.what();
  }
  return "";
}

/// Node coordinates by id.
template <class Nodes>
std::unordered_map<Id, Point> coordinates(const Nodes& n) {
  std::unordered_map<Id, Point> c;
  for (std::size_t i = 0; i < n.size(); ++i) c[n.id[i]] = n.x[i];
  return c;
}
std::unordered_map<Id, Point> coordinates(const CdbModel& m) {
  std::unordered_map<Id, Point> c;
  for (const CdbNode& n : m.nodes) c[n.id] = n.x;
  return c;
}

/// Volume of an ANSYS solid from the CDB itself: its corners in ANSYS order (the collapsed forms
/// I J K K M M M M etc. are exact as trilinear hexahedra), tetrahedra from I J K L.
double cdb_volume(const CdbElement& e, Topology t, const std::unordered_map<Id, Point>& x) {
  if (corner_count(t) == 4) return tet_volume(x.at(e.nodes[0]), x.at(e.nodes[1]), x.at(e.nodes[2]), x.at(e.nodes[3]));
  std::array<Point, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = x.at(e.nodes[k]);
  return trilinear_volume(p);
}

/// The deck's view of a solid: LS-DYNA's convention (n4 = ... = n8 is a tetrahedron).
double deck_volume(const std::array<Id, 8>& n, const std::unordered_map<Id, Point>& x,
                   bool* oriented) {
  std::array<Point, 8> p;
  for (int k = 0; k < 8; ++k) p[k] = x.at(n[k]);
  DynaSolid s{n, dyna_shape(n)};
  if (oriented) *oriented = positively_oriented(p, s.shape);
  return solid_volume(p, s.shape);
}

Point shell_normal(const std::array<Id, 4>& n, const std::unordered_map<Id, Point>& x) {
  return area_normal({x.at(n[0]), x.at(n[1]), x.at(n[2]), x.at(n[3])});
}

double norm(const Point& p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }

std::map<std::string, std::size_t> set_sizes(const deck::Deck& d) {
  std::map<std::string, std::size_t> s;
  for (const deck::Set& set : d.sets)
    s[set.title] += set.kind == deck::SetKind::Segment ? set.segments.size() : set.ids.size();
  return s;
}

// ---- geometry helpers against closed forms ---------------------------------------------------

TEST(CdbGeometry, VolumesOfUnitShapes) {
  const Point o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1}, xy{1, 1, 0}, xz{1, 0, 1},
      yz{0, 1, 1}, xyz{1, 1, 1};
  EXPECT_NEAR(trilinear_volume({o, x, xy, y, z, xz, xyz, yz}), 1.0, 1e-14);
  EXPECT_NEAR(tet_volume(o, x, y, z), 1.0 / 6, 1e-15);
  // ANSYS's collapsed forms are exact as trilinear solids.
  EXPECT_NEAR(trilinear_volume({o, x, y, y, z, z, z, z}), 1.0 / 6, 1e-14);          // tet
  EXPECT_NEAR(trilinear_volume({o, x, y, y, z, xz, yz, yz}), 0.5, 1e-14);           // prism
  EXPECT_NEAR(trilinear_volume({o, x, xy, y, z, z, z, z}), 1.0 / 3, 1e-14);         // pyramid
  // LS-DYNA's tet form n1 n2 n3 n4 n4 n4 n4 n4 is not a geometric hexahedron: read trilinearly it
  // has half the volume, which is why solid_volume() reads it as a tetrahedron.
  EXPECT_NEAR(trilinear_volume({o, x, y, z, z, z, z, z}), 1.0 / 12, 1e-14);
  EXPECT_NEAR(solid_volume({o, x, y, z, z, z, z, z}, SolidShape::Tet), 1.0 / 6, 1e-15);
  auto j = corner_jacobians({o, x, xy, y, z, xz, xyz, yz});
  for (double c : j) EXPECT_NEAR(c, 1.0 / 8, 1e-15);  // reference cube has volume 8
  EXPECT_FALSE(positively_oriented({z, xz, xyz, yz, o, x, xy, y}, SolidShape::Hex));
  EXPECT_NEAR(norm(area_normal({o, x, xy, y})), 1.0, 1e-15);
  EXPECT_NEAR(area_normal({o, x, y, y})[2], 0.5, 1e-15);
}

// ---- corpus ----------------------------------------------------------------------------------

TEST(CdbTranslateCorpus, CountsDeckReadBackAndGeometry) {
  VALSALVA_DATA_FILE(expectations, "corpus/expectations.json");
  VALSALVA_DATA_FILE(ansys, "corpus/ansys");
  json::Value ex = json::parse_file(expectations);
  fs::path dir = scratch("corpus");
  std::cout << fmt::format("{:<42} {:>6} {:>7} {:>7} {:>7} {:>8}  {}\n", "file", "nodes", "corner",
                           "solids", "shells", "skipped", "sets");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(ansys)) {
    const std::string key = "ansys/" + entry.path().filename().string();
    SCOPED_TRACE(key);
    const json::Value& want = ex[key];
    ++files;
    TranslateOptions opt;
    opt.input = entry.path().string();
    opt.output = (dir / (entry.path().stem().string() + ".k")).string();
    std::ostringstream out, err;
    ASSERT_EQ(translate_main(opt, out, err), 0) << err.str();
    EXPECT_EQ(err.str().find("error"), std::string::npos) << err.str();

    // In memory: counts against expectations.json.
    CdbModel m = read_cdb(opt.input);
    Translation t = translate(m, opt);
    const std::size_t want_nodes = static_cast<std::size_t>(want["nodes"].number);
    EXPECT_EQ(t.deck.nodes.size(), want_nodes);
    std::size_t want_solids = 0, want_shells = 0, want_skipped = 0;
    for (const auto& [name, n] : want["element_count_by_name"].object) {
      const std::size_t count = static_cast<std::size_t>(n.number);
      Topology topo = Topology::Unsupported;
      for (const auto& [itype, et] : m.types)
        if (et.name == name && element_info(et.number)) topo = element_info(et.number)->topology;
      if (is_solid(topo)) {
        want_solids += count;
        EXPECT_EQ(t.report.translated[name], count) << name;
      } else if (is_shell(topo)) {
        want_shells += count;
        EXPECT_EQ(t.report.translated[name], count) << name;
      } else {
        want_skipped += count;
        EXPECT_EQ(t.report.skipped[name], count) << name;
      }
    }
    EXPECT_EQ(t.deck.solids.size(), want_solids);
    EXPECT_EQ(t.deck.shells.size(), want_shells);
    EXPECT_EQ(want_solids + want_shells + want_skipped,
              static_cast<std::size_t>(want["elements"].number));

    // Components: a node component is one node set of its size; an element component is the solid
    // and shell sets of its name plus its members of skipped types.
    std::map<std::string, std::size_t> sets = set_sizes(t.deck);
    std::unordered_map<Id, const CdbElement*> by_id;
    for (const CdbElement& e : m.elements) by_id[e.id] = &e;
    for (const auto& [name, size] : want["components"].object) {
      const Component* c = m.component(name);
      ASSERT_NE(c, nullptr) << name;
      std::size_t skipped = 0;
      if (c->entity == Component::Entity::Element)
        for (Id id : c->ids) {
          const ElementInfo* info = element_info(m.type(by_id.at(id)->type)->number);
          if (!info || info->topology == Topology::Unsupported) ++skipped;
        }
      const std::size_t in_sets = sets.count(name) ? sets.at(name) : 0;
      EXPECT_EQ(in_sets + skipped, static_cast<std::size_t>(size.number)) << name;
    }

    // Corner nodes, counted from the CDB: the first 8 (hexahedra) or 4 (tets, shells) nodes.
    std::set<Id> corners;
    for (const CdbElement& e : m.elements) {
      const ElementInfo* info = element_info(m.type(e.type)->number);
      if (!info || info->topology == Topology::Unsupported) continue;
      const auto nc = static_cast<std::size_t>(corner_count(info->topology));
      corners.insert(e.nodes.begin(), e.nodes.begin() + static_cast<long>(std::min(nc, e.nodes.size())));
    }
    EXPECT_EQ(t.report.corner_nodes, corners.size());

    // The written deck read back by the deck reader (what `valsalva check` does).
    deck::Diagnostics diag;
    deck::Deck back = deck::read_deck(opt.output, diag);
    std::string problems;
    for (const auto& d : diag.all()) problems += d.format() + "\n";
    EXPECT_TRUE(diag.ok()) << problems;
    EXPECT_EQ(diag.warning_count(), 0) << problems;
    EXPECT_EQ(back.nodes.size(), want_nodes);
    EXPECT_EQ(back.solids.size(), want_solids);
    EXPECT_EQ(back.shells.size(), want_shells);
    EXPECT_EQ(set_sizes(back), sets);
    EXPECT_EQ(back.of(deck::Category::Part).size(), t.report.parts);

    // Geometry: coordinates bit for bit, solid volumes and orientation, shell normals.
    auto xc = coordinates(m);
    auto xd = coordinates(back.nodes);
    for (const auto& [id, p] : xc) ASSERT_EQ(xd.at(id), p) << "node " << id;
    std::unordered_map<Id, std::size_t> solid_at, shell_at;
    for (std::size_t i = 0; i < back.solids.size(); ++i) solid_at[back.solids.id[i]] = i;
    for (std::size_t i = 0; i < back.shells.size(); ++i) shell_at[back.shells.id[i]] = i;
    std::size_t checked = 0;
    for (const CdbElement& e : m.elements) {
      const ElementInfo* info = element_info(m.type(e.type)->number);
      if (!info || info->topology == Topology::Unsupported) continue;
      ++checked;
      if (is_solid(info->topology)) {
        const double vc = cdb_volume(e, info->topology, xc);
        bool oriented = false;
        const double vd = deck_volume(back.solids.n[solid_at.at(e.id)], xd, &oriented);
        ASSERT_GT(vc, 0) << "element " << e.id << " is inside out in the CDB";
        ASSERT_NEAR(vd, vc, 1e-12 * vc) << "element " << e.id;
        ASSERT_TRUE(oriented) << "element " << e.id;
      } else {
        std::array<Id, 4> q{e.nodes[0], e.nodes[1], e.nodes[2], e.nodes.size() > 3 ? e.nodes[3] : e.nodes[2]};
        const Point nc = shell_normal(q, xc);
        const Point nd = shell_normal(back.shells.n[shell_at.at(e.id)], xd);
        ASSERT_GT(norm(nc), 0) << "element " << e.id;
        ASSERT_EQ(nd, nc) << "element " << e.id;
      }
    }
    EXPECT_EQ(checked, want_solids + want_shells);
    EXPECT_EQ(t.report.flipped, 0u);  // ANSYS orders nodes so that LS-DYNA sees positive volumes

    std::cout << fmt::format("{:<42} {:>6} {:>7} {:>7} {:>7} {:>8}  {}\n",
                             entry.path().filename().string(), back.nodes.size(),
                             t.report.corner_nodes, back.solids.size(), back.shells.size(),
                             want_skipped, back.sets.size());
  }
  EXPECT_EQ(files, 10);
  fs::remove_all(dir);
}

TEST(CdbTranslateCorpus, DegenerateShapes) {
  // Shapes counted from the ANSYS node patterns themselves (SOLID185/186/45/95 corners I..P:
  // tet K=L, M=N=O=P; prism K=L, O=P; pyramid M=N=O=P; 10-node tets), against what the
  // translator wrote: the sector has SOLID185 prisms, the mixed file SOLID95 pyramids, the DOS file
  // SOLID186 tetrahedra.
  for (const char* file : {"mapdlarchive_beam186_dos_crlf.cdb", "pymapdl_mixed_solid45_95_92.cdb",
                           "pymapdl_sector_solid185_mesh200.cdb"}) {
    SCOPED_TRACE(file);
    VALSALVA_DATA_FILE(path, std::string("corpus/ansys/") + file);
    CdbModel m = read_cdb(path);
    std::map<std::string, std::size_t> want;
    for (const CdbElement& e : m.elements) {
      const ElementInfo* info = element_info(m.type(e.type)->number);
      if (!info || !is_solid(info->topology)) continue;
      if (corner_count(info->topology) == 4) {
        ++want["tetrahedron"];
        continue;
      }
      const auto& c = e.nodes;
      const bool top = c[4] == c[5] && c[5] == c[6] && c[6] == c[7];
      if (c[2] == c[3] && top) ++want["tetrahedron"];
      else if (top) ++want["pyramid"];
      else if (c[2] == c[3] && c[6] == c[7]) ++want["wedge"];
      else ++want["hexahedron"];
    }
    Translation t = translate(m, {});
    EXPECT_EQ(t.report.shapes, want);
    std::size_t degenerate = 0;
    for (const auto& [shape, n] : want) degenerate += shape == "hexahedron" ? 0 : n;
    EXPECT_GT(degenerate, 0u);
    for (std::size_t i = 0; i < t.deck.solids.size(); ++i) {
      const auto& n = t.deck.solids.n[i];
      switch (dyna_shape(n)) {
        case SolidShape::Tet: EXPECT_TRUE(n[3] == n[4] && n[4] == n[7]); break;   // n1 n2 n3 n4 n4 n4 n4 n4
        case SolidShape::Wedge: EXPECT_TRUE(n[4] == n[5] && n[6] == n[7]); break;  // n5 n5 n6 n6
        case SolidShape::Pyramid: EXPECT_TRUE(n[4] == n[7]); break;              // n5 n5 n5 n5
        case SolidShape::Hex: break;
        case SolidShape::Irregular: ADD_FAILURE() << "element " << t.deck.solids.id[i];
      }
    }
  }
}

TEST(CdbTranslateCorpus, ComponentPartsAndSegments) {
  TranslateOptions opt;
  opt.part_by = PartBy::Component;
  opt.segments = {"ECOMP1"};
  VALSALVA_DATA_FILE(path, "corpus/ansys/pymapdl_hexbeam_solid186.cdb");
  CdbModel m = read_cdb(path);
  Translation t = translate(m, opt);
  // ECOMP1 = 17..18, 21..40 and ECOMP2 = 1..20, 23..24 share 17, 18, 23, 24: the first component
  // in the file wins, so ECOMP2's part has 18 elements; together they cover all 40.
  std::map<std::string, std::size_t> part_sizes;
  for (std::size_t i = 0; i < t.deck.solids.size(); ++i) {
    const deck::Record* p = t.deck.part(t.deck.solids.pid[i]);
    ASSERT_NE(p, nullptr);
    ++part_sizes[p->text("HEADING")];
  }
  EXPECT_EQ(part_sizes["ECOMP1 SOLID186"], 22u);
  EXPECT_EQ(part_sizes["ECOMP2 SOLID186"], 18u);
  EXPECT_EQ(part_sizes.size(), 2u);  // no element is left for 'NOT IN A COMPONENT'
  // The outer faces of ECOMP1 enclose its volume: the area vectors sum to zero and the divergence
  // theorem gives back the elements' volume.
  const deck::Set* seg = nullptr;
  for (const deck::Set& s : t.deck.sets)
    if (s.kind == deck::SetKind::Segment) seg = &s;
  ASSERT_NE(seg, nullptr);
  EXPECT_EQ(seg->title, "ECOMP1");
  auto x = coordinates(t.deck.nodes);
  Point sum{0, 0, 0};
  double div = 0;
  for (const auto& f : seg->segments) {
    Point a = shell_normal(f, x);
    for (int k = 0; k < 3; ++k) sum[k] += a[k];
    const Point &p0 = x.at(f[0]), &p1 = x.at(f[1]), &p2 = x.at(f[2]), &p3 = x.at(f[3]);
    div += tet_volume({0, 0, 0}, p0, p1, p2) + tet_volume({0, 0, 0}, p0, p2, p3);
  }
  double vol = 0;
  for (std::size_t i = 0; i < t.deck.solids.size(); ++i)
    if (t.deck.part(t.deck.solids.pid[i])->text("HEADING") == "ECOMP1 SOLID186")
      vol += deck_volume(t.deck.solids.n[i], x, nullptr);
  EXPECT_LT(norm(sum), 1e-12);
  EXPECT_NEAR(div, vol, 1e-12 * vol);
}

// ---- shapes ----------------------------------------------------------------------------------

TEST(CdbTranslate, SolidShapesAndQuadraticElements) {
  std::string text = "ET,1,185\nET,2,186\nET,3,187\nET,4,92\nMP,EX,1,1e6\nMP,DENS,1,1e-9\nMP,NUXY,1,0.45\n" +
                     valsalva::cdbtest::nblock(unit_cube_nodes()) +
                     valsalva::cdbtest::eblock({
                         {1, 1, {1, 2, 3, 4, 5, 6, 7, 8}},                       // hexahedron
                         {2, 1, {1, 2, 4, 4, 5, 5, 5, 5}},                       // tet K=L, M..P
                         {3, 1, {1, 2, 4, 4, 5, 6, 8, 8}},                       // prism K=L, O=P
                         {4, 1, {1, 2, 3, 4, 5, 5, 5, 5}},                       // pyramid M..P
                         {5, 2, with_midside({1, 2, 3, 4, 5, 6, 7, 8}, 12)},    // 20-node hex
                         {6, 2, with_midside({1, 2, 4, 4, 5, 6, 8, 8}, 12)},    // 20-node prism
                         {7, 3, with_midside({1, 2, 4, 5}, 6)},                 // 10-node tet
                         {8, 4, {1, 2, 4, 5}},                                   // mid-sides absent
                     });
  Translation t = translate_text(text);
  const deck::Solids& s = t.deck.solids;
  ASSERT_EQ(s.size(), 8u);
  using A = std::array<Id, 8>;
  EXPECT_EQ(s.n[0], (A{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(s.n[1], (A{1, 2, 4, 5, 5, 5, 5, 5}));  // n1 n2 n3 n4 n4 n4 n4 n4
  EXPECT_EQ(s.n[2], (A{2, 1, 5, 6, 4, 4, 8, 8}));  // n1 n2 n3 n4 n5 n5 n6 n6
  EXPECT_EQ(s.n[3], (A{1, 2, 3, 4, 5, 5, 5, 5}));  // n1..n5 n5 n5 n5
  EXPECT_EQ(s.n[4], s.n[0]);
  EXPECT_EQ(s.n[5], s.n[2]);
  EXPECT_EQ(s.n[6], s.n[1]);
  EXPECT_EQ(s.n[7], s.n[1]);
  auto x = coordinates(t.deck.nodes);
  const double want[8] = {1, 1.0 / 6, 0.5, 1.0 / 3, 1, 0.5, 1.0 / 6, 1.0 / 6};
  for (std::size_t i = 0; i < 8; ++i) {
    bool oriented = false;
    EXPECT_NEAR(deck_volume(s.n[i], x, &oriented), want[i], 1e-14) << "element " << s.id[i];
    EXPECT_TRUE(oriented) << "element " << s.id[i];
  }
  EXPECT_EQ(t.report.flipped, 0u);  // the mapping itself keeps volumes positive
  EXPECT_EQ(t.report.reduced, 4u);
  EXPECT_EQ(t.report.corner_nodes, 8u);
  EXPECT_EQ(t.deck.nodes.size(), 20u);  // mid-side nodes stay as nodes
  int reduced_warnings = 0;
  for (const Message& w : t.warnings)
    if (w.text.find("quadratic elements reduced") != std::string::npos) ++reduced_warnings;
  EXPECT_EQ(reduced_warnings, 3);  // one per element type: SOLID186, SOLID187, SOLID92
  // One part (MAT 1), *SECTION_SOLID ELFORM 1, *MAT_ELASTIC from MP.
  ASSERT_EQ(t.report.parts, 1u);
  const deck::Record* part = t.deck.part(1);
  ASSERT_NE(part, nullptr);
  EXPECT_EQ(part->integer("MID"), 1);
  EXPECT_EQ(t.deck.section(1)->integer("ELFORM"), 1);
  const deck::Record* mat = t.deck.material(1);
  ASSERT_NE(mat, nullptr);
  EXPECT_EQ(mat->num("E"), 1e6);
  EXPECT_EQ(mat->num("RO"), 1e-9);
  EXPECT_EQ(mat->num("PR"), 0.45);
}

TEST(CdbTranslate, InsideOutSolidIsReordered) {
  std::string text = "ET,1,185\n" + valsalva::cdbtest::nblock(unit_cube_nodes()) +
                     valsalva::cdbtest::eblock({{1, 1, {5, 6, 7, 8, 1, 2, 3, 4}},
                                                {2, 1, {1, 4, 2, 2, 5, 5, 5, 5}}});
  Translation t = translate_text(text);
  EXPECT_EQ(t.report.flipped, 2u);
  auto x = coordinates(t.deck.nodes);
  for (std::size_t i = 0; i < 2; ++i) {
    bool oriented = false;
    EXPECT_GT(deck_volume(t.deck.solids.n[i], x, &oriented), 0);
    EXPECT_TRUE(oriented);
  }
  bool warned = false;
  for (const Message& w : t.warnings)
    warned |= w.text.find("2 solids were inside out") != std::string::npos;
  EXPECT_TRUE(warned);
}

// ---- shells, thickness, materials -------------------------------------------------------------

std::string shell_model(const std::string& defs, int type = 1, int real = 1, int sec = 1, int mat = 1) {
  return defs + valsalva::cdbtest::nblock(unit_cube_nodes()) +
         valsalva::cdbtest::eblock({{1, type, {1, 2, 3, 4}, mat, real, sec},
                                    {2, type, {5, 6, 7, 7}, mat, real, sec}});
}

TEST(CdbTranslate, ShellThicknessFromSecdataRealsOrOption) {
  // SECTYPE/SECDATA (two layers: total thickness), the layer's material for MAT 0.
  Translation a = translate_text(shell_model(
      "ET,1,181\nSECTYPE,1,SHELL\nSECDATA,0.3,2,0,3\nSECDATA,0.2,2,45,3\nMP,EX,2,5e6\nMP,DENS,2,1e3\n",
      1, 0, 1, 0));
  ASSERT_EQ(a.deck.shells.size(), 2u);
  EXPECT_EQ(a.deck.shells.n[1], (std::array<Id, 4>{5, 6, 7, 7}));  // triangle K = L
  const deck::Record* sec = a.deck.section(a.deck.shells.pid[0]);
  ASSERT_NE(sec, nullptr);
  EXPECT_EQ(sec->keyword, "*SECTION_SHELL");
  EXPECT_EQ(sec->integer("ELFORM"), 2);
  EXPECT_DOUBLE_EQ(sec->num("T1"), 0.5);
  EXPECT_DOUBLE_EQ(sec->num("T4"), 0.5);
  EXPECT_EQ(a.deck.part(a.deck.shells.pid[0])->integer("MID"), 2);
  EXPECT_EQ(a.deck.material(2)->num("E"), 5e6);
  // R (SHELL181: TK(I)..TK(L), blanks default to TK(I)).
  Translation b = translate_text(shell_model("ET,1,181\nR,1,0.7,0.8\nMP,EX,1,1\nMP,DENS,1,1\n"));
  const deck::Record* sb = b.deck.section(b.deck.shells.pid[0]);
  EXPECT_EQ(sb->num("T1"), 0.7);
  EXPECT_EQ(sb->num("T2"), 0.8);
  EXPECT_EQ(sb->num("T3"), 0.7);
  // SHELL163 keeps SHRF and NIP first: T1 is R3.
  Translation c = translate_text(shell_model("ET,1,163\nR,1,0.833,2,0.25\nMP,EX,1,1\nMP,DENS,1,1\n"));
  EXPECT_EQ(c.deck.section(c.deck.shells.pid[0])->num("T1"), 0.25);
  // RLBLOCK, as HyperMesh writes it.
  Translation d = translate_text(shell_model(
      "ET,1,63\nRLBLOCK,       1,       1,       6,       7\n(2i8,6g16.9)\n(7g16.9)\n"
      "       1       1           0.375\n"));
  EXPECT_EQ(d.deck.section(d.deck.shells.pid[0])->num("T1"), 0.375);
  // --shell-thickness only where the CDB gives none.
  TranslateOptions o;
  o.shell_thickness = 1.25;
  Translation e = translate_text(shell_model("ET,1,281\n"), o);
  EXPECT_EQ(e.deck.section(e.deck.shells.pid[0])->num("T1"), 1.25);
  Translation f = translate_text(shell_model("ET,1,181\nR,1,0.7\n"), o);
  EXPECT_EQ(f.deck.section(f.deck.shells.pid[0])->num("T1"), 0.7);
  // Neither: an error naming the part and the first element's line.
  std::uint32_t line = 0;
  std::string err = translate_error(shell_model("ET,1,181\n"), {}, &line);
  EXPECT_EQ(line, 27u);  // ET (1), NBLOCK (2..24), EBLOCK header (25, 26): the first element
  EXPECT_NE(err.find("t.cdb:27: error: EBLOCK: shell part 1 (MAT 1 SHELL181) has no thickness"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("or --shell-thickness T"), std::string::npos) << err;
}

TEST(CdbTranslate, PlaceholderMaterial) {
  Translation t = translate_text(shell_model("ET,1,181\nR,1,0.5\nMP,EX,1,3e6\n"));
  const deck::Record* mat = t.deck.material(1);
  ASSERT_NE(mat, nullptr);
  EXPECT_EQ(mat->num("E"), 3e6);
  EXPECT_EQ(mat->num("RO"), 1.0);
  EXPECT_NE(mat->title.find("PLACEHOLDER"), std::string::npos);
  EXPECT_EQ(t.report.placeholder_materials, std::vector<int>{1});
  EXPECT_NE(t.write.header_comment.find("MID 1: PLACEHOLDER for material 1 (no DENS in the CDB)"),
            std::string::npos)
      << t.write.header_comment;
  bool warned = false;
  for (const Message& w : t.warnings) warned |= w.text.find("is a placeholder") != std::string::npos;
  EXPECT_TRUE(warned);
  // The deck text carries the placeholder in a $ comment.
  EXPECT_NE(deck::deck_to_text(t.deck, t.write).find("$ MID 1: PLACEHOLDER"), std::string::npos);
}

// ---- parts -------------------------------------------------------------------------------------

TEST(CdbTranslate, PartBy) {
  // Types 1 (SOLID185) and 2 (SOLID185); materials 3 and 4; reals 5 and 6; components A and B.
  std::string text = "ET,1,185\nET,2,185\n" + valsalva::cdbtest::nblock(unit_cube_nodes()) +
                     valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 7, 8}, 3, 5},
                                                {2, 1, {1, 2, 3, 4, 5, 6, 7, 8}, 4, 5},
                                                {3, 2, {1, 2, 3, 4, 5, 6, 7, 8}, 3, 6},
                                                {4, 2, {1, 2, 3, 4, 5, 6, 7, 8}, 3, 6},
                                                {5, 2, {1, 2, 3, 4, 5, 6, 7, 8}, 4, 6}}) +
                     valsalva::cdbtest::cmblock("A", "ELEM", {1, -2}) +
                     valsalva::cdbtest::cmblock("B", "ELEM", {2, -4});
  auto parts = [&](PartBy by) {
    TranslateOptions o;
    o.part_by = by;
    Translation t = translate_text(text, o);
    std::map<Id, std::pair<std::string, std::vector<Id>>> p;
    for (std::size_t i = 0; i < t.deck.solids.size(); ++i) {
      auto& e = p[t.deck.solids.pid[i]];
      e.first = t.deck.part(t.deck.solids.pid[i])->text("HEADING");
      e.second.push_back(t.deck.solids.id[i]);
    }
    return p;
  };
  using P = std::map<Id, std::pair<std::string, std::vector<Id>>>;
  EXPECT_EQ(parts(PartBy::Mat), (P{{3, {"MAT 3 SOLID185", {1, 3, 4}}}, {4, {"MAT 4 SOLID185", {2, 5}}}}));
  // A type group with two materials is split: one material per part.
  EXPECT_EQ(parts(PartBy::Type), (P{{1, {"TYPE 1 SOLID185 MAT 3", {1}}},
                                    {2, {"TYPE 2 SOLID185 MAT 3", {3, 4}}},
                                    {3, {"TYPE 1 SOLID185 MAT 4", {2}}},
                                    {4, {"TYPE 2 SOLID185 MAT 4", {5}}}}));
  EXPECT_EQ(parts(PartBy::Real), (P{{5, {"REAL 5 SOLID185 MAT 3", {1}}},
                                    {6, {"REAL 6 SOLID185 MAT 3", {3, 4}}},
                                    {7, {"REAL 5 SOLID185 MAT 4", {2}}},
                                    {8, {"REAL 6 SOLID185 MAT 4", {5}}}}));
  // Element 2 is in A and B: the first component wins; element 5 is in none.
  EXPECT_EQ(parts(PartBy::Component), (P{{1, {"A SOLID185 MAT 3", {1}}},
                                         {2, {"A SOLID185 MAT 4", {2}}},
                                         {3, {"B SOLID185", {3, 4}}},
                                         {4, {"NOT IN A COMPONENT SOLID185", {5}}}}));
  EXPECT_EQ(parse_part_by("Component"), PartBy::Component);
  EXPECT_FALSE(parse_part_by("section"));
}

// ---- sets and segments -------------------------------------------------------------------------

TEST(CdbTranslate, ComponentsBecomeSets) {
  std::string text = "ET,1,185\nET,2,181\nET,3,188\nR,2,0.1\n" + valsalva::cdbtest::nblock(unit_cube_nodes()) +
                     valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 7, 8}},
                                                {2, 2, {1, 2, 3, 4}, 1, 2},
                                                {3, 3, {1, 2, 3}}}) +
                     valsalva::cdbtest::cmblock("TOP", "NODE", {5, -8, 20}) +
                     valsalva::cdbtest::cmblock("ALL", "ELEM", {1, -3});
  Translation t = translate_text(text);
  ASSERT_EQ(t.deck.sets.size(), 3u);
  EXPECT_EQ(t.deck.sets[0].kind, deck::SetKind::Node);
  EXPECT_EQ(t.deck.sets[0].title, "TOP");
  EXPECT_EQ(t.deck.sets[0].ids, (std::vector<Id>{5, 6, 7, 8, 20}));
  EXPECT_EQ(t.deck.sets[1].kind, deck::SetKind::Solid);
  EXPECT_EQ(t.deck.sets[1].ids, std::vector<Id>{1});
  EXPECT_EQ(t.deck.sets[2].kind, deck::SetKind::Shell);
  EXPECT_EQ(t.deck.sets[2].ids, std::vector<Id>{2});
  EXPECT_EQ(t.deck.sets[2].title, "ALL");
  EXPECT_EQ(t.report.skipped["BEAM188"], 1u);
  int skip_warnings = 0;
  for (const Message& w : t.warnings)
    if (w.text.find("skipped") != std::string::npos && w.text.find("BEAM188: 1 elements") == 0) {
      ++skip_warnings;
      EXPECT_EQ(w.line, 32u);  // the first (only) BEAM188 record
    }
  EXPECT_EQ(skip_warnings, 1);
  std::string text_out = deck::deck_to_text(t.deck, t.write);
  EXPECT_NE(text_out.find("*SET_NODE_LIST_TITLE\nTOP\n"), std::string::npos);
  EXPECT_NE(text_out.find("*SET_SOLID_TITLE\nALL\n"), std::string::npos);
  EXPECT_NE(text_out.find("*SET_SHELL_LIST_TITLE\nALL\n"), std::string::npos);
}

/// The 6 tetrahedra of a unit cube split along its diagonal 1-7, each positively oriented.
std::vector<std::array<long, 4>> kuhn_tets() {
  const std::vector<std::array<long, 4>> raw = {{1, 2, 3, 7}, {1, 3, 4, 7}, {1, 4, 8, 7},
                                                {1, 8, 5, 7}, {1, 5, 6, 7}, {1, 6, 2, 7}};
  auto nodes = unit_cube_nodes();
  std::vector<std::array<long, 4>> out;
  for (auto t : raw) {
    auto p = [&](long id) { return Point{nodes[id - 1].x, nodes[id - 1].y, nodes[id - 1].z}; };
    if (tet_volume(p(t[0]), p(t[1]), p(t[2]), p(t[3])) < 0) std::swap(t[1], t[2]);
    out.push_back(t);
  }
  return out;
}

TEST(CdbTranslate, SegmentsAreOuterFacesPointingOut) {
  // Two hexahedra side by side (x in [0, 2]) and six tets filling a third cube (x in [2, 3]).
  std::vector<N> nodes = {{1, 0, 0, 0}, {2, 1, 0, 0}, {3, 1, 1, 0}, {4, 0, 1, 0}, {5, 0, 0, 1},
                          {6, 1, 0, 1}, {7, 1, 1, 1}, {8, 0, 1, 1}, {9, 2, 0, 0}, {10, 2, 1, 0},
                          {11, 2, 0, 1}, {12, 2, 1, 1}};
  std::vector<E> elems = {{1, 1, {1, 2, 3, 4, 5, 6, 7, 8}}, {2, 1, {2, 9, 10, 3, 6, 11, 12, 7}}};
  // Tets in a cube shifted to x in [2, 3]: nodes 101..108 = cube corners.
  for (int k = 0; k < 8; ++k) {
    const N c = unit_cube_nodes()[k];
    nodes.push_back({101 + k, c.x + 2, c.y, c.z});
  }
  long eid = 10;
  for (const auto& t : kuhn_tets())
    elems.push_back({eid++, 2, {t[0] + 100, t[1] + 100, t[2] + 100, t[3] + 100}});
  std::string text = "ET,1,185\nET,2,187\n" + valsalva::cdbtest::nblock(nodes) +
                     valsalva::cdbtest::eblock(elems) +
                     valsalva::cdbtest::cmblock("BLOCK", "ELEM", {1, 2}) +
                     valsalva::cdbtest::cmblock("TETS", "ELEM", {10, -15});
  TranslateOptions o;
  o.segments = {"BLOCK", "tets"};
  Translation t = translate_text(text, o);
  auto x = coordinates(t.deck.nodes);
  std::map<std::string, const deck::Set*> segs;
  for (const deck::Set& s : t.deck.sets)
    if (s.kind == deck::SetKind::Segment) segs[s.title] = &s;
  ASSERT_EQ(segs.size(), 2u);
  ASSERT_EQ(segs["BLOCK"]->segments.size(), 10u);  // 12 faces less the shared one, twice
  ASSERT_EQ(segs["TETS"]->segments.size(), 12u);   // two triangles per cube face
  const std::map<std::string, std::pair<Point, double>> box = {{"BLOCK", {{1, 0.5, 0.5}, 2.0}},
                                                               {"TETS", {{2.5, 0.5, 0.5}, 1.0}}};
  for (const auto& [name, set] : segs) {
    SCOPED_TRACE(name);
    Point sum{0, 0, 0};
    double area = 0, div = 0;
    for (const auto& f : set->segments) {
      const Point a = shell_normal(f, x);
      Point c{0, 0, 0};
      const int nv = f[3] == f[2] ? 3 : 4;
      for (int k = 0; k < nv; ++k)
        for (int d = 0; d < 3; ++d) c[d] += x.at(f[k])[d] / nv;
      // Outward: from the middle of the box towards the face.
      const Point& mid = box.at(name).first;
      double out = 0;
      for (int d = 0; d < 3; ++d) out += (c[d] - mid[d]) * a[d];
      EXPECT_GT(out, 0) << "segment " << f[0] << " " << f[1] << " " << f[2] << " " << f[3];
      for (int d = 0; d < 3; ++d) sum[d] += a[d];
      area += norm(a);
      div += tet_volume({0, 0, 0}, x.at(f[0]), x.at(f[1]), x.at(f[2])) +
             (nv == 4 ? tet_volume({0, 0, 0}, x.at(f[0]), x.at(f[2]), x.at(f[3])) : 0);
    }
    EXPECT_LT(norm(sum), 1e-14);
    EXPECT_NEAR(div, box.at(name).second, 1e-14);
    EXPECT_NEAR(area, name == "BLOCK" ? 10.0 : 6.0, 1e-14);
  }
  // The writer writes them as *SET_SEGMENT_TITLE and the deck reader reads them back.
  deck::Diagnostics diag;
  deck::Deck back = deck::read_deck_text(deck::deck_to_text(t.deck, t.write), "t.k", diag);
  EXPECT_TRUE(diag.ok());
  EXPECT_EQ(set_sizes(back)["BLOCK"], 10u + 2u);  // 10 segments + the 2-element solid set
  // Unknown or node components are refused.
  o.segments = {"NOPE"};
  std::string err = translate_error(text, o);
  EXPECT_NE(err.find("t.cdb: error: --segments NOPE: the CDB has no element component of that "
                     "name; expected one of: BLOCK, TETS"),
            std::string::npos)
      << err;
}

// ---- precision -----------------------------------------------------------------------------

TEST(CdbTranslate, FullPrecisionCoordinatesThroughTheDeck) {
  // 14 significant digits, as CDWRITE's e21.13e3 writes them: too long for LS-DYNA's 16-wide
  // *NODE fields, so the writer switches that block to long format ("*NODE+") instead of rounding.
  std::vector<N> nodes = {{1, 1.2345678901234e-3, -9.8765432109876e+2, 3.1415926535898},
                          {2, -2.7182818284590e+1, 1.4142135623731e-7, 0.5},
                          {3, 0, 1, 0}, {4, 0, 0, 1}};
  std::string text = "ET,1,187\n" + valsalva::cdbtest::nblock(nodes) +
                     valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4}}});
  // (A tet of these points may be inside out; that is fine here, it is reordered.)
  Translation t = translate_text(text);
  const std::string deck_text = deck::deck_to_text(t.deck, t.write);
  EXPECT_NE(deck_text.find("*NODE+\n"), std::string::npos);
  deck::Diagnostics diag;
  deck::Deck back = deck::read_deck_text(deck_text, "t.k", diag);
  ASSERT_TRUE(diag.ok());
  auto x = coordinates(back.nodes);
  for (const N& n : nodes) EXPECT_EQ(x.at(n.id), (Point{n.x, n.y, n.z})) << n.id;
}

// ---- translate_main: malformed input leaves no deck -------------------------------------------

struct MainRun {
  int rc;
  std::string out, err;
  bool deck_exists, tmp_exists;
};

MainRun run_main(const std::string& text, TranslateOptions o = {}) {
  fs::path dir = scratch("main");
  o.input = (dir / "in.cdb").string();
  o.output = (dir / "out.k").string();
  std::ofstream(o.input, std::ios::binary) << text;
  std::ostringstream out, err;
  MainRun r{translate_main(o, out, err), out.str(), err.str(), fs::exists(o.output),
            fs::exists(o.output + ".tmp")};
  fs::remove_all(dir);
  return r;
}

TEST(CdbTranslateMain, WritesTheDeck) {
  std::string text = "ET,1,185\nMP,EX,1,1\nMP,DENS,1,1\n" + valsalva::cdbtest::nblock(unit_cube_nodes()) +
                     valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 7, 8}}});
  MainRun r = run_main(text);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.deck_exists);
  EXPECT_FALSE(r.tmp_exists);
  EXPECT_NE(r.out.find("20 nodes (8 used by elements), 1 solids, 0 shells, 1 parts"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("warning: MP: material 1 has no PRXY/NUXY"), std::string::npos) << r.err;
}

TEST(CdbTranslateMain, MalformedInputGivesFileLineErrorAndNoDeck) {
  const std::string nodes = valsalva::cdbtest::nblock(unit_cube_nodes());
  struct Case {
    std::string name, text, message;
    TranslateOptions opt = {};
  };
  const std::vector<Case> cases = {
      {"bad format line", "ET,1,185\nNBLOCK,6,SOLID\n(3i9;6e21.13e3)\n",
       "in.cdb:3: error: NBLOCK: bad format line '(3i9;6e21.13e3)': unexpected ';'; expected a "
       "Fortran format such as (3i9,6e21.13e3)"},
      {"non-numeric field",
       "ET,1,185\n" + nodes + "EBLOCK,19,SOLID\n(19i9)\n        1        1        1        1"
       "        0        0        0        0        8        0        1        1        2       "
       " 3        4        5        6        7       x8\n       -1\n",
       "in.cdb:27: error: EBLOCK: field 19 (columns 163-171) 'x8' is not an integer; expected a "
       "node number"},
      {"truncated block", "ET,1,185\n" + nodes.substr(0, nodes.size() / 2),
       "error: NBLOCK: the file ends inside the block started at line 2"},
      {"missing node", "ET,1,185\n" + nodes + valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 7, 99}}}),
       "in.cdb:27: error: EBLOCK: element 1 (SOLID185) names node 99, which no NBLOCK defines; "
       "expected a node number from the NBLOCK"},
      {"missing corner", "ET,1,185\n" + nodes + valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 0, 8}}}),
       "in.cdb:27: error: EBLOCK: element 1 (SOLID185) has no corner node O (0); expected a node "
       "number"},
      {"unknown ET", "ET,1,185\n" + nodes + valsalva::cdbtest::eblock({{1, 7, {1, 2, 3, 4, 5, 6, 7, 8}}}),
       "in.cdb:27: error: EBLOCK: element 1 has element type 7, which no ET or ETBLOCK defines; "
       "expected one of the defined types 1"},
      {"no ET at all", nodes + valsalva::cdbtest::eblock({{1, 1, {1, 2, 3, 4, 5, 6, 7, 8}}}),
       "in.cdb:26: error: EBLOCK: element 1 has element type 1, but no ET or ETBLOCK defines any "
       "element type"},
      {"no shell thickness", shell_model("ET,1,181\n"),
       "in.cdb:27: error: EBLOCK: shell part 1 (MAT 1 SHELL181) has no thickness"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    MainRun r = run_main(c.text, c.opt);
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(r.deck_exists);
    EXPECT_FALSE(r.tmp_exists);
    EXPECT_TRUE(r.out.empty());
  }
  // An existing deck is left as it was when the new translation fails.
  fs::path dir = scratch("keep");
  TranslateOptions o;
  o.input = (dir / "bad.cdb").string();
  o.output = (dir / "old.k").string();
  std::ofstream(o.input) << "NBLOCK,6,SOLID\n(3x)\n";
  std::ofstream(o.output) << "*KEYWORD\n*END\n";
  std::ostringstream out, err;
  EXPECT_EQ(translate_main(o, out, err), 2);
  std::ifstream in(o.output);
  std::string kept((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(kept, "*KEYWORD\n*END\n");
  fs::remove_all(dir);
  // Missing arguments.
  TranslateOptions none;
  EXPECT_EQ(translate_main(none, out, err), 2);
  none.input = "x.cdb";
  EXPECT_EQ(translate_main(none, out, err), 2);
  EXPECT_NE(err.str().find("x.cdb: error: translate: no output file; expected -o OUT.k"),
            std::string::npos);
}

}  // namespace
