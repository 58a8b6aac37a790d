// CDB reader: every corpus file against expectations.json and manifest.json, and small hand-written
// variants of each block form and of each kind of malformed input (message, line).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "cdb_text.hpp"
#include "json.hpp"
#include "parser/cdb/fortran.hpp"
#include "parser/cdb/reader.hpp"
#include "test_data.hpp"

namespace {

using namespace valsalva::cdb;
using valsalva::cdbtest::E;
using valsalva::cdbtest::N;
namespace json = valsalva::testjson;
namespace td = valsalva::test_data;

/// The error message read_cdb_text throws for `text`, or "" if it reads.
std::string read_error(const std::string& text, std::uint32_t* line = nullptr) {
  try {
    read_cdb_text(text, "t.cdb");
  } catch (const CdbError& e) {
    if (line) *line = e.message().line;
    return e.what();
  }
  return "";
}

const CdbNode* node(const CdbModel& m, Id id) {
  for (const CdbNode& n : m.nodes)
    if (n.id == id) return &n;
  return nullptr;
}

// ---- corpus ---------------------------------------------------------------------------------

TEST(CdbCorpus, EveryFileHasAnExpectation) {
  VALSALVA_DATA_FILE(expectations, "corpus/expectations.json");
  json::Value ex = json::parse_file(expectations);
  const std::vector<std::string> dirs = td::all("corpus/ansys");  // the vendored copy and the shared one
  if (dirs.empty()) VALSALVA_SKIP_OR_FAIL_(td::how_to_provide("corpus/ansys"));
  for (const std::string& dir : dirs) {
    int files = 0;
    for (const auto& f : std::filesystem::directory_iterator(dir)) {
      std::string key = "ansys/" + f.path().filename().string();
      ASSERT_TRUE(ex.has(key)) << key;
      EXPECT_EQ(ex[key]["expect"].string, "translate") << key;
      ++files;
    }
    EXPECT_EQ(files, 10) << dir;
  }
}

TEST(CdbCorpus, CountsMatchExpectations) {
  VALSALVA_DATA_FILE(expectations, "corpus/expectations.json");
  json::Value ex = json::parse_file(expectations);
  td::Files files;
  for (const auto& [key, want] : ex.object) {
    if (key.rfind("ansys/", 0) != 0) continue;
    SCOPED_TRACE(key);
    const std::string path = files("corpus/" + key);
    if (path.empty()) continue;
    CdbModel m = read_cdb(path);
    EXPECT_EQ(m.nodes.size(), static_cast<std::size_t>(want["nodes"].number));
    EXPECT_EQ(m.elements.size(), static_cast<std::size_t>(want["elements"].number));
    std::map<std::string, std::size_t> by_name = element_count_by_name(m);
    std::map<std::string, std::size_t> want_by_name;
    for (const auto& [name, n] : want["element_count_by_name"].object)
      want_by_name[name] = static_cast<std::size_t>(n.number);
    EXPECT_EQ(by_name, want_by_name);
    std::map<std::string, std::size_t> comps, want_comps;
    for (const Component& c : m.components) comps[c.name] = c.ids.size();
    for (const auto& [name, n] : want["components"].object)
      want_comps[name] = static_cast<std::size_t>(n.number);
    EXPECT_EQ(comps, want_comps);
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

// The manifest's independently computed facts that expectations.json does not repeat: element type
// tables, entity kinds and items as written, nodes per element.
TEST(CdbCorpus, DetailsMatchManifest) {
  VALSALVA_DATA_FILE(manifest, "corpus/manifest.json");
  json::Value man = json::parse_file(manifest);
  td::Files files;
  for (const auto& [key, facts] : man["files"].object) {
    if (facts["kind"].string != "ansys_cdb") continue;
    SCOPED_TRACE(key);
    const std::string path = files("corpus/" + key);
    if (path.empty()) continue;
    CdbModel m = read_cdb(path);
    ASSERT_EQ(m.types.size(), facts["element_types"].object.size());
    for (const auto& [itype, t] : facts["element_types"].object) {
      const ElementType* et = m.type(std::stoi(itype));
      ASSERT_NE(et, nullptr) << itype;
      EXPECT_EQ(std::to_string(et->number), t["ename"].string);
      if (!t["name"].is_null()) {
        EXPECT_EQ(et->name, t["name"].string);
      }
      EXPECT_EQ(et->defined_by, t["defined_by"].string);
    }
    std::map<std::string, std::size_t> hist;
    for (const CdbElement& e : m.elements) ++hist[std::to_string(e.nodes.size())];
    std::map<std::string, std::size_t> want_hist;
    for (const json::Value& eb : facts["eblocks"].array)
      for (const auto& [n, c] : eb["nodes_per_element_histogram"].object)
        want_hist[n] += static_cast<std::size_t>(c.number);
    EXPECT_EQ(hist, want_hist);
    ASSERT_EQ(m.components.size(), facts["components"].array.size());
    for (const json::Value& c : facts["components"].array) {
      const Component* comp = m.component(c["name"].string);
      ASSERT_NE(comp, nullptr) << c["name"].string;
      EXPECT_EQ(comp->entity == Component::Entity::Node ? "NODE" : "ELEM", c["entity"].string);
      EXPECT_EQ(comp->items, static_cast<std::size_t>(c["parsed_items"].number));
    }
    std::size_t max_id = 0;
    for (const CdbNode& n : m.nodes) max_id = std::max<std::size_t>(max_id, n.id);
    EXPECT_EQ(max_id, static_cast<std::size_t>(facts["nblocks"].array[0]["max_node_id"].number));
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

TEST(CdbCorpus, SpotValues) {
  // Turek-Hron: ETBLOCK, CRLF, rows with two coordinates (the third is 0), MPDATA,UNBL.
  VALSALVA_DATA_FILE(t_path, "corpus/ansys/exdata_turek_hron_etblock.cdb");
  CdbModel t = read_cdb(t_path);
  const CdbNode* n1 = node(t, 1);
  ASSERT_NE(n1, nullptr);
  EXPECT_EQ(n1->x[0], 9.6973296270000E-002);
  EXPECT_EQ(n1->x[1], -1.0000000000000E-002);
  EXPECT_EQ(n1->x[2], 0.0);
  EXPECT_EQ(t.units, "MKS");
  ASSERT_NE(t.material(1), nullptr);
  EXPECT_EQ(t.material(1)->find("EX")->value, 1400000.0);
  EXPECT_EQ(t.material(1)->find("NUXY")->value, 0.4);
  EXPECT_EQ(t.material(1)->find("DENS")->value, 10000.0);
  EXPECT_EQ(t.elements[0].nodes.size(), 20u);
  EXPECT_EQ(t.elements[0].nodes[8], 1253);
  EXPECT_EQ(t.elements[0].nodes[19], 1318);

  // Erno: a row with a single coordinate, RLBLOCK, /TITLE, CMBLOCK range 82..90.
  VALSALVA_DATA_FILE(e_path, "corpus/ansys/pymapdl_erno_solid70_surf152.cdb");
  CdbModel e = read_cdb(e_path);
  const CdbNode* n65 = node(e, 65);
  ASSERT_NE(n65, nullptr);
  EXPECT_EQ(n65->x[0], 8.5736514974659E-002);
  EXPECT_EQ(n65->x[1], 0.0);
  EXPECT_EQ(e.title, "Cube--Transient Thermal (A5)");
  ASSERT_NE(e.real(2), nullptr);
  EXPECT_EQ(e.real(2)->values.size(), 6u);
  EXPECT_EQ(e.real(2)->values[1], 0.566900000E-07);
  const Component* misc = e.component("_ELMISC");
  ASSERT_NE(misc, nullptr);
  EXPECT_EQ(misc->ids, (std::vector<Id>{82, 83, 84, 85, 86, 87, 88, 89, 90}));

  // HyperMesh: RLBLOCK continued on a second line (12 values), MPDATA without spaces.
  VALSALVA_DATA_FILE(h_path, "corpus/ansys/pymapdl_hypermesh_shell181.cdb");
  CdbModel h = read_cdb(h_path);
  ASSERT_NE(h.real(1), nullptr);
  EXPECT_EQ(h.real(1)->values.size(), 12u);
  EXPECT_EQ(h.real(1)->values[0], 0.375);
  EXPECT_EQ(h.material(1)->find("EX")->value, 72000.0);
  EXPECT_EQ(h.material(1)->find("DENS")->value, 2.57e-9);

  // class40: SECBLOCK layers, PRXY, sections referenced by the shells.
  VALSALVA_DATA_FILE(c_path, "corpus/ansys/exdata_class40_shell181_beam188.cdb");
  CdbModel c = read_cdb(c_path);
  ASSERT_NE(c.section(2), nullptr);
  EXPECT_EQ(c.section(2)->type, "SHELL");
  EXPECT_DOUBLE_EQ(c.section(2)->shell_thickness(), 0.001);
  EXPECT_EQ(c.section(2)->layers[0].mat, 1);
  EXPECT_EQ(c.section(1)->type, "BEAM");
  EXPECT_EQ(c.material(1)->find("PRXY")->value, 0.3);
  EXPECT_EQ(c.types.at(1).keyopt.at(3), 2);  // KEYOP,1,3,2 (CDWRITE's spelling of KEYOPT)

  // Mixed: 10-node tets whose continuation line carries a missing (0) mid-side node.
  VALSALVA_DATA_FILE(x_path, "corpus/ansys/pymapdl_mixed_solid45_95_92.cdb");
  CdbModel x = read_cdb(x_path);
  bool found = false;
  for (const CdbElement& el : x.elements)
    if (el.id == 299054) {
      found = true;
      EXPECT_EQ(el.nodes.size(), 10u);
      EXPECT_EQ(el.nodes[8], 0);
      EXPECT_EQ(el.nodes[9], 394831);
    }
  EXPECT_TRUE(found);
  // Prime: MP commands with inline comments, /UNITS.
  VALSALVA_DATA_FILE(p_path, "corpus/ansys/exdata_prime_hex_nblock3.cdb");
  CdbModel p = read_cdb(p_path);
  EXPECT_EQ(p.material(1)->find("EX")->value, 200000000000.0);
  EXPECT_EQ(p.material(1)->find("NUXY")->value, 0.3);
  EXPECT_EQ(p.units, "MKS");
  EXPECT_FALSE(p.unit_hints.empty());
}

// ---- Fortran fields ---------------------------------------------------------------------------

TEST(CdbFortran, FormatLines) {
  std::string why;
  auto f = parse_fortran_format("(3i9,6e21.13e3)", &why);
  ASSERT_TRUE(f) << why;
  EXPECT_EQ(f->fields.size(), 9u);
  EXPECT_EQ(f->count('i'), 3);
  EXPECT_EQ(f->count('e'), 6);
  EXPECT_EQ(f->column(3), 27u);
  EXPECT_EQ(f->fields[3].width, 21);
  auto g = parse_fortran_format(" (2I8, 6G16.9) ", &why);
  ASSERT_TRUE(g) << why;
  EXPECT_EQ(g->count('e'), 6);
  EXPECT_TRUE(parse_fortran_format("(2i9,19a9)", &why));
  EXPECT_TRUE(parse_fortran_format("(1i9,3e20.9e3)", &why));
  EXPECT_FALSE(parse_fortran_format("3i9,6e21.13", &why));
  EXPECT_FALSE(parse_fortran_format("(3q9)", &why));
  EXPECT_NE(why.find("'q'"), std::string::npos);
  EXPECT_FALSE(parse_fortran_format("(3i)", &why));
}

TEST(CdbFortran, Numbers) {
  EXPECT_EQ(parse_real("1.0000000000000E-001").value(), 0.1);
  EXPECT_EQ(parse_real(" 0.566900000E-07").value(), 0.5669e-7);
  EXPECT_EQ(parse_real("        -6.01203 ").value(), -6.01203);
  EXPECT_EQ(parse_real("1.5D+02").value(), 150.0);
  EXPECT_EQ(parse_real("1.5-3").value(), 1.5e-3);
  EXPECT_EQ(parse_real("   ").value(), 0.0);
  EXPECT_FALSE(parse_real("1.0E-0x"));
  EXPECT_FALSE(parse_real("abc"));
  EXPECT_EQ(parse_int("   -42").value(), -42);
  EXPECT_FALSE(parse_int("4 2"));
  EXPECT_EQ(parse_int("4.0").value(), 4);  // as the deck reader takes integral reals
  EXPECT_FALSE(parse_int("1.5"));
}

// ---- hand-written variants --------------------------------------------------------------------

TEST(CdbReader, LongFormatNblockFullPrecision) {
  const double x = 1.2345678901234e-3, y = -9.8765432109876e+2, z = 3.1415926535898;
  std::string text = "/PREP7\n" + valsalva::cdbtest::nblock({{1, x, y, z}, {7, 1.5, 0, 0}}, true, true);
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.nodes.size(), 2u);
  // What CDWRITE writes has 14 significant digits; reading must reproduce exactly that decimal.
  EXPECT_EQ(m.nodes[0].x[0], 1.2345678901234e-3);
  EXPECT_EQ(m.nodes[0].x[1], -9.8765432109876e+2);
  EXPECT_EQ(m.nodes[0].x[2], 3.1415926535898);
  EXPECT_EQ(m.nodes[1].id, 7);
  EXPECT_EQ(m.nodes[1].x, (std::array<double, 3>{1.5, 0, 0}));
  EXPECT_TRUE(m.warnings.empty());
}

TEST(CdbReader, ShortFormatNblockAndDashTerminator) {
  std::string text = valsalva::cdbtest::nblock({{1, 1, 2, 3}, {2, -4.5, 0, 6}}, false, false, false);
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.nodes[1].x, (std::array<double, 3>{-4.5, 0, 6}));
}

TEST(CdbReader, NblockWithRotationsAndCoordinatesOnly) {
  std::string text =
      "NBLOCK,6,SOLID,2,2\n(3i9,6e21.13e3)\n"
      "        1        0        0 1.0000000000000E+000 2.0000000000000E+000 3.0000000000000E+000"
      " 4.5000000000000E+001 0.0000000000000E+000 9.0000000000000E+001\n"
      "        2        0        0-1.0000000000000E+000\n"
      "N,R5.3,LOC,       -1,\n"
      "nblock,3\n(1i9,3e20.9e3)\n"
      "        3    2.000000000E+000    6.000000000E+000    0.000000000E+000\n"
      "-1\n";
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.nodes[0].x, (std::array<double, 3>{1, 2, 3}));  // rotations read past
  EXPECT_EQ(m.nodes[1].x, (std::array<double, 3>{-1, 0, 0}));
  EXPECT_EQ(m.nodes[2].x, (std::array<double, 3>{2, 6, 0}));
}

TEST(CdbReader, TwentyNodeElementsOnTwoLines) {
  std::vector<N> nodes;
  for (long i = 1; i <= 20; ++i) nodes.push_back({i, double(i), 0, 0});
  std::vector<long> conn;
  for (long i = 1; i <= 20; ++i) conn.push_back(i);
  std::string text = "ET,1,186\n" + valsalva::cdbtest::nblock(nodes) +
                     valsalva::cdbtest::eblock({{5, 1, conn}, {6, 1, conn}}, 10);
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.elements.size(), 2u);
  EXPECT_EQ(m.elements[0].nodes, std::vector<Id>(conn.begin(), conn.end()));
  EXPECT_EQ(m.elements[1].id, 6);
  EXPECT_EQ(m.elements[1].line, m.elements[0].line + 2);
}

TEST(CdbReader, ContinuationWithTrailingMidsideLeftOff) {
  // MAPDL leaves missing mid-side nodes (zeros) off the end of the continuation line.
  std::string text =
      "ET,2,95\nEBLOCK,19,SOLID,1,1\n(19i9)\n"
      "        1        2        1        1        0        0        0        0       20        0"
      "       11        1        2        3        4        5        6        7        8\n"
      "        9       10\n"
      "       -1\n";
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.elements.size(), 1u);
  ASSERT_EQ(m.elements[0].nodes.size(), 20u);
  EXPECT_EQ(m.elements[0].nodes[9], 10);
  EXPECT_EQ(m.elements[0].nodes[19], 0);
}

