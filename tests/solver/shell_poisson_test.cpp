// Belytschko-Lin-Tsai shells across the Poisson ratio (issue 16 item 4: PR = 0 blew up): a damped
// cantilever strip under a ramped tip load vs Timoshenko beam theory, and the undamped free vibration
// of a cantilever strip (runs to the end, first frequency, energy) for PR = 0, 0.3, 0.49.
#include "solver_util.hpp"

namespace {
const double E = 200000, rho = 7.85e-9, t = 1, W = 10, kShrf = 0.8333;

/// A cantilever strip of nx x ny BT shells (NIP 5, SHRF 0.8333, no hourglass card: the default
/// viscous form), clamped at x = 0 (all six dof). `tail` adds the loads or initial velocities.
std::string strip(const st::Grid& g, double nu, double tend, const std::string& tail) {
  std::vector<int> root;
  for (int j = 0; j <= g.ny; ++j) root.push_back(g.id(0, j, 0));
  return st::header(tend) + st::elastic(1, rho, E, nu) +
         fmt::format("*SECTION_SHELL\n         1         2{0:10.4g}         5\n{1:10.4g}{1:10.4g}{1:10.4g}{1:10.4g}\n",
                     kShrf, t) +
         "*PART\nstrip\n         1         1         1\n" + st::shell_mesh(g) + st::node_set(1, root) +
         "*BOUNDARY_SPC_SET\n         1         0         1         1         1         1         1         1\n" + tail +
         "*END\n";
}

double mean_tip_z(const st::Run& r, const st::Grid& g) {
  double w = 0;
  for (int j = 0; j <= g.ny; ++j) {
    const auto n = r.node(g.id(g.nx, j, 0));
    w += r.s().z[n] - r.model->z0[n];
  }
  return w / (g.ny + 1);
}

/// Relative stiffening by the clamp, which holds the anticlastic curvature nu kappa of a narrow strip
/// (beam theory, E) over about one width W next to the root, where the plate modulus E / (1 - nu^2)
/// applies: that zone carries ~3 W / L of the tip-deflection integral int (L - x)^2 dx, so the strip
/// is at most 3 (W / L) nu^2 stiffer than the beam (0 for nu = 0, where beam and plate agree).
double clamp_stiffening(double nu, double L) { return 3 * W / L * nu * nu; }

/// Tip deflection under P (ramped in 10 ms, then damped to rest near critical for the first mode,
/// omega_1 = 512 /s) of a 20 x 2 strip of length 100, and the step at the end over the first step.
double cantilever_tip(double nu, double P, double* dt_ratio) {
  st::Grid g{20, 2, 0, 100, W, 0};
  std::vector<int> tip;
  for (int j = 0; j <= g.ny; ++j) tip.push_back(g.id(g.nx, j, 0));
  const std::string load = "*DAMPING_GLOBAL\n         0    1000.0\n" + st::node_set(2, tip) +
                           fmt::format("*LOAD_NODE_SET\n         2         3         1{:10.6g}\n", P / tip.size()) +
                           st::curve(1, {{0, 0}, {0.01, 1}, {1, 1}});
  st::Run r(strip(g, nu, 0.03, load));
  r.until(0.03);  // throws if the step collapses
  *dt_ratio = r.s().dt / r.s().dt0;
  return mean_tip_z(r, g);
}
}  // namespace

class ShellPoisson : public ::testing::TestWithParam<double> {};

TEST_P(ShellPoisson, CantileverTipLoadMatchesTimoshenko) {
  const double nu = GetParam(), L = 100, P = 1;
  const double I = W * t * t * t / 12, G = E / (2 * (1 + nu));
  const double timo = P * L * L * L / (3 * E * I) + P * L / (kShrf * G * W * t);
  double dt_ratio = 0;
  const double w = cantilever_tip(nu, P, &dt_ratio);
  EXPECT_GT(dt_ratio, 0.9) << "the step fell during the run";
  // Mesh error: 20 x 2 gives -0.090 %, 40 x 4 -0.058 % at nu = 0, so the mesh accounts for ~0.03 %
  // and the converged value is within 0.05 % of Timoshenko: 0.2 %. For nu != 0 the 20 x 2 mesh
  // (measured -0.05 % at 0.3, +0.01 % at 0.49; 40 x 4: -0.74 %, -1.45 %) must lie between the beam
  // value and the clamp-stiffened one.
  EXPECT_LE(w, timo * 1.002) << "nu " << nu;
  EXPECT_GE(w, timo * (1 - clamp_stiffening(nu, L) - 0.002)) << "nu " << nu;
}

TEST_P(ShellPoisson, UndampedFreeVibration) {
  const double nu = GetParam(), L = 50, V = 10;
  st::Grid g{10, 2, 0, L, W, 0};
  // First-mode-like start: v_z = V (x/L)^2 and the rotation rate that keeps the transverse shear
  // rate zero (w_y = -dv_z/dx), so the shear-rotation modes are not set ringing.
  std::string iv = "*INITIAL_VELOCITY_NODE\n";
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const double s = double(i) / g.nx;
      iv += fmt::format("{:10d}{:10.4g}{:10.4g}{:10.6g}{:10.4g}{:10.6g}\n", g.id(i, j, 0), 0.0, 0.0, V * s * s, 0.0,
                        -2 * V * s / L);
    }
  const double I = W * t * t * t / 12, A = W * t;
  const double f1 = 1.875104 * 1.875104 / (2 * M_PI) * std::sqrt(E * I / (rho * A * L * L * L * L));
  const double tend = 3.2 / f1;
  st::Run r(strip(g, nu, tend, iv));
  const double e0 = r.s().energy.total();
  ASSERT_GT(e0, 0);
  double worst = 0, last = 0, last_t = 0;
  std::vector<double> crossings;
  r.until(tend, [&] {  // throws if the step collapses
    worst = std::max(worst, std::fabs(r.s().energy.total() / e0 - 1));
    const double w = mean_tip_z(r, g);
    if (last > 0 && w <= 0) crossings.push_back(last_t + (r.s().time - last_t) * last / (last - w));
    last = w;
    last_t = r.s().time;
  });
  EXPECT_GT(r.s().dt / r.s().dt0, 0.9) << "the step fell during the run";
  // Undamped: the energy ratio stays within 0.5 % of 1 (measured <= 0.1 %; an instability grows it
  // by orders of magnitude).
  EXPECT_LT(worst, 0.005) << "nu " << nu;
  ASSERT_GE(crossings.size(), 3u);
  const double f = (crossings.size() - 1) / (crossings.back() - crossings.front());
  // Euler-Bernoulli f1 with the beam modulus (shear and rotary inertia move it < 0.3 %). Mesh error at
  // nu = 0: 10 x 2 gives -0.77 %, 20 x 4 -0.11 % (extrapolated +0.1 %): the 10 x 2 mesh is ~0.9 % low,
  // so 1.5 %; for nu != 0 the clamp zone may raise f by up to half the stiffening.
  EXPECT_GE(f, f1 * (1 - 0.015)) << "nu " << nu;
  EXPECT_LE(f, f1 * (1 + 0.015 + 0.5 * clamp_stiffening(nu, L))) << "nu " << nu;
}

INSTANTIATE_TEST_SUITE_P(PR, ShellPoisson, ::testing::Values(0.0, 0.3, 0.49), [](const auto& i) {
  return i.param == 0 ? std::string("0") : i.param < 0.4 ? std::string("0_3") : std::string("0_49");
});
