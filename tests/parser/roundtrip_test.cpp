// Deck -> text -> Deck is the identity, and the same model written fixed, free, long, with
// parameters and split over includes reads into the same Deck.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "parser/writer.hpp"
#include "test_data.hpp"
#include "test_util.hpp"

using namespace valsalva::deck;

namespace {

namespace td = valsalva::test_data;

std::vector<std::string> corpus_decks() {
  // Every entry deck of the corpus (the files expectations.json names), relative to corpus/.
  return {"dyna/dynakw_airfilled_sphere.k", "dyna/dynakw_fn_rubber_element.k", "dyna/dynakw_set_variants.k",
          "dyna/exdata_bird_strike_wb.k", "dyna/exdata_john_reid_pipe_mesh.k", "dyna/exdata_taylor_bar_mesh.k",
          "dyna/exdata_yaris_implicit_controls.k", "dyna/lsdmr_bird_sph_impact.k", "dyna/lsdmr_birdball.k",
          "dyna/lsdmr_joint_screw.k", "dyna/lsdmr_thick_shell_plate.k", "dyna/pydyna_icfd_dam_break.k",
          "dyna/pydyna_latin1_encoding.k", "dyna/pydyna_multiline_comment.k", "dyna/pydyna_node_sets_solid.k",
          "dyna/pydyna_sale_structured_ale.k", "dyna/dynamore_eddy_current/i.k", "dyna/ehtm_isometric/main.k",
          "dyna/vexat_umat43/MPP_R931/umat43/active_passive_force_length/active_force_length_06/"
          "active_force_length_06.k",
          "dyna/pydyna_bird_ale/bird_B.k", "dyna/pydyna_param_local/top.k", "dyna/pydyna_param_local/sibling_test_top.k",
          "dyna/pyansys_heart_fullheart_zp/main.k"};
}

/// Decks that read without errors (their references all resolve).
std::vector<std::string> clean_decks() {
  return {"dyna/lsdmr_joint_screw.k", "dyna/pydyna_node_sets_solid.k", "dyna/lsdmr_birdball.k",
          "dyna/dynamore_eddy_current/i.k", "dyna/lsdmr_thick_shell_plate.k", "dyna/lsdmr_bird_sph_impact.k",
          "dyna/ehtm_isometric/main.k",
          "dyna/vexat_umat43/MPP_R931/umat43/active_passive_force_length/active_force_length_06/"
          "active_force_length_06.k"};
}

Deck reread(const std::string& text, const std::string& name, Diagnostics& diag, bool resolve) {
  return read_deck_text(text, name, diag, {.resolve = resolve});
}

}  // namespace

