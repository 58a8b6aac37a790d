// A nearly incompressible *MAT_HEART_TISSUE cube written with LS-DYNA's defaults (issue 16, item 5):
// one one-point hex, 1 mm, symmetry conditions on the faces x = 0, y = 0, z = 0, pulled along x by a
// prescribed velocity, no *CONTROL_TIMESTEP (TSSFAC 0.9), no *HOURGLASS (IHQ 1), default bulk
// viscosity. It must run to the end with fibres across and along the pull, its step must not jump
// with the sign of tr D, and its stress must be the law's uniaxial response, solved here by Newton's
// method for the lateral stretches from the closed-form principal stresses.
#include <array>
#include <cmath>

#include "solver_util.hpp"

namespace {

// C 0.5 MPa with the thesis exponents; P = 2000 C makes the tissue nearly incompressible.
struct Tissue {
  double c = 0.5, b1 = 10.446, b2 = 1.925, b3 = 1.925, p = 1000, rho = 1e-9;
};

// Principal Cauchy stresses for stretches l along the global axes with the fibre along axis f
// (sheet and normal the other two, both b2): W = C/2 (e^Q - 1) + P/4 (J^2 - 1 - 2 ln J),
// Q = sum b_i E_i^2, E_i = (l_i^2 - 1)/2, sigma_i = l_i^2 C e^Q b_i E_i / J + P/2 (J - 1/J).
std::array<double, 3> principal(const Tissue& m, int f, const std::array<double, 3>& l) {
  std::array<double, 3> b{m.b2, m.b2, m.b2}, e{}, s{};
  b[f] = m.b1;
  double q = 0;
  for (int i = 0; i < 3; ++i) {
    e[i] = 0.5 * (l[i] * l[i] - 1);
    q += b[i] * e[i] * e[i];
  }
  const double J = l[0] * l[1] * l[2];
  for (int i = 0; i < 3; ++i) s[i] = l[i] * l[i] * m.c * std::exp(q) * b[i] * e[i] / J + 0.5 * m.p * (J - 1 / J);
  return s;
}

// Uniaxial stress along x at stretch lx: the lateral stretches with sigma_yy = sigma_zz = 0, by
// Newton's method (central-difference Jacobian) from the incompressible guess 1 / sqrt(lx).
std::array<double, 3> uniaxial(const Tissue& m, int f, double lx) {
  std::array<double, 3> l{lx, 1 / std::sqrt(lx), 1 / std::sqrt(lx)};
  for (int it = 0; it < 50; ++it) {
    const auto s = principal(m, f, l);
    double Jm[2][2];
    for (int k = 0; k < 2; ++k) {
      const double h = 1e-7;
      auto lp = l, lm = l;
      lp[1 + k] += h;
      lm[1 + k] -= h;
      const auto sp = principal(m, f, lp), sm = principal(m, f, lm);
      for (int i = 0; i < 2; ++i) Jm[i][k] = (sp[1 + i] - sm[1 + i]) / (2 * h);
    }
    const double det = Jm[0][0] * Jm[1][1] - Jm[0][1] * Jm[1][0];
    const double d1 = (s[1] * Jm[1][1] - s[2] * Jm[0][1]) / det, d2 = (s[2] * Jm[0][0] - s[1] * Jm[1][0]) / det;
    l[1] -= d1;
    l[2] -= d2;
    if (std::fabs(d1) + std::fabs(d2) < 1e-15) break;
  }
  return l;
}

// The deck: fibres along `fibre` (AOPT 2: a = that axis, d = the next one), the face x = 1 pulled at
// v. Nodes 1-8 at the corners of [0, 1]^3 in the element's order.
std::string cube_deck(const Tissue& m, int fibre, double v, double tend) {
  double a[3] = {0, 0, 0}, d[3] = {0, 0, 0};
  a[fibre] = 1;
  d[(fibre + 1) % 3] = 1;
  std::string s = fmt::format("*KEYWORD\n*CONTROL_TERMINATION\n{:10.4g}\n", tend);
  s += fmt::format("*MAT_HEART_TISSUE\n{:10d}{:10.4g}{:10.4g}{:10.5g}{:10.5g}{:10.5g}{:10.4g}\n\n", 1, m.rho, m.c,
                   m.b1, m.b2, m.b3, m.p);
  s += fmt::format("{:10.1f}\n{:30s}{:10.1f}{:10.1f}{:10.1f}\n{:30s}{:10.1f}{:10.1f}{:10.1f}\n", 2.0, "", a[0], a[1],
                   a[2], "", d[0], d[1], d[2]);
  s += "*SECTION_SOLID\n         1         1\n*PART\ncube\n         1         1         1\n*NODE\n";
  const double X[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int k = 0; k < 8; ++k) s += st::node_line(k + 1, X[k][0], X[k][1], X[k][2]);
  s += "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n";
  // Sets 1-3: the faces x = 0, y = 0, z = 0 (held normal to themselves); set 4: the face x = 1.
  s += st::node_set(1, {1, 4, 5, 8}) + st::node_set(2, {1, 2, 5, 6}) + st::node_set(3, {1, 2, 3, 4}) +
       st::node_set(4, {2, 3, 6, 7});
  s += "*BOUNDARY_SPC_SET\n         1         0         1         0         0\n"
       "*BOUNDARY_SPC_SET\n         2         0         0         1         0\n"
       "*BOUNDARY_SPC_SET\n         3         0         0         0         1\n"
       "*BOUNDARY_PRESCRIBED_MOTION_SET\n         4         1         0         1\n";
  return s + st::curve(1, {{0, v}, {1, v}}) + "*END\n";
}

// Pulls the cube to `stretch` in 0.06 s (the duration) and checks the end state.
void pull(int fibre, double stretch) {
  const Tissue m;
  const double T = 0.06;
  st::Run r(cube_deck(m, fibre, (stretch - 1) / T, T));
  // The step's chatter with the element's fastest mode (period about 3 steps): a drop of the step
  // by more than 3 % (the Q2 = 0.06 term is 5.8 %) undone within 4 cycles.
  int chatter = 0;
  long long dropped = -100;
  double last = r.s().dt;
  try {
    r.until(T, [&] {
      const double ratio = r.s().dt / last;
      if (ratio < 0.97) dropped = r.s().cycle;
      if (ratio > 1.03 && r.s().cycle - dropped < 4) ++chatter;
      last = r.s().dt;
    });
  } catch (const std::runtime_error& e) {
    FAIL() << e.what();
  }
  EXPECT_EQ(chatter, 0);
  // The box stays a box (symmetry conditions, homogeneous deformation): node 7 gives the stretches.
  const auto n7 = r.node(7);
  const double lx = r.s().x[n7], ly = r.s().y[n7], lz = r.s().z[n7];
  ASSERT_NEAR(lx, stretch, 1e-3);
  const auto l = uniaxial(m, fibre, lx);
  const auto want = principal(m, fibre, l);
  const auto s = st::solid_sigma(r, 0);
  // Quasi-static (the pull is 1e-5 of the wave speed), up to what still rings from the sudden start
  // of the pull: the lateral shape mode across the fibres (l_y up, l_z down at constant volume) has
  // no damping (the bulk viscosity acts on volume changes, IHQ 1 on hourglass modes) and shows as
  // 3e-5 in the lateral stretches and 6e-5 of sigma_xx in sigma_yy (measured; 2e-7 and 1e-9 along
  // the fibres, where symmetry leaves it unexcited): tolerances 2e-4 of sigma_xx and 1e-4.
  const double tol = 2e-4 * std::fabs(want[0]);
  EXPECT_NEAR(s[0], want[0], tol);
  EXPECT_NEAR(s[1], 0.0, tol);
  EXPECT_NEAR(s[2], 0.0, tol);
  EXPECT_NEAR(ly, l[1], 1e-4);
  EXPECT_NEAR(lz, l[2], 1e-4);
  // The fibre resists the lateral contraction along it (b1 > b2): it shortens less than the
  // transverse direction when pulled across, and the two lateral stretches are equal along it.
  if (fibre == 1) EXPECT_GT(ly, lz + 0.05);
  if (fibre == 0) EXPECT_NEAR(ly, lz, 1e-9);
}

// Across the fibres (along y): at 50 % the step chattered 433 times before the fix, at 75 % the
// cube crushed (t = 0.0056).
TEST(TissueCube, PulledAcrossTheFibresRunsAndIsUniaxial) {
  for (double stretch : {1.5, 1.75}) {
    SCOPED_TRACE(fmt::format("stretch {}", stretch));
    pull(1, stretch);
  }
}

// Along the fibres: 30 % crushed at t = 0.045 before the fix (fibre stretch 1.22).
TEST(TissueCube, PulledAlongTheFibresRunsAndIsUniaxial) { pull(0, 1.3); }

}  // namespace
