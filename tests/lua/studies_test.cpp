// The study scripts end to end (scripts/c1_search.lua, sensitivity.lua, all_cases.lua) on a synthetic
// valve: a stub solver writes valve_metrics.json from a known GOA(C1, thickness, density), so the
// scripts' plumbing (arguments, runs, cache, map, reports) is checked without the explicit solver.
#include <sys/stat.h>

#include "tests/lua/lua_test_util.hpp"
#include "valve/cases.hpp"

namespace {

using valsalva::lua::State;

std::string script(const std::string& name) { return std::string(VALSALVA_SOURCE_DIR) + "/scripts/" + name; }

/// Runs a script in this process; returns its exit status (2 and the message in `err` on a Lua error).
int run_script(State& s, const std::string& name, const std::vector<std::string>& args, std::string* err) {
  int status = 0;
  if (!s.run_file(script(name), args, err, &status)) return 2;
  return status;
}

/// Reads a JSON file into the global `j`.
void load_json(State& s, const std::string& path) { ASSERT_EQ(lt::run(s, "j = valsalva.json.read('" + path + "')"), ""); }

double expr(State& s, const std::string& e) {
  EXPECT_EQ(lt::run(s, "v = " + e), "") << e;
  return lt::global_number(s, "v");
}

// The studies read the thesis cases from their one C++ declaration: every field by name, nil where the
// thesis gives none, and study.lua's target GOA is the declared one (0.936 cm² for the severe valve,
// which its own copy once gave as 0.94). Exact equality: the numbers are copied, not computed.
TEST(Studies, ThesisCasesComeFromTheirOneDeclaration) {
  State s{lt::host_options()};
  ASSERT_EQ(lt::run(s, "cases = valsalva.valve.cases(); study = require('study')"), "");
  const auto& cases = valsalva::valve::valve_cases();
  EXPECT_EQ(expr(s, "#cases"), static_cast<double>(cases.size()));
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const std::string l = "cases[" + std::to_string(i + 1) + "]";
    ASSERT_EQ(lt::run(s, "n, t, lb, fs = " + l + ".name, " + l + ".title, " + l + ".label, " + l + ".figures_source"), "");
    EXPECT_EQ(lt::global_string(s, "n"), c.name);
    EXPECT_EQ(lt::global_string(s, "t"), c.title);
    EXPECT_EQ(lt::global_string(s, "lb"), c.label);
    EXPECT_EQ(lt::global_string(s, "fs"), c.figures_source);
    EXPECT_EQ(expr(s, l + ".c1"), c.c1) << c.name;
    EXPECT_EQ(expr(s, l + ".thickness"), c.thickness) << c.name;
    EXPECT_EQ(expr(s, l + ".density"), c.density) << c.name;
    EXPECT_EQ(expr(s, l + ".goa_max_cm2"), c.goa_max_cm2) << c.name;
    EXPECT_EQ(expr(s, l + ".rvot_ms"), c.rvot_ms) << c.name;
    EXPECT_EQ(expr(s, l + ".dt2ms"), c.dt2ms) << c.name;
    EXPECT_EQ(expr(s, "study.thesis_case('" + c.name + "').goa"), c.goa_max_cm2) << c.name;
    EXPECT_EQ(expr(s, "study.thesis_case('" + c.name + "').c1"), c.c1) << c.name;
  }
  EXPECT_EQ(expr(s, "study.thesis_case('invitro_severe').goa"), 0.936);
  EXPECT_EQ(lt::run(s, "assert(study.thesis_case('invitro_moderate').t_closure_s == nil)"), "");
  // A script's edit of its copy does not reach the next call's.
  EXPECT_EQ(lt::run(s, "cases[1].c1 = 99; assert(valsalva.valve.cases()[1].c1 == 0.048)"), "");
}

