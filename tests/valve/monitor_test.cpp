// The valve monitor end to end: a hand-made deck whose "free edge" nodes move with prescribed
// motion, run through run_with_observers, gives a known GOA history and known opening/closing
// times; bad *VALSALVA_VALVE input stops the run with its deck location.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "app/run_support.hpp"
#include "parser/reader.hpp"
#include "tests/cdb/json.hpp"
#include "valve/monitor.hpp"
#include "valve_test_util.hpp"

using namespace valsalva;

namespace {

const double kR0 = 10, kA = kR0 * 0.5, kB = kR0 * std::sqrt(3.0) / 2;  // commissures at +-60 degrees

/// Displacement of the middle free-edge node along x (mm): 0, up to 4 between 1 and 3 ms, held to
/// 30 ms, down to 0.4 at 50 ms, held (the post-closure plateau spans more than the 20 ms the
/// baseline needs; the closing crossings lie 1 and 2 ms from the corners, 2 and 4 samples, so that
/// the interpolation between samples never spans a corner).
double x_of(double t) {
  const double ms = t * 1e3;
  if (ms <= 1) return 0;
  if (ms <= 3) return 4 * (ms - 1) / 2;
  if (ms <= 30) return 4;
  if (ms <= 50) return 4 - 3.6 * (ms - 30) / 20;
  return 0.4;
}
/// GOA of the polygon axis -> (kA, kB) -> (x, 0) -> (kA, -kB) -> axis, times 3, in cm^2.
double goa_of(double x) { return 3 * kB * x / 100; }

/// Three small cubes: one with a corner at each commissure (fixed), one with a corner at the
/// middle free-edge node (moved rigidly along x). `valve` is the *VALSALVA_VALVE block.
std::string deck_text(const std::string& valve, const std::string& set_title = "edge") {
  std::ostringstream s;
  s << "*KEYWORD\n*TITLE\nvalve monitor test\n*CONTROL_TERMINATION\n     0.080\n*CONTROL_TIMESTEP\n"
    << "                 0.5\n*MAT_ELASTIC\n         1   1.0e-09       1.0       0.3\n*SECTION_SOLID\n"
    << "         1         2\n*PART\nleaflet\n         1         1         1\n*NODE\n";
  const double corner[3][2] = {{kA, kB}, {0, 0}, {kA, -kB}};
  const double off[8][3] = {{0, 0, -0.5}, {0.5, 0, -0.5}, {0.5, 0.5, -0.5}, {0, 0.5, -0.5},
                            {0, 0, 0},    {0.5, 0, 0},    {0.5, 0.5, 0},    {0, 0.5, 0}};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 8; ++k)
      s << fmt::format("{:8d}{:16.8f}{:16.8f}{:16.8f}\n", 8 * c + k + 1, corner[c][0] + off[k][0],
                       corner[c][1] + off[k][1], off[k][2]);
  s << "*ELEMENT_SOLID\n";
  for (int c = 0; c < 3; ++c) {
    s << fmt::format("{:8d}{:8d}", c + 1, 1);
    for (int k = 0; k < 8; ++k) s << fmt::format("{:8d}", 8 * c + k + 1);
    s << "\n";
  }
  // Free edge: the cubes' top corner at offset (0, 0, 0), node 5 of each cube.
  s << "*SET_NODE_LIST_TITLE\n" << set_title << "\n        10\n         5        13        21\n";
  s << "*SET_NODE_LIST\n        11\n";
  for (int k : {1, 2, 3, 4, 5, 6, 7, 8}) s << fmt::format("{:10d}", k);
  s << "\n";
  for (int k : {17, 18, 19, 20, 21, 22, 23, 24}) s << fmt::format("{:10d}", k);
  s << "\n*SET_NODE_LIST\n        12\n";
  for (int k : {9, 10, 11, 12, 13, 14, 15, 16}) s << fmt::format("{:10d}", k);
  s << "\n*BOUNDARY_SPC_SET\n        11         0         1         1         1\n";
  s << "*BOUNDARY_PRESCRIBED_MOTION_SET\n        12         1         2         1\n";
  s << "*DEFINE_CURVE\n         1\n";
  for (double ms : {0.0, 1.0, 3.0, 30.0, 50.0, 100.0}) s << fmt::format("{:20.10g}{:20.10g}\n", ms * 1e-3, x_of(ms * 1e-3));
  s << "*DEFINE_CURVE_TITLE\nLV pressure\n       101\n                 0.0              0.0100\n"
    << "                 1.0              0.0100\n";
  s << valve << "*END\n";
  return s.str();
}

const char* kValve =
    "*VALSALVA_VALVE\n"
    "$     NSID       PID      LCLV      LCAO      MULT       DTS     ANGLE\n"
    "        10         1       101         0       3.0    0.0005      60.0\n"
    "       0.0       0.0       0.0       0.0       0.0       1.0\n"
    "       1.0       0.0       0.0         2         0\n"
    "      0.05      0.90      0.05\n";

deck::Deck read(const std::string& text, const std::string& name) {
  deck::Diagnostics diag;
  deck::Deck d = deck::read_deck_text(text, name, diag);
  for (const auto& x : diag.all()) ADD_FAILURE() << x.format();
  return d;
}

}  // namespace