TEST(CdbReader, ShellFormWithoutSolidKeyword) {
  std::string text =
      "ET,1,181\nEBLOCK,10,,2\n(15i9)\n"
      "        1        1        3        2        0        1        2        3        4\n"
      "        2        1        3        2        0        2        5        6        6\n"
      "       -1\n";
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.elements.size(), 2u);
  EXPECT_EQ(m.elements[0].id, 1);
  EXPECT_EQ(m.elements[0].type, 1);
  EXPECT_EQ(m.elements[0].real, 3);
  EXPECT_EQ(m.elements[0].mat, 2);
  EXPECT_EQ(m.elements[0].nodes, (std::vector<Id>{1, 2, 3, 4}));
  EXPECT_EQ(m.elements[1].nodes, (std::vector<Id>{2, 5, 6, 6}));
}

TEST(CdbReader, ShellsWithSecdataAndReals) {
  std::string text =
      "ET,1,SHELL181\nKEYOPT,1,3,2\nSECTYPE,   7,SHELL,,leaflet\nSECDATA, 0.25,1,0.0,3\n"
      "SECDATA, 0.15,2,45.0,3\nSECT,8,SHELL\nSECD,0.5,1\n"
      "R,3,0.4\nR,4,0.1,0.2,0.3,0.4,0.5,0.6\nRMORE,0.7,0.8\n"
      "MP,EX,1,2.0E6\nMP,PRXY,1,0.45\nMP,DENS,1,1.1E-9\n";
  CdbModel m = read_cdb_text(text, "t.cdb");
  EXPECT_EQ(m.types.at(1).number, 181);
  EXPECT_EQ(m.types.at(1).keyopt.at(3), 2);
  ASSERT_NE(m.section(7), nullptr);
  EXPECT_EQ(m.section(7)->name, "leaflet");
  EXPECT_EQ(m.section(7)->layers.size(), 2u);
  EXPECT_DOUBLE_EQ(m.section(7)->shell_thickness(), 0.4);
  EXPECT_DOUBLE_EQ(m.section(8)->shell_thickness(), 0.5);  // 4-letter abbreviations
  EXPECT_EQ(m.real(3)->values, (std::vector<double>{0.4}));
  EXPECT_EQ(m.real(4)->values.size(), 8u);
  EXPECT_EQ(m.real(4)->values[6], 0.7);
  EXPECT_EQ(m.material(1)->find("EX")->value, 2.0e6);
  EXPECT_EQ(m.material(1)->find("DENS")->value, 1.1e-9);
}