TEST(Studies, C1SearchFindsTheSyntheticValvesC1) {
  lt::TempDir dir("c1");
  const std::string deck = dir.file("invivo_patient1.k", lt::valve_like_deck());
  const std::string counter = dir.path.string() + "/count", out = dir.path.string() + "/out";
  State s{lt::host_options(lt::synthetic_runner(counter))};
  std::string err;
  ASSERT_EQ(run_script(s, "c1_search.lua", {"--deck", deck, "--goa", "0.74", "--out", out, "--quiet"}, &err), 0) << err;
  load_json(s, out + "/c1_search.json");
  EXPECT_NEAR(expr(s, "j.c1_mpa") / 1.35, 1, 0.02);
  EXPECT_NEAR(expr(s, "j.goa_cm2_at_c1") / 0.74, 1, 0.01);
  EXPECT_EQ(expr(s, "j.runs"), lt::line_count(counter));
  EXPECT_EQ(expr(s, "#j.table.c1_mpa"), expr(s, "j.runs"));
  EXPECT_TRUE(lt::fs::exists(out + "/c1_search.svg"));
  EXPECT_TRUE(lt::fs::exists(out + "/c1_search.csv"));
  ASSERT_EQ(lt::run(s, "method = j.method"), "");
  EXPECT_EQ(lt::global_string(s, "method"), "brent");

  // The thesis method on the same cache: C1 values both methods visit are not run again.
  const int before = lt::line_count(counter);
  ASSERT_EQ(run_script(s, "c1_search.lua",
                       {"--deck", deck, "--goa", "0.74", "--out", out, "--method", "thesis", "--quiet"}, &err),
            0)
      << err;
  load_json(s, out + "/c1_search.json");
  EXPECT_NEAR(expr(s, "j.c1_mpa") / 1.35, 1, 0.02);
  EXPECT_LT(lt::line_count(counter) - before, expr(s, "j.runs"));  // 0.1 was cached
  // A rerun of the same study costs nothing.
  const int after = lt::line_count(counter);
  ASSERT_EQ(run_script(s, "c1_search.lua",
                       {"--deck", deck, "--goa", "0.74", "--out", out, "--method", "thesis", "--quiet"}, &err),
            0);
  EXPECT_EQ(lt::line_count(counter), after);
}

