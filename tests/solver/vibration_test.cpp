// Free vibration: the first natural frequency of a shell cantilever vs 1.875^2 sqrt(EI/(rho A L^4))
// (Euler-Bernoulli), and energy conservation of undamped motion (shells within 1 %, hexes within
// 0.5 % with IHQ 4 and 0.4 % with IHQ 6).
#include "solver_util.hpp"

namespace {
const double E = 210000, nu = 0.3, rho = 7.85e-9;
const double L = 100, W = 10, t = 1;
st::Grid g{20, 2, 0, L, W, 0};

std::string cantilever(double tend, double vtip) {
  std::vector<int> root;
  for (int j = 0; j <= g.ny; ++j) root.push_back(g.id(0, j, 0));
  std::string iv = "*INITIAL_VELOCITY_NODE\n";
  // First-mode-like start: velocity growing as (x/L)^2.
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const double s = double(i) / g.nx;
      iv += fmt::format("{:10d}{:10.4g}{:10.4g}{:10.6g}\n", g.id(i, j, 0), 0.0, 0.0, vtip * s * s);
    }
  return st::header(tend) + st::elastic(1, rho, E, nu) +
         fmt::format("*SECTION_SHELL\n         1         2     0.833         3\n{0:10.4g}{0:10.4g}{0:10.4g}{0:10.4g}\n", t) +
         "*PART\nplate\n         1         1         1\n" + st::shell_mesh(g) + st::node_set(1, root) +
         "*BOUNDARY_SPC_SET\n         1         0         1         1         1         1         1         1\n" + iv +
         "*END\n";
}
}  // namespace

TEST(Vibration, CantileverFirstFrequency) {
  const double I = W * t * t * t / 12, A = W * t;
  const double f1 = 1.875104 * 1.875104 / (2 * M_PI) * std::sqrt(E * I / (rho * A * L * L * L * L));
  const double T = 1 / f1;
  st::Run r(cantilever(4.2 * T, 10.0));
  const auto tip = r.node(g.id(g.nx, 0, 0));
  std::vector<double> crossings;
  double last = 0, last_t = 0;
  r.until(4.2 * T, [&] {
    const double w = r.s().z[tip] - r.model->z0[tip];
    if (last > 0 && w <= 0) crossings.push_back(last_t + (r.s().time - last_t) * last / (last - w));
    last = w;
    last_t = r.s().time;
  });
  ASSERT_GE(crossings.size(), 3u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  // 20 elements along the length resolve the first mode to well under 1 %; 2 % tolerance.
  EXPECT_NEAR(1 / period, f1, 0.02 * f1) << "measured " << 1 / period << " Hz";
}

TEST(Vibration, UndampedEnergyIsConserved) {
  st::Run r(cantilever(0.03, 10.0));
  const double e0 = r.s().energy.total();
  ASSERT_GT(e0, 0);
  double worst = 0;
  r.until(0.03, [&] { worst = std::max(worst, std::fabs(r.s().energy.total() / e0 - 1)); });
  std::printf("shell free vibration: largest |E/E0 - 1| %.4g\n", worst);
  EXPECT_LT(worst, 0.01) << "largest deviation of the energy ratio from 1";
  // The energy moved between kinetic and internal (the beam really vibrated).
  EXPECT_GT(r.s().energy.internal, 0.0);
}

TEST(Vibration, UndampedHexEnergyIsConserved) {
  // A clamped hex cantilever swinging freely, with both stiffness hourglass forms (elastic, so
  // their work is stored, not dissipated): IHQ 4 at LS-DYNA's default QM 0.1 (QM 1 makes this
  // coarse beam unstable), IHQ 6 at QM 1. The energy ratio oscillates about 1 with the motion (no
  // secular drift): measured at most 0.49 % off with IHQ 4 (half the energy is in the hourglass
  // modes of this 2 x 2 section) and 0.37 % with IHQ 6; the README gives 0.5 % and 0.4 %.
  st::Grid h{10, 2, 2, 100, 10, 10};
  for (const auto& [ihq, qm] : {std::pair{4, 0.1}, std::pair{6, 1.0}}) {
    std::string d = st::header(0.01, 0.8) + st::elastic(1, rho, E, nu) +
                    fmt::format("*SECTION_SOLID\n         1         1\n*HOURGLASS\n         1{:10d}{:10.4g}\n", ihq, qm) +
                    "*PART\nbeam\n         1         1         1         0         1\n" + st::hex_mesh(h) +
                    st::clamped_and_swinging(h, 100.0) + "*END\n";
    st::Run r(d);
    const double e0 = r.s().energy.total();
    double worst = 0;
    r.until(0.01, [&] { worst = std::max(worst, std::fabs(r.s().energy.total() / e0 - 1)); });
    std::printf("hex free vibration, IHQ %d: largest |E/E0 - 1| %.4g\n", ihq, worst);
    EXPECT_LT(worst, ihq == 4 ? 0.005 : 0.004) << "IHQ " << ihq;
    EXPECT_GT(r.s().energy.internal, 0.0);
  }
}