TEST(CdbReader, CmblockRanges) {
  std::string text = valsalva::cdbtest::cmblock("LEAF", "NODE", {3, -6, 10, 12, -14, 20}) +
                     valsalva::cdbtest::cmblock("ALLE", "ELEM", {1, -9, 11, 12, 13, 14, 15, 16, 17});
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.components.size(), 2u);
  EXPECT_EQ(m.components[0].ids, (std::vector<Id>{3, 4, 5, 6, 10, 12, 13, 14, 20}));
  EXPECT_EQ(m.components[0].items, 6u);
  EXPECT_EQ(m.components[1].entity, Component::Entity::Element);
  EXPECT_EQ(m.components[1].ids.size(), 16u);  // two rows of (8i10)
  EXPECT_NE(m.component("leaf"), nullptr);
}

TEST(CdbReader, DosLineEndingsAndOtherCommands) {
  std::string text =
      "/COM,ANSYS RELEASE 2024 R2\r\n/PREP7\r\n*IF,_CDRDOFF,EQ,1,THEN\r\n_CDRDOFF=\r\n*ENDIF\r\n"
      "/TITLE, valve\r\nTYPE, 1  $ MAT, 1  $ REAL, 1\r\nET,1,185\r\n" +
      valsalva::cdbtest::nblock({{1, 0, 0, 0}, {2, 1, 0, 0}});
  std::string crlf;
  for (char c : text) {
    if (c == '\n' && (crlf.empty() || crlf.back() != '\r')) crlf += '\r';
    crlf += c;
  }
  CdbModel m = read_cdb_text(crlf, "t.cdb");
  EXPECT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.title, "valve");
  EXPECT_EQ(m.origin, "ANSYS RELEASE 2024 R2");
  EXPECT_EQ(m.types.at(1).name, "SOLID185");
}

