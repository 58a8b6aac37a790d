// Mass scaling (*CONTROL_TIMESTEP DT2MS, MS1ST; *CONTROL_TERMINATION ENDMAS). An element's step
// is L / c with c^2 = E / rho (nu = 0, at rest: no bulk viscosity), and it grows with sqrt(rho), so
// reaching a target step T takes the mass m ((T / dt_e)^2 - 1). Scaled elements carry waves at
// c sqrt(m / (m + added)).
#include <fstream>
#include <sstream>

#include "../parser/test_util.hpp"
#include "solver_util.hpp"

namespace {
const double E = 210000, rho = 7.85e-9;  // MPa, t/mm^3
const double c = std::sqrt(E / rho);      // mm/s

std::string controls(double tend, double dt2ms, int ms1st = 0, double endmas = 1e8) {
  return fmt::format(
      "*KEYWORD\n*CONTROL_TERMINATION\n{:.17g},{},{},{},{:.17g}\n"
      "*CONTROL_TIMESTEP\n{},{},{},{},{:.17g},{},{},{}\n",
      tend, 0, 0.0, 0.0, endmas, 0.0, 0.9, 0, 0.0, dt2ms, 0, 0, ms1st);
}

/// A bar of n elements along x, 1 x 1 mm in section; the first `thin` elements are 0.5 mm long.
std::string bar(int n, int thin, const std::string& head, double v0 = 0) {
  st::Grid g{n, 1, 1, double(n), 1.0, 1.0};
  auto x_of = [&](int i) { return i <= thin ? 0.5 * i : 0.5 * thin + (i - thin); };
  std::string d = head + st::elastic(1, rho, E, 0.0) + "*SECTION_SOLID\n         1         1\n*PART\nbar\n" +
                  "         1         1         1\n" +
                  st::hex_mesh(g, 1, [&](int i, int, int, double& x, double&, double&) { x = x_of(i); });
  if (v0 != 0) {
    std::vector<int> left;
    for (int j = 0; j <= 1; ++j)
      for (int k = 0; k <= 1; ++k) left.push_back(g.id(0, j, k));
    d += st::node_set(1, left) + "*BOUNDARY_PRESCRIBED_MOTION_SET\n         1         1         0         1\n" +
         st::curve(1, {{0, v0}, {1, v0}});
  }
  return d + "*END\n";
}
}  // namespace

// DT2MS < 0: only the elements whose step is below |DT2MS| gain mass, exactly enough to reach it.
TEST(MassScaling, OnlyElementsBelowTheTargetGainMass) {
  const double target = 0.8 / c;  // the 0.5 mm elements step at 0.5 / c, the 1 mm ones at 1 / c
  st::Run r(bar(20, 4, controls(1, -target)));
  const double m_thin = rho * 0.5;
  EXPECT_NEAR(r.s().added_mass, 4 * m_thin * (0.8 * 0.8 / (0.5 * 0.5) - 1), 1e-9 * m_thin);
  EXPECT_NEAR(r.s().dt, 0.9 * target, 1e-9 * target);
  const auto& am = r.s().solids[0].added_mass;
  for (int q = 4; q < 20; ++q) EXPECT_EQ(am[static_cast<std::size_t>(q)], 0.0) << "element " << q + 1;
}

// DT2MS > 0: every element is brought to the target. At twice the natural step each element
// weighs four times as much, and a wave runs at half the speed. A tension wave: in compression the
// bulk viscosity lowers the step of the elements in the front, which then gain mass too.
TEST(MassScaling, UniformScalingHalvesTheWaveSpeed) {
  const int n = 200;
  const double target = 2.0 / c, v0 = -1000;
  const double t = 0.6 * n / (0.5 * c);
  st::Run r(bar(n, 0, controls(t, target), v0));
  EXPECT_NEAR(r.s().added_mass, 3 * rho * n, 1e-9 * rho * n);
  EXPECT_NEAR(r.s().dt, 0.9 * target, 1e-9 * target);
  r.until(t);
  st::Grid g{n, 1, 1, double(n), 1.0, 1.0};
  int front = 0;
  auto v_of = [&](int i) {
    double v = 0;
    for (int j = 0; j <= 1; ++j)
      for (int k = 0; k <= 1; ++k) v += r.s().vx[r.node(g.id(i, j, k))] / 4;
    return v;
  };
  while (front < n && v_of(front) < v0 / 2) ++front;
  // The front spreads over a few elements, as without scaling (Wave.FrontSpeed...): 2 elements.
  EXPECT_NEAR(front, 0.5 * c * r.s().time, 2.0);
}