TEST(RoundTrip, EveryCorpusDeckIsIdentity) {
  td::Files files;
  for (const auto& rel : corpus_decks()) {
    SCOPED_TRACE(rel);
    const std::string path = files("corpus/" + rel);
    if (path.empty()) continue;
    Diagnostics diag(1000);
    Deck d = read_deck(path, diag, {.resolve = false});
    const std::string text = deck_to_text(d);
    Diagnostics d2(1000);
    Deck back = reread(text, "/tmp/roundtrip.k", d2, false);
    EXPECT_EQ(d2.error_count(), 0) << vt::messages(d2).substr(0, 2000);
    std::string why;
    EXPECT_TRUE(same_model(d, back, &why)) << why;
    // Parameters survive as parameters.
    ASSERT_EQ(d.parameters.size(), back.parameters.size());
    for (std::size_t i = 0; i < d.parameters.size(); ++i) {
      EXPECT_EQ(d.parameters[i].name, back.parameters[i].name);
      EXPECT_EQ(d.parameters[i].num, back.parameters[i].num);
    }
    // And a second trip gives the same text.
    EXPECT_EQ(deck_to_text(back), text);
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

TEST(FormatEquivalence, FixedFreeLongGiveTheSameDeck) {
  td::Files files;
  for (const auto& rel : clean_decks()) {
    SCOPED_TRACE(rel);
    const std::string path = files("corpus/" + rel);
    if (path.empty()) continue;
    Diagnostics diag(1000);
    Deck d = read_deck(path, diag);
    ASSERT_TRUE(diag.ok()) << vt::messages(diag);
    for (auto fmt : {WriteOptions::Format::Fixed, WriteOptions::Format::Free, WriteOptions::Format::Long}) {
      SCOPED_TRACE(static_cast<int>(fmt));
      const std::string text = deck_to_text(d, {.format = fmt});
      if (fmt == WriteOptions::Format::Free) EXPECT_NE(text.find(','), std::string::npos);
      if (fmt == WriteOptions::Format::Long) EXPECT_NE(text.find("*KEYWORD LONG=Y"), std::string::npos);
      Diagnostics d2(1000);
      Deck back = reread(text, "/tmp/fmt.k", d2, true);
      EXPECT_TRUE(d2.ok()) << vt::messages(d2).substr(0, 2000);
      std::string why;
      EXPECT_TRUE(same_model(d, back, &why)) << why;
    }
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

TEST(FormatEquivalence, ParametersAndIncludesGiveTheSameDeck) {
  td::Files files;
  for (const auto& rel : {std::string("dyna/lsdmr_joint_screw.k"), std::string("dyna/pydyna_node_sets_solid.k"),
                          std::string("dyna/lsdmr_birdball.k")}) {
    SCOPED_TRACE(rel);
    const std::string path = files("corpus/" + rel);
    if (path.empty()) continue;
    Diagnostics diag(1000);
    Deck d = read_deck(path, diag);
    ASSERT_TRUE(diag.ok());

    // Parameters: every given real field of every material becomes a parameter reference.
    Deck with_params = d;
    int n = 0;
    for (Record* m : with_params.of(Category::Material)) {
      for (int i = 0; i < static_cast<int>(m->values.size()); ++i) {
        if (!m->given[i] || m->spec->field(i).type != FieldType::Real) continue;
        Parameter p;
        p.name = "P" + std::to_string(++n);
        p.num = m->values[i];
        with_params.parameters.push_back(p);
        m->params.push_back({static_cast<std::uint16_t>(i), n % 2 == 0, p.name});
        if (n % 2 == 0) with_params.parameters.back().num = -p.num;  // written as -&Pn
      }
    }
    ASSERT_GT(n, 0);
    const std::string ptext = deck_to_text(with_params);
    EXPECT_NE(ptext.find("&P1"), std::string::npos);
    EXPECT_NE(ptext.find("-&P2"), std::string::npos);
    Diagnostics dp(1000);
    Deck back = reread(ptext, "/tmp/params.k", dp, true);
    ASSERT_TRUE(dp.ok()) << vt::messages(dp).substr(0, 2000);
    std::string why;
    EXPECT_TRUE(same_model(d, back, &why)) << why;

    // Includes: nodes and elements in their own files, one of them in a sub-folder on *INCLUDE_PATH.
    vt::TempDir t("split");
    Deck nodes_only, elems_only, rest = d;
    nodes_only.nodes = d.nodes;
    elems_only.solids = d.solids;
    elems_only.shells = d.shells;
    rest.nodes = {};
    rest.solids = {};
    rest.shells = {};
    rest.title.clear();
    std::string main_text = deck_to_text(rest);
    const std::string inc = "*INCLUDE_PATH\nmesh\n*INCLUDE\nnodes.k\n*INCLUDE\nparts/elements.k\n";
    main_text.insert(main_text.find('\n') + 1, (d.title.empty() ? "" : "*TITLE\n" + d.title + "\n") + inc);
    const std::string main = t.file("main.k", main_text);
    t.file("mesh/nodes.k", deck_to_text(nodes_only));
    t.file("parts/elements.k", deck_to_text(elems_only, {.format = WriteOptions::Format::Free}));
    Diagnostics di(1000);
    Deck split = read_deck(main, di);
    ASSERT_TRUE(di.ok()) << vt::messages(di).substr(0, 2000);
    EXPECT_EQ(split.files.size(), 3u);
    EXPECT_TRUE(same_model(d, split, &why)) << why;
  }
  VALSALVA_SKIP_UNLESS_COMPLETE(files);
}

TEST(FormatEquivalence, HandWrittenVariantsOfOneModel) {
  // One small model in five spellings.
  const std::string fixed = R"(*KEYWORD
*MAT_HEART_TISSUE_TITLE
leaflet
         1    1.0e-9     0.048    10.446     1.925     1.925       4.8
         0         0         0         0         0         0         0         0
       2.0         1
       0.0       0.0       0.0       1.0       0.0       0.0
       0.0       0.0       1.0       0.0       1.0       0.0      15.0
*NODE
       1             0.0             0.0             0.0
       2             1.5             0.0             0.0
*END
)";
  const std::string free_fmt = R"(*keyword
*MAT_128_TITLE
leaflet
1,1.0e-9,0.048,10.446,1.925,1.925,4.8
0,0,0,0,0,0,0,0
2.0,1
0.0,0.0,0.0,1.0,0.0,0.0
0.0,0.0,1.0,0.0,1.0,0.0,15.0
*NODE
1,0.0,0.0,0.0
2,1.5,0,0
*END
)";
  const std::string long_fmt = R"(*KEYWORD LONG=Y
*MAT_HEART_TISSUE_TITLE
leaflet
                   1              1.0e-9               0.048              10.446               1.925               1.925                 4.8
                   0                   0                   0                   0                   0                   0                   0                   0
                 2.0                   1
                 0.0                 0.0                 0.0                 1.0                 0.0                 0.0
                 0.0                 0.0                 1.0                 0.0                 1.0                 0.0                15.0
*NODE
                   1                 0.0                 0.0                 0.0
                   2                 1.5                 0.0                 0.0
*END
)";
  const std::string params = R"(*KEYWORD
*PARAMETER
R C1      0.048     R X2      1.5
*PARAMETER_EXPRESSION
R KAPPA   2*2.4+0*&C1
*MAT_HEART_TISSUE_TITLE
leaflet
         1    1.0e-9       &C1    10.446     1.925     1.925    &KAPPA
         0         0         0         0         0         0         0         0
       2.0         1
       0.0       0.0       0.0       1.0       0.0       0.0
       0.0       0.0       1.0       0.0       1.0       0.0      15.0
*NODE
       1             0.0             0.0             0.0
       2             &X2             0.0             0.0
*END
)";
  vt::TempDir t("variants");
  t.file("mat.k", "*MAT_HEART_TISSUE_TITLE\nleaflet\n         1    1.0e-9     0.048    10.446     1.925     1.925       "
                  "4.8\n         0         0         0         0         0         0         0         0\n       2.0  "
                  "       1\n       0.0       0.0       0.0       1.0       0.0       0.0\n       0.0       0.0       "
                  "1.0       0.0       1.0       0.0      15.0\n");
  t.file("nodes/n.k", "*NODE +\n                   1                 0.0                 0.0                 0.0\n"
                      "                   2                 1.5                 0.0                 0.0\n");
  const std::string main = t.file("main.k", "*KEYWORD\n*INCLUDE\nmat.k\n*INCLUDE_PATH\nnodes\n*INCLUDE\nn.k\n*END\n");

  Diagnostics d0;
  Deck ref = vt::read_text(fixed, d0);
  ASSERT_TRUE(d0.ok()) << vt::messages(d0);
  EXPECT_EQ(ref.material(1)->num("BETA"), 15.0);
  for (const auto* text : {&free_fmt, &long_fmt, &params}) {
    Diagnostics dv;
    Deck v = vt::read_text(*text, dv);
    ASSERT_TRUE(dv.ok()) << vt::messages(dv);
    std::string why;
    EXPECT_TRUE(same_model(ref, v, &why)) << why << "\n" << *text;
  }
  Diagnostics di;
  Deck inc = read_deck(main, di);
  ASSERT_TRUE(di.ok()) << vt::messages(di);
  std::string why;
  EXPECT_TRUE(same_model(ref, inc, &why)) << why;
}

// Inputs the fuzzer (fuzz/fuzz_deck.cpp) found breaking Deck -> text -> Deck; each must now read
// back into the same Deck, or fail to read both times.
TEST(RoundTrip, FuzzerFindingsStayFixed) {
  const std::filesystem::path dir = std::filesystem::path(VALSALVA_SOURCE_DIR) / "tests/parser/fuzz_regressions";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().string());
    std::ifstream f(e.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    Diagnostics diag;
    const Deck d = read_deck_text(text, "/nonexistent-fuzz-dir/fuzz.k", diag);
    ++n;
    if (!diag.ok()) continue;
    Diagnostics again;
    const Deck back = read_deck_text(deck_to_text(d), "/nonexistent-fuzz-dir/fuzz.k", again);
    std::string why;
    EXPECT_TRUE(again.ok());
    EXPECT_TRUE(same_model(d, back, &why)) << why;
  }
  EXPECT_GE(n, 2);
}