TEST(CdbReader, DeclaredCountMismatchWarns) {
  std::string text = "NBLOCK,6,SOLID,9,5\n(3i9,6e21.13e3)\n        1        0        0\nN,R5.3,LOC,-1\n";
  CdbModel m = read_cdb_text(text, "t.cdb");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].format().find("t.cdb:1: warning: NBLOCK: the header declares 5 nodes"),
            std::string::npos);
}

// ---- malformed input --------------------------------------------------------------------------

struct Bad {
  std::string name, text;
  std::uint32_t line;
  std::string message;  ///< a part of the formatted error
};

const std::string kRow8 =  // an 8-node SOLID-form element record, element 1, nodes 1..8
    "        1        1        1        1        0        0        0        0        8        0"
    "        1        1        2        3        4        5        6        7        8\n";

TEST(CdbMalformed, EachKindGivesFileLineAndWhatWasExpected) {
  std::string truncated = valsalva::cdbtest::nblock({{1, 0, 0, 0}, {2, 1, 0, 0}});
  truncated = truncated.substr(0, truncated.find("N,R5.3"));
  const std::vector<Bad> cases = {
      // Bad format lines.
      {"format", "/PREP7\nNBLOCK,6,SOLID\n(3i9,6x21.13)\n", 3,
       "t.cdb:3: error: NBLOCK: bad format line '(3i9,6x21.13)': unexpected '2'"},
      {"format", "/PREP7\nNBLOCK,6,SOLID\n(3i9,6q21.13)\n", 3,
       "t.cdb:3: error: NBLOCK: bad format line '(3i9,6q21.13)': unknown edit descriptor 'q'; "
       "expected a Fortran format such as (3i9,6e21.13e3)"},
      {"format", "EBLOCK,19,SOLID\n19i9\n", 2,
       "t.cdb:2: error: EBLOCK: bad format line '19i9': not a Fortran format in parentheses"},
      {"format", "CMBLOCK,A,NODE,1\n(8e10.3)\n1\n", 2, "t.cdb:2: error: CMBLOCK: bad format line"},
      {"format", "NBLOCK,6,SOLID", 1, "t.cdb:1: error: NBLOCK: the file ends after the NBLOCK line"},
      // Non-numeric fields.
      {"number",
       "NBLOCK,6,SOLID\n(3i9,6e21.13e3)\n        1        0        0 1.0000000000000E+000\n"
       "        2        0        0 1.00000000x0000E+000\nN,R5.3,LOC,-1\n",
       4,
       "t.cdb:4: error: NBLOCK: field 4 (columns 28-48) '1.00000000x0000E+000' is not a number; "
       "expected the X coordinate"},
      {"number", "EBLOCK,19,SOLID\n(19i9)\n" + kRow8.substr(0, 117) + "       3a" + kRow8.substr(126), 3,
       "t.cdb:3: error: EBLOCK: field 14 (columns 118-126) '3a' is not an integer; expected a node "
       "number"},
      {"number", "ET,1,SOLIDX\n", 1, "t.cdb:1: error: ET: field 3 'SOLIDX' is not an element"},
      {"number", "MP,EX,1,2.0E11x\n", 1,
       "t.cdb:1: error: MP: field 4 '2.0E11x' is not a number; expected the property value"},
      // Truncated blocks.
      {"truncated", truncated, 4,
       "t.cdb:4: error: NBLOCK: the file ends inside the block started at line 1 (2 records read); "
       "expected 'N,R5.3,LOC,-1' or '-1' after the last node"},
      {"truncated", "EBLOCK,19,SOLID\n(19i9)\n" + kRow8 + "CMBLOCK,A,NODE,1\n(8i10)\n1\n", 4,
       "t.cdb:4: error: EBLOCK: 'CMBLOCK' starts before the block started at line 1 ends (1 records "
       "read); expected '-1' after the last element"},
      {"truncated",
       "EBLOCK,19,SOLID\n(19i9)\n" + kRow8.substr(0, 72) + "       20" + kRow8.substr(81) +
           "       -1\n",
       3, "t.cdb:3: error: EBLOCK: element 1 has 20 nodes but the record ends after 8"},
      {"truncated", "CMBLOCK,A,NODE,3\n(8i10)\n         1         2\n/GO\n", 4,
       "t.cdb:4: error: CMBLOCK: component A (line 1) declares 3 items but the block ends after 2"},
      {"truncated", "ETBLOCK,1,1\n(2i9,19a9)\n        1      185\n", 3,
       "t.cdb:3: error: ETBLOCK: the file ends inside the block started at line 1"},
      {"truncated", "RLBLOCK,1,1,8,7\n(2i8,6g16.9)\n(7g16.9)\n       1       8             1.0\n", 4,
       "t.cdb:4: error: RLBLOCK: the file ends inside the block started at line 1"},
      // Values that cannot be right.
      {"value", valsalva::cdbtest::nblock({{1, 0, 0, 0}, {1, 1, 0, 0}}), 4,
       "t.cdb:4: error: NBLOCK: node 1 is defined twice (first at line 3)"},
      {"value", "EBLOCK,19,SOLID\n(19i9)\n" + kRow8 + kRow8 + "       -1\n", 4,
       "t.cdb:4: error: EBLOCK: element 1 is defined twice (first at line 3)"},
      {"value", valsalva::cdbtest::cmblock("R", "NODE", {-5, 7}), 3,
       "t.cdb:3: error: CMBLOCK: range end -5 of component R does not follow a start"},
      {"value", valsalva::cdbtest::cmblock("R", "NODE", {9, -7}), 3,
       "t.cdb:3: error: CMBLOCK: range 9..7 of component R runs backwards"},
  };
  for (const Bad& b : cases) {
    SCOPED_TRACE(b.name + ": " + b.message);
    std::uint32_t line = 0;
    const std::string e = read_error(b.text, &line);
    EXPECT_EQ(line, b.line);
    EXPECT_NE(e.find(b.message), std::string::npos) << e;
  }
}

TEST(CdbMalformed, WordsThatAreNoCommandAndMissingFiles) {
  EXPECT_EQ(read_error("nofile\nN,R5.1,LOC,-1\nEN,R5.5,ATTR,-1\n"), "");  // read past
  try {
    read_cdb("/nonexistent/x.cdb");
    ADD_FAILURE() << "no error";
  } catch (const CdbError& err) {
    EXPECT_NE(std::string(err.what()).find("/nonexistent/x.cdb: error: cannot open"),
              std::string::npos);
  }
}

}  // namespace