// Without MS1ST, elements that shorten under load keep gaining mass; with it, the mass found at
// t = 0 is kept. Compression lowers an element's step through the bulk viscosity.
TEST(MassScaling, FirstStepOnlyKeepsTheInitialMass) {
  const double target = 1.01 / c;  // just above the 1 mm elements' step: 2 % each at t = 0
  const double t = 20 / c;
  st::Run every(bar(40, 0, controls(t, -target, 0), 1000));
  st::Run first(bar(40, 0, controls(t, -target, 1), 1000));
  const double initial = 40 * rho * (1.01 * 1.01 - 1);
  EXPECT_NEAR(every.s().added_mass, initial, 1e-9 * initial);
  EXPECT_NEAR(first.s().added_mass, initial, 1e-9 * initial);
  every.until(t);
  first.until(t);
  EXPECT_GT(every.s().added_mass, 1.05 * initial);
  EXPECT_NEAR(first.s().added_mass, initial, 1e-9 * initial);
}

// ENDMAS: more added mass than ENDMAS percent of the model stops the run, naming the element.
TEST(MassScaling, EndMassStopsTheRun) {
  try {
    st::Run r(bar(10, 2, controls(1, -2.0 / c, 0, 100)));
    FAIL() << "expected the ENDMAS stop";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ENDMAS = 100 %"), std::string::npos) << msg;
    EXPECT_NE(msg.find("most to element 1 (part 1), 15 times its own mass"), std::string::npos) << msg;
  }
  // Below the limit the same deck runs.
  EXPECT_NO_THROW(st::Run(bar(10, 2, controls(1, -2.0 / c, 0, 1000))));
}

// Mass added during the run keeps each node's momentum: a free bar whose left half moves at
// 2000 mm/s into its resting right half has no external force, so its momentum stays m0 v0 while
// the compression lowers the steps of the elements it reaches and they gain mass (DT2MS just above
// the resting step). Mass added at the nodes' velocity would bring its own momentum: here
// +12 %, and in the healthy valve a collapsing leaflet element fed by it inverted at 0.6 ms.
TEST(MassScaling, AddedMassKeepsTheMomentum) {
  const int n = 40;
  const double t = 15 / c, v0 = 2000;
  st::Grid g{n, 1, 1, double(n), 1.0, 1.0};
  std::vector<int> left;
  for (int i = 0; i <= n / 2; ++i)
    for (int j = 0; j <= 1; ++j)
      for (int k = 0; k <= 1; ++k) left.push_back(g.id(i, j, k));
  const std::string deck = controls(t, -1.01 / c) + st::elastic(1, rho, E, 0.0) +
                           "*SECTION_SOLID\n         1         1\n*PART\nbar\n         1         1         1\n" +
                           st::hex_mesh(g, 1) + st::node_set(1, left) +
                           fmt::format("*INITIAL_VELOCITY\n{:10d}\n{:10.4g}\n", 1, v0) + "*END\n";
  st::Run r(deck);
  auto momentum = [&] {
    double p = 0;
    for (std::size_t i = 0; i < r.s().vx.size(); ++i) p += r.s().mass[i] * r.s().vx[i];
    return p;
  };
  const double p0 = momentum(), m0 = r.s().added_mass;
  r.until(t);
  ASSERT_GT(r.s().added_mass, 1.5 * m0) << "the test needs mass added during the run";
  EXPECT_NEAR(momentum(), p0, 1e-9 * std::fabs(p0));
}

