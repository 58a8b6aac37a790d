// A short regression run of a generated valve deck: the healthy pericardial case on coarse shells
// through its opening (to 0.14 s, about 3 s on one core in Release), whose GOA and opening
// events must stay within stated bounds of the figures in docs/valve.md.
#include <gtest/gtest.h>

#include "parser/reader.hpp"
#include "parser/writer.hpp"
#include "tests/cdb/json.hpp"
#include "valve/deck_builder.hpp"
#include "valve/geometry.hpp"
#include "valve_test_util.hpp"

using namespace valsalva;

// `valsalva valve deck --case invitro_pericardial --shells --density 400 --tend 0.14` (416 shells):
// measured 2026-12-24 (branch events): opening starts 0.115436 s (the gradient check), GOA rise
// 0.115025 s, full opening 0.123249 s, RVOT 7.81 ms, GOA 4.772 cm^2 at 0.140 s (the end: the
// leaflet is still opening after its snap), pre-opening baseline 0.0035 cm^2. docs/valve.md's
// 1302-shell beat: GOA max 4.76 cm^2 (at 0.150 s), RVOT 7.6 ms (7.93 with the rules before issue 22).
TEST(ValveRegression, PericardialShellsOpenAsDocumented) {
  valvetest::TempDir dir("regression");
  valve::DeckOptions o = valve::case_options(valve::valve_case("invitro_pericardial"), true);
  o.geometry.mesh = valve::resolution_for(400, true);
  o.end_time = 0.14;
  o.waveform_include = std::string(VALSALVA_SOURCE_DIR) + "/decks/valve/waveforms/invitro_pericardial_curves.k";
  const valve::ValveMesh mesh = valve::build_valve_mesh(o.geometry);
  ASSERT_EQ(mesh.elements.size(), 416u);
  deck::write_deck_file(valve::build_valve_deck(o, mesh), dir.file("pericardial.k"), {});
  deck::Diagnostics diag;
  const deck::Deck d = deck::read_deck(dir.file("pericardial.k"), diag);
  ASSERT_TRUE(diag.ok());
  const auto r = valvetest::run_quietly(d, dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.message;
  const auto j = testjson::Parser(valvetest::read_text(dir.file("out/valve_metrics.json"))).parse();
  const auto& ev = j["events_s"];
  // LVP - AP of the committed waveform turns positive between its samples at 0.114152 s (-1.5574
  // mmHg) and 0.116155 s (+0.8720): at 0.115436 s by linear interpolation; the monitor samples the
  // curves every 1 ms and interpolates again (a curve this straight moves by well under 0.1 ms).
  EXPECT_NEAR(ev["gradient_positive"].number, 0.115436, 1e-4);
  // The thin leaflet's GOA starts to rise with the gradient (0.4 ms before it): the opening is
  // the gradient's; a rise more than 5 ms early would be the diastolic drift of issue 22.
  EXPECT_NEAR(ev["opening_starts"].number, ev["gradient_positive"].number, 1e-12);
  EXPECT_LE(ev["goa_rise"].number, ev["opening_starts"].number);
  EXPECT_GT(ev["goa_rise"].number, ev["opening_starts"].number - 0.005);
  // Full opening and RVOT within one sample interval (1 ms) of today's run; the documented
  // 1302-shell RVOT (7.6 ms) lies inside.
  EXPECT_NEAR(ev["full_opening"].number, 0.123249, 1e-3);
  EXPECT_NEAR(j["rvot_ms"].number, 7.81, 1.0);
  // GOA within 3 % (the mesh study's acceptance) of today's 4.772 cm^2 and of the documented
  // 1302-shell maximum, 4.76 cm^2.
  EXPECT_NEAR(j["goa_max_cm2"].number / 4.772, 1, 0.03);
  EXPECT_NEAR(j["goa_max_cm2"].number / 4.76, 1, 0.03);
  EXPECT_EQ(j["baseline_plateau"].string, "pre-opening");
  EXPECT_NEAR(j["baseline_cm2"].number, 0.0035, 0.002);  // the healthy leaflet closes (0.37 mm^2 docs)
  EXPECT_TRUE(j["et_ms"].is_null());                     // not closed by 0.14 s
}
