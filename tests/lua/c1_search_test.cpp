// The C1 search (scripts/lib/c1.lua) against synthetic J-shaped GOA(C1) curves like thesis Fig. 4.5:
// a known C1 is recovered, the final GOA matches the target, both methods converge, and Brent needs
// fewer forward runs than the thesis's fixed steps.
#include "tests/lua/lua_test_util.hpp"

namespace {

using valsalva::lua::State;

/// Curves GOA(C1) in Lua: patient 1's exponential J (0.74 cm² at 1.35 MPa, 0.803 at 1.25, 0.657 at
/// 2.15, thesis §4.5.1), a power law through the pericardial point (6.03 cm² at 0.048 MPa) and a
/// softer exponential with a low asymptote (the severe cases' range).
const char* const kCurves =
    "c1 = require('c1')\n"
    "curves = {\n"
    "  patient1 = function(c) return 0.65605 + 160.867 * math.exp(-5.59858 * c) end,\n"
    "  power = function(c) return 6.03 * (c / 0.048) ^ -0.5 end,\n"
    "  severe = function(c) return 0.4 + 3 * math.exp(-c / 2.0) end,\n"
    "}\n"
    "function counted(f) local n = 0; return function(c) n = n + 1; return f(c) end, function() return n end end\n";

struct Search : ::testing::Test {
  State lua{lt::host_options()};
  void SetUp() override { ASSERT_EQ(lt::run(lua, kCurves), ""); }
  /// Runs one search of curve `curve` for the GOA at `c1_true`; sets globals c, g, target, runs, calls.
  std::string search(const std::string& curve, double c1_true, const std::string& method, const std::string& extra = "") {
    return lt::run(lua, "local f, calls_of = counted(curves." + curve + ")\n"
                        "target = curves." + curve + "(" + std::to_string(c1_true) + ")\n"
                        "local r = c1.search(f, target, {method = '" + method + "', start = 0.1" + extra + "})\n"
                        "c, g, runs, calls, converged = r.c1, r.goa, r.runs, calls_of(), r.converged\n"
                        "tbl_sorted = true\n"
                        "for i = 2, #r.table do tbl_sorted = tbl_sorted and r.table[i - 1].c1 < r.table[i].c1 end\n"
                        "tbl_n = #r.table\n");
  }
  double num(const char* n) { return lt::global_number(lua, n); }
};

TEST_F(Search, BrentRecoversAKnownC1) {
  struct Case {
    const char* curve;
    double c1;
  };
  // Points where the curve is not flat (|d ln GOA / d ln C1| >~ 0.5): there, C1 is identifiable.
  for (const Case& k : {Case{"patient1", 1.35}, Case{"patient1", 1.25}, Case{"patient1", 0.9}, Case{"power", 0.048},
                        Case{"power", 1.0}, Case{"power", 7.38}, Case{"severe", 3.25}, Case{"severe", 1.0}}) {
    SCOPED_TRACE(std::string(k.curve) + " at C1 = " + std::to_string(k.c1));
    ASSERT_EQ(search(k.curve, k.c1, "brent"), "");
    EXPECT_NEAR(num("c") / k.c1, 1.0, 0.02);                 // C1 within 2 %
    EXPECT_NEAR(num("g") / num("target"), 1.0, 0.01);        // the final run's GOA within 1 %
    EXPECT_EQ(lt::global_string(lua, "converged"), "true");
    EXPECT_EQ(num("runs"), num("calls"));                    // every forward run is counted, none repeated
    EXPECT_EQ(num("tbl_n"), num("runs"));
    EXPECT_EQ(lt::global_string(lua, "tbl_sorted"), "true");
    EXPECT_LE(num("runs"), 12);
  }
}

TEST_F(Search, FirstStepFromThePriorSlopeBrackets) {
  // The damped patient-1 shell model falls as C1^-0.45 near its thesis C1 (docs/valve.md): from
  // 0.6 MPa the first step (prior slope -0.5, 30 % overshoot) brackets 1.35, and Brent finishes.
  ASSERT_EQ(lt::run(lua, "curves.shell = function(c) return 0.2859 * (c / 1.435) ^ -0.45 end"), "");
  ASSERT_EQ(search("shell", 1.35, "brent", ", start = 0.6, tol = 0.005"), "");
  EXPECT_NEAR(num("c") / 1.35, 1.0, 0.01);
  EXPECT_LE(num("runs"), 5);
}

TEST_F(Search, ThesisMethodConvergesWithMoreRuns) {
  // Patient 1, from 0.1 MPa in 0.1 MPa steps (as Fig. 4.3 would be run): brackets 1.35 between 1.3
  // and 1.4, interpolates linearly, checks the interpolated C1 with one more run.
  ASSERT_EQ(search("patient1", 1.35, "thesis"), "");
  const double thesis_runs = num("runs");
  EXPECT_NEAR(num("c") / 1.35, 1.0, 0.02);
  EXPECT_NEAR(num("g") / num("target"), 1.0, 0.01);
  EXPECT_EQ(thesis_runs, 15);  // 0.1 .. 1.4 (14 runs) + the interpolated C1
  ASSERT_EQ(search("patient1", 1.35, "brent"), "");
  const double brent_runs = num("runs");
  EXPECT_LT(brent_runs, thesis_runs);
  EXPECT_LE(brent_runs, 11);

  // The severe curve at 3.25 MPa: 33 fixed steps against a handful.
  ASSERT_EQ(search("severe", 3.25, "thesis"), "");
  EXPECT_NEAR(num("c") / 3.25, 1.0, 0.02);
  const double severe_thesis = num("runs");
  ASSERT_EQ(search("severe", 3.25, "brent"), "");
  EXPECT_LE(num("runs") * 3, severe_thesis);
}

TEST_F(Search, ThesisInterpolationIsLinear) {
  // On a straight GOA(C1) the interpolation is exact; the check run then hits the target.
  ASSERT_EQ(lt::run(lua, "local f = function(c) return 3 - c end\n"
                         "local r = c1.thesis(f, 1.55, {start = 0.2, step = 0.2})\n"
                         "c, g, runs = r.c1, r.goa, r.runs\n"),
            "");
  EXPECT_NEAR(num("c"), 1.45, 1e-12);
  EXPECT_NEAR(num("g"), 1.55, 1e-12);
  EXPECT_EQ(num("runs"), 9);  // 0.2 .. 1.6, then 1.45
}

TEST_F(Search, StartOnEitherSide) {
  // A start above the answer (GOA already below the target) searches downwards, in both methods.
  ASSERT_EQ(search("power", 0.048, "brent", ", start = 5"), "");
  EXPECT_NEAR(num("c") / 0.048, 1.0, 0.02);
  ASSERT_EQ(search("power", 0.048, "thesis", ", start = 5"), "");
  EXPECT_NEAR(num("g") / num("target"), 1.0, 0.05);
}

TEST_F(Search, BatchedEvaluations) {
  // With jobs = 3 the bracketing evaluates three candidates per round through goa_of_many.
  ASSERT_EQ(lt::run(lua, "local batches = 0\n"
                         "local many = function(list) batches = batches + 1; local out = {}\n"
                         "  for i, c in ipairs(list) do out[i] = curves.severe(c) end; return out end\n"
                         "local r = c1.brent(curves.severe, curves.severe(3.25), {start = 0.1, jobs = 3, goa_of_many = many})\n"
                         "c, nb = r.c1, batches\n"),
            "");
  EXPECT_NEAR(num("c") / 3.25, 1.0, 0.02);
  EXPECT_GE(num("nb"), 1);
}

TEST_F(Search, UnreachableTargetIsAClearError) {
  // The asymptote of patient 1's curve is 0.656 cm²: a GOA of 0.5 has no C1.
  const std::string e = lt::run(lua, "c1.brent(curves.patient1, 0.5, {start = 0.1})");
  EXPECT_NE(e.find("the GOA stays above the target 0.5"), std::string::npos) << e;
  const std::string t = lt::run(lua, "c1.thesis(curves.patient1, 0.5, {start = 0.1, max_runs = 30})");
  EXPECT_NE(t.find("no convergence within 30 runs"), std::string::npos) << t;
  const std::string nan = lt::run(lua, "c1.brent(function() return 0/0 end, 1)");
  EXPECT_NE(nan.find("not a usable number"), std::string::npos) << nan;
}

TEST_F(Search, FlatEndIsReportedAsUncertain) {
  // Near the asymptote, a 1 % GOA error moves C1 by tens of percent (the thesis's -10 % GOA case gives
  // +59 %): the search says so through log_slope / c1_uncertainty_pct.
  ASSERT_EQ(lt::run(lua, "local r = c1.brent(curves.patient1, 0.657, {start = 0.1})\n"
                         "unc, near = r.c1_uncertainty_pct, math.abs(r.goa / 0.657 - 1)\n"
                         "local s = c1.brent(curves.patient1, 0.74, {start = 0.1})\n"
                         "unc_ok = s.c1_uncertainty_pct\n"),
            "");
  EXPECT_LE(num("near"), 0.01);
  EXPECT_GT(num("unc"), 20);
  EXPECT_LT(num("unc_ok"), 2);
}

}  // namespace