// DT2MSLC: a curve of |DT2MS| against time that can only raise it. The bar at rest: until t1 the
// curve (below |DT2MS|) changes nothing, the 4 thin elements take 0.8^2 / 0.5^2 - 1 of their mass;
// from t1 the target is 1.2 / c, so they take 1.2^2 / 0.5^2 - 1 and the 16 others 1.2^2 - 1.
TEST(MassScaling, CurveRaisesTheTargetOverTime) {
  const double t1 = 10 / c, m_thin = rho * 0.5, m1 = rho;
  const std::string lc = st::curve(7, {{0, 0.5 / c}, {t1, 0.5 / c}, {1.001 * t1, 1.2 / c}, {1, 1.2 / c}});
  auto head = [&](int lcid) {
    return fmt::format("*KEYWORD\n*CONTROL_TERMINATION\n{:.17g}\n*CONTROL_TIMESTEP\n{},{},{},{},{:.17g}\n{},{}\n",
                       1.0, 0.0, 0.9, 0, 0.0, -0.8 / c, 0.0, lcid) +
           lc;
  };
  st::Run plain(bar(20, 4, head(0))), raised(bar(20, 4, head(7)));
  const double before = 4 * m_thin * (0.64 / 0.25 - 1);
  EXPECT_NEAR(raised.s().added_mass, before, 1e-9 * m_thin);
  raised.until(0.9 * t1);
  plain.until(0.9 * t1);
  EXPECT_EQ(raised.s().added_mass, plain.s().added_mass);
  EXPECT_EQ(raised.s().dt, plain.s().dt);
  raised.until(1.5 * t1);
  const double after = 4 * m_thin * (1.44 / 0.25 - 1) + 16 * m1 * (1.44 - 1);
  EXPECT_NEAR(raised.s().added_mass, after, 1e-9 * after);
  EXPECT_NEAR(raised.s().dt, 0.9 * 1.2 / c, 1e-9 / c);
  // A DT2MSLC that names no curve is an input error, not a silently unscaled run.
  try {
    st::Run bad(bar(20, 4, head(8)));
    FAIL() << "expected an error for the missing curve";
  } catch (const valsalva::solver::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("*CONTROL_TIMESTEP field DT2MSLC: curve 8 is not a *DEFINE_CURVE"),
              std::string::npos)
        << e.what();
  }
}

// The run's messages say where the mass went, per part: the bar's 4 thin elements each gain
// 0.8^2 / 0.5^2 - 1 = 1.56 times their mass (0.5 rho), 3.12 rho of the part's 8 rho (39 %).
TEST(MassScaling, MessagesNameTheAddedMassByPart) {
  vt::TempDir t("ms_parts");
  const std::string deck = t.file("bar.k", bar(10, 4, controls(1e-6, -0.8 / c)));
  auto r = vt::run_cli("run " + deck + " --out " + (t.path / "o").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(t.path / "o" / "messages");
  std::stringstream m;
  m << f.rdbuf();
  EXPECT_NE(m.str().find("added mass by part: part 1 (bar) +39 % of its mass (4 of 10 elements; most to element 1, "
                         "1.56 times its own)\n"),
            std::string::npos)
      << m.str();
}

// What run does not implement stops the build with the keyword's location, also when a value is
// set after reading (as a Lua script does): DT2MSF, ENDMAS < 0 (a curve), shell bulk viscosity.
TEST(MassScaling, UnimplementedOptionsAreRefused) {
  auto refusal = [](const std::string& text, const char* field, double value) {
    valsalva::deck::Diagnostics diag;
    valsalva::deck::Deck d = valsalva::deck::read_deck_text(text, "ms.k", diag);
    EXPECT_TRUE(diag.ok());
    if (field)
      for (auto& r : d.records)
        if (r.keyword == "*CONTROL_TIMESTEP") r.set(field, value);
    try {
      valsalva::solver::build_model(d);
    } catch (const valsalva::solver::ModelError& e) {
      return std::string(e.what());
    }
    return std::string("(built)");
  };
  const std::string ok = bar(4, 0, controls(1e-6, 0));
  EXPECT_EQ(refusal(ok, nullptr, 0), "(built)");
  EXPECT_EQ(refusal(ok, "DT2MSF", 0), "(built)");
  EXPECT_EQ(refusal(ok, "DT2MSF", 0.5),
            "ms.k:5: error: *CONTROL_TIMESTEP field DT2MSF = 0.5: DT2MS as a factor of the initial step is not "
            "implemented by run; expected 0 (the default, or blank)");
  EXPECT_NE(refusal(bar(4, 0, controls(1e-6, 0, 0, -3)), nullptr, 0)
                .find("ms.k:3: error: *CONTROL_TERMINATION field ENDMAS < 0 (a curve) is not supported by run"),
            std::string::npos);
  EXPECT_NE(refusal(bar(4, 0, controls(1e-6, 0) + "*CONTROL_BULK_VISCOSITY\n1.5,0.06,-2\n"), nullptr, 0)
                .find("ms.k:7: error: *CONTROL_BULK_VISCOSITY field TYPE = -2: bulk viscosity in shells"),
            std::string::npos);
}