TEST(Studies, SensitivityTableLikeThesis451) {
  lt::TempDir dir("sens");
  // A stand-in for `valsalva valve deck --case NAME --thickness T -o FILE`: the template deck with
  // THICK replaced (the real generator remeshes).
  std::string tmpl = lt::valve_like_deck();
  const std::string line = "R THICK   ";
  const auto at = tmpl.find(line);
  tmpl.replace(at, line.size() + 10, line + "@T@");
  const std::string tpl = dir.file("template.k", tmpl);
  const std::string gen = dir.file("gen.sh",
                                   "#!/bin/sh\n"
                                   "while [ $# -gt 0 ]; do\n"
                                   "  case $1 in --thickness) T=$2; shift;; -o) O=$2; shift;; esac; shift\n"
                                   "done\n"
                                   "sed \"s/@T@/$T/\" " + tpl + " > \"$O\"\n");
  ::chmod(gen.c_str(), 0755);
  const std::string deck = dir.file("invivo_patient1.k", lt::valve_like_deck());
  const std::string out = dir.path.string() + "/out";
  State s{lt::host_options(lt::synthetic_runner())};
  std::string err;
  ASSERT_EQ(run_script(s, "sensitivity.lua",
                       {"--deck", deck, "--goa", "0.74", "--generator", gen, "--out", out, "--jobs", "3"}, &err),
            0)
      << err;
  load_json(s, out + "/sensitivity.json");
  ASSERT_EQ(lt::run(s, "rows = {}\nfor _, r in ipairs(j.rows) do rows[r.name] = r end"), "");
  const double base = expr(s, "j.baseline_c1_mpa");
  EXPECT_NEAR(base / 1.35, 1, 0.02);
  // Thickness: C1 falls as the leaflet thickens (stiffness ~ C1 T² in the synthetic valve).
  EXPECT_NEAR(expr(s, "rows['t=1.5'].c1_mpa") / (1.35 / 0.5625), 1, 0.03);
  EXPECT_NEAR(expr(s, "rows['t=2'].c1_mpa") / base, 1, 0.02);
  EXPECT_NEAR(expr(s, "rows['t=2.5'].c1_mpa") / (1.35 / 1.5625), 1, 0.03);
  EXPECT_GT(expr(s, "rows['t=1.5'].c1_change_pct"), 50);
  EXPECT_LT(expr(s, "rows['t=2.5'].c1_change_pct"), -25);
  // GOA ±10 %: the J shape makes the low side far more sensitive (thesis: -7.4 % / +59 %).
  EXPECT_LT(expr(s, "rows['goa+10%'].c1_change_pct"), 0);
  EXPECT_GT(expr(s, "rows['goa-10%'].c1_change_pct"), -expr(s, "rows['goa+10%'].c1_change_pct"));
  // Density: kg/m³ -> t/mm³, and the GOA at the baseline C1 as the thesis reports it.
  EXPECT_NEAR(expr(s, "rows['rho=1000'].goa_at_base_c1_cm2") / (lt::synthetic_goa(base, 2, 1.0e-9)), 1, 1e-9);
  EXPECT_NEAR(expr(s, "rows['rho=1500'].goa_at_base_c1_cm2") / (lt::synthetic_goa(base, 2, 1.5e-9)), 1, 1e-9);
  EXPECT_NEAR(expr(s, "rows['rho=1250'].c1_mpa") / base, 1, 1e-9);  // the deck's own density: the same runs
  EXPECT_EQ(expr(s, "rows['t=1.5'].thesis_change_pct"), 93.4);
  EXPECT_TRUE(lt::fs::exists(out + "/sensitivity.svg"));
  EXPECT_TRUE(lt::fs::exists(out + "/sensitivity.csv"));
}

TEST(Studies, AllCasesReportsEachCaseAndFailuresApart) {
  lt::TempDir dir("all");
  const char* cases[] = {"invitro_pericardial", "invitro_moderate", "invitro_severe",
                         "invivo_patient1",     "invivo_patient2",  "invivo_patient3"};
  for (const char* c : cases) dir.file(std::string("decks/") + c + ".k", lt::valve_like_deck());
  const std::string out = dir.path.string() + "/out";
  State s{lt::host_options(lt::synthetic_runner())};
  std::string err;
  // The synthetic valve's GOA never falls below 0.656 cm²: patient 3 (0.61 cm²) has no C1 and fails
  // alone, with status 3; the other five are reported.
  EXPECT_EQ(run_script(s, "all_cases.lua", {"--decks", dir.path.string() + "/decks", "--out", out, "--jobs", "3"}, &err), 3)
      << err;
  load_json(s, out + "/all_cases.json");
  EXPECT_EQ(expr(s, "#j.cases"), 6);
  for (int i = 1; i <= 5; ++i) {
    const std::string c = "j.cases[" + std::to_string(i) + "]";
    EXPECT_NEAR(expr(s, c + ".goa_cm2_at_c1") / expr(s, c + ".measured_goa_cm2"), 1, 0.01) << i;
    EXPECT_GT(expr(s, c + ".thesis_c1_mpa"), 0);
  }
  EXPECT_NEAR(expr(s, "j.cases[4].c1_mpa") / 1.35, 1, 0.02);  // patient 1 is the synthetic valve's own case
  ASSERT_EQ(lt::run(s, "e6 = j.cases[6].error"), "");
  EXPECT_NE(lt::global_string(s, "e6").find("the GOA stays above the target 0.61"), std::string::npos)
      << lt::global_string(s, "e6");
  EXPECT_TRUE(lt::fs::exists(out + "/all_cases.svg"));
  EXPECT_TRUE(lt::fs::exists(out + "/invivo_patient1/c1_search.svg"));
}

}  // namespace