TEST(ValveMonitor, PrescribedFreeEdgeGivesKnownGoaHistory) {
  valvetest::TempDir dir("monitor");
  const deck::Deck d = read(deck_text(kValve), dir.file("edge.k"));
  const auto r = valvetest::run_quietly(d, dir.file("out"));
  ASSERT_EQ(r.status, 0) << r.message;

  // goa.csv: every sample on the analytic history.
  std::istringstream csv(valvetest::read_text(dir.file("out/goa.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "time_s,goa_cm2");
  int rows = 0;
  double last_t = -1;
  while (std::getline(csv, line)) {
    double t = 0, g = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &t, &g), 2) << line;
    EXPECT_NEAR(g, goa_of(x_of(t)), 1e-6 + 1e-6 * g) << "t = " << t;
    EXPECT_GT(t, last_t);
    last_t = t;
    ++rows;
  }
  EXPECT_GE(rows, 155);                // every 0.5 ms (a little more: each at the first step after it
  EXPECT_NEAR(last_t, 0.080, 1e-4);    // is due) over 80 ms

  // valve_metrics.json: the trapezoid's events (samples every 0.5 ms, at the first step after
  // each due time: crossings within a step or two of the exact ones).
  const auto j = testjson::Parser(valvetest::read_text(dir.file("out/valve_metrics.json"))).parse();
  EXPECT_NEAR(j["goa_max_cm2"].number, goa_of(4), 1e-9);
  EXPECT_NEAR(j["t_goa_max_s"].number, 0.003, 1e-4);
  EXPECT_NEAR(j["regurgitant_area_cm2"].number, goa_of(0.4), 1e-9);
  // Levels from the baseline (x = 0.4 after closure): x = 0.4 + 0.05 x 3.6 and 0.4 + 0.9 x 3.6.
  const double x_lo = 0.4 + 0.05 * 3.6, x_hi = 0.4 + 0.9 * 3.6;
  EXPECT_NEAR(j["baseline_cm2"].number, goa_of(0.4), 1e-9);
  const double t_open = 1.0 + x_lo / 2, t_full = 1.0 + x_hi / 2;
  const double t_cs = 30 + (4 - x_hi) / 0.18, t_closed = 30 + (4 - x_lo) / 0.18;
  EXPECT_TRUE(j["events_s"]["gradient_positive"].is_null());  // no aortic pressure curve: no check
  EXPECT_NEAR(j["et_ms"].number, t_closed - t_open, 0.05);
  EXPECT_NEAR(j["rvot_ms"].number, t_full - t_open, 0.05);
  EXPECT_NEAR(j["rvct_ms"].number, t_closed - t_cs, 0.05);
  EXPECT_TRUE(j["complete"].boolean);
  EXPECT_EQ(j["run_status"].number, 0);
  // A rigidly moved element carries no stress; the belly element is the moving cube.
  EXPECT_NEAR(j["stress"]["belly"]["at_max_opening"]["von_mises_mpa"].number, 0.0, 1e-9);
  EXPECT_EQ(j["stress"]["belly"]["element"].number, 2);

  std::string why;
  EXPECT_TRUE(valvetest::well_formed_xml(valvetest::read_text(dir.file("out/goa.svg")), &why)) << why;
  EXPECT_TRUE(valvetest::well_formed_xml(valvetest::read_text(dir.file("out/goa_systole.svg")), &why)) << why;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/goa.csv.tmp")));
}

TEST(ValveMonitor, BadKeywordStopsTheRunWithItsLocation) {
  valvetest::TempDir dir("bad");
  std::string bad = kValve;
  bad.replace(bad.find("        10         1"), 20, "        99         1");  // no node set 99
  const deck::Deck d = read(deck_text(bad), dir.file("bad.k"));
  solver::RunOptions opt;
  opt.out_dir = dir.file("out");
  opt.quiet = true;
  const auto r = app::run_with_observers(d, opt);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.message.find("bad.k:"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("NSID 99"), std::string::npos) << r.message;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/d3plot")));  // nothing was run

  std::string wrong_part = kValve;
  wrong_part.replace(wrong_part.find("        10         1"), 20, "        10         7");
  valve::MonitorSpec spec;
  EXPECT_NE(valve::monitor_spec(read(deck_text(wrong_part), dir.file("p.k")), false, spec).find("PID 7"),
            std::string::npos);
}

TEST(ValveMonitor, ForcedMeasuresUseTheDeckConventions) {
  valvetest::TempDir dir("forced");
  valve::MonitorSpec spec;
  // No *VALSALVA_VALVE and no set titled "free edge": --valve cannot guess.
  EXPECT_NE(valve::monitor_spec(read(deck_text(""), dir.file("a.k")), true, spec).find("--valve"), std::string::npos);
  // The generated decks' conventions: a node set titled "free edge ..." and a part "leaflet".
  const deck::Deck d = read(deck_text("", "free edge, commissure to commissure"), dir.file("b.k"));
  EXPECT_EQ(valve::monitor_spec(d, true, spec), "");
  EXPECT_EQ(spec.free_edge.size(), 3u);
  EXPECT_EQ(spec.leaflet_part, 1);
  solver::RunOptions opt;
  opt.out_dir = dir.file("out");
  opt.quiet = true;
  opt.valve = true;
  opt.tend = 0.004;
  const auto r = app::run_with_observers(d, opt);
  ASSERT_EQ(r.status, 0) << r.message;
  const auto j = testjson::Parser(valvetest::read_text(dir.file("out/valve_metrics.json"))).parse();
  EXPECT_NEAR(j["goa_max_cm2"].number, goa_of(4), 1e-9);
}
