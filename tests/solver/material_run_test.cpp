// The tissue and fluid laws inside the solver: every node of a small mesh follows a prescribed
// homogeneous motion x = F(t) X, so each element's deformation gradient is known exactly, and the
// element stresses must equal closed forms derived here from the strain-energy functions (not taken
// from the material code). Covers *MAT_HEART_TISSUE in hexes (both formulations, with a 90 degree
// rotation after stretching: the fibres must turn with the tissue) and in plane-stress shells,
// *MAT_MOONEY-RIVLIN_RUBBER in hexes under a general F, *MAT_NULL with *EOS_LINEAR_POLYNOMIAL in
// compression and in viscous shear.
#include <array>
#include <cmath>
#include <functional>

#include "../materials/guccione_shear.hpp"
#include "solver_util.hpp"

namespace {

using M3 = std::array<std::array<double, 3>, 3>;
using Motion = std::function<M3(double)>;  // F(t)

M3 mul(const M3& a, const M3& b) {
  M3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
M3 diag(double a, double b, double c) { return M3{{{a, 0, 0}, {0, b, 0}, {0, 0, c}}}; }
M3 rot_z(double th) {
  return M3{{{std::cos(th), -std::sin(th), 0}, {std::sin(th), std::cos(th), 0}, {0, 0, 1}}};
}

double bisect(const std::function<double(double)>& f, double a, double b) {
  double fa = f(a);
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Guccione (*MAT_128), fibre f = x, sheet = y, normal = z, for F = diag(l) in those axes:
// W = C/2 (e^Q - 1) + P/4 (J^2 - 1 - 2 ln J), Q = b1 E11^2 + b2 (E22^2 + E33^2) (+ b3 shear terms,
// zero here), so S_ii = C e^Q b_i E_ii and sigma_ii = l_i^2 S_ii / J + P/2 (J - 1/J).
struct Guccione {
  double c = 0.01, b1 = 10.446, b2 = 1.925, b3 = 1.925, p = 1.0, rho = 1.1e-9;
  std::array<double, 3> sigma(double l1, double l2, double l3) const {
    const double l[3] = {l1, l2, l3}, bi[3] = {b1, b2, b2};
    double e[3], q = 0;
    for (int i = 0; i < 3; ++i) {
      e[i] = 0.5 * (l[i] * l[i] - 1);
      q += bi[i] * e[i] * e[i];
    }
    const double J = l1 * l2 * l3;
    std::array<double, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = l[i] * l[i] * c * std::exp(q) * bi[i] * e[i] / J + 0.5 * p * (J - 1 / J);
    return s;
  }
  double energy(double l1, double l2, double l3) const {
    const double e1 = 0.5 * (l1 * l1 - 1), e2 = 0.5 * (l2 * l2 - 1), e3 = 0.5 * (l3 * l3 - 1);
    const double q = b1 * e1 * e1 + b2 * (e2 * e2 + e3 * e3), J = l1 * l2 * l3;
    return 0.5 * c * (std::exp(q) - 1) + 0.25 * p * (J * J - 1 - 2 * std::log(J));
  }
  std::string deck(int mid, int aopt_line_for_solids, int fibre = 0) const {
    // AOPT 2: fibre a = e_fibre, d = the next axis (a = x, d = y by default; sheet b = (a x d) x a = d)
    // for solids; shells use AOPT 0 (element axis n1 -> n2 = x here).
    double a[3] = {0, 0, 0}, d[3] = {0, 0, 0};
    a[fibre] = 1;
    d[(fibre + 1) % 3] = 1;
    return fmt::format("*MAT_HEART_TISSUE\n{:10d}{:10.4g}{:10.4g}{:10.5g}{:10.5g}{:10.5g}{:10.4g}{:10.4g}\n", mid, rho, c,
                       b1, b2, b3, p, 0.0) +
           fmt::format("{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n", 0., 0., 0., 0., 0., 0., 0.,
                       0.) +
           (aopt_line_for_solids ? fmt::format("{:10.4g}{:10d}\n{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n"
                                               "{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n",
                                               2.0, 1, 0., 0., 0., a[0], a[1], a[2], 0., 0., 0., d[0], d[1], d[2])
                                 : fmt::format("{:10.4g}{:10d}\n{:60s}\n{:60s}\n", 0.0, 1, "", ""));
  }
};

using NodeMotion = std::function<std::array<double, 3>(const std::array<double, 3>& X, double t)>;  // x(X, t)

// *BOUNDARY_PRESCRIBED_MOTION_NODE displacement curves (VAD 2) that move every node to x(X, t)
// (curve points every T/n: the motion at the curve points, in particular at T, is exact).
std::string drive_nodes(const std::vector<std::pair<int, std::array<double, 3>>>& nodes, const NodeMotion& x, double T,
                        int n, int dofs = 3) {
  std::string s = "*BOUNDARY_PRESCRIBED_MOTION_NODE +\n", curves;
  int lc = 1000;
  for (const auto& [id, X] : nodes)
    for (int c = 0; c < dofs; ++c) {
      ++lc;
      s += fmt::format("{:20d}{:20d}{:20d}{:20d}{:20.17g}\n", id, c + 1, 2, lc, 1.0);
      curves += fmt::format("*DEFINE_CURVE +\n{:20d}\n", lc);
      for (int k = 0; k <= n + 1; ++k) {
        const double t = T * k / n;  // one point past T so the curve covers the last step
        curves += fmt::format("{:20.12e}{:20.12e}\n", t, x(X, t)[c] - X[c]);
      }
    }
  return s + curves;
}

// The homogeneous motion x = F(t) X.
std::string drive_all(const std::vector<std::pair<int, std::array<double, 3>>>& nodes, const Motion& F, double T,
                      int n, int dofs = 3) {
  return drive_nodes(nodes, [&](const std::array<double, 3>& X, double t) {
    const M3 f = F(t);
    std::array<double, 3> x{};
    for (int c = 0; c < 3; ++c) x[c] = f[c][0] * X[0] + f[c][1] * X[1] + f[c][2] * X[2];
    return x;
  }, T, n, dofs);
}

std::vector<std::pair<int, std::array<double, 3>>> grid_nodes(const st::Grid& g, bool shell) {
  std::vector<std::pair<int, std::array<double, 3>>> v;
  for (int k = 0; k <= (shell ? 0 : g.nz); ++k)
    for (int j = 0; j <= g.ny; ++j)
      for (int i = 0; i <= g.nx; ++i)
        v.push_back({g.id(i, j, k), {g.lx * i / g.nx, g.ly * j / g.ny, shell ? 0.0 : g.lz * k / g.nz}});
  return v;
}

/// Runs a hex block (1 x 1 x 1 mm, 2 x 2 x 2 elements) to time T under the motion; returns the
/// run for inspection. `elform` 1 (with IHQ 6) or 2.
st::Run run_hexes(const std::string& mat, int elform, const Motion& F, double T, int eosid = 0) {
  st::Grid g{2, 2, 2, 1, 1, 1};
  const std::string d = st::header(T) + mat +
                        fmt::format("*SECTION_SOLID\n{:10d}{:10d}\n*HOURGLASS\n{:10d}{:10d}{:10.4g}\n", 1, elform, 1, 6,
                                    1.0) +
                        fmt::format("*PART\nblock\n{:10d}{:10d}{:10d}{:10d}{:10d}\n", 1, 1, 1, eosid, 1) +
                        st::hex_mesh(g) + drive_all(grid_nodes(g, false), F, T, 400) + "*END\n";
  st::Run r(d);
  r.until(T);
  return r;
}

using st::solid_sigma;

/// Checks every point of every element against `want` within `tol` (absolute).
void expect_uniform(const st::Run& r, const std::array<double, 6>& want, double tol) {
  const auto& blk = r.model->solids[0];
  for (std::size_t q = 0; q < blk.count; ++q)
    for (int p = 0; p < blk.points(); ++p) {
      const auto s = solid_sigma(r, q, p);
      for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(s[c], want[c], tol) << "element " << blk.ids[q] << " point " << p << " component " << c;
    }
}

const double kT = 0.02;  // s: loading time (every node is driven, so inertia does not enter)

TEST(MaterialRun, HeartTissueHexStretchedAlongFibreThenRotated) {
  // Stretch to l = (1.3, 0.88, 0.9) over [0, T], then turn 90 degrees about z over [T, 2T]. The
  // stretch along x puts the fibre in tension; after the turn the fibre lies along y, so the
  // stresses swap: sigma_yy(end) = sigma_11, sigma_xx(end) = sigma_22.
  const Guccione m;
  const double l1 = 1.3, l2 = 0.88, l3 = 0.9;
  // (The runs overshoot their end time by up to a step: the motion holds still past it.)
  const Motion U = [&](double t) {
    const double a = std::min(t / kT, 1.0);
    return diag(1 + a * (l1 - 1), 1 + a * (l2 - 1), 1 + a * (l3 - 1));
  };
  const Motion F = [&](double t) {
    const double th = t <= kT ? 0.0 : 0.5 * M_PI * std::min((t - kT) / kT, 1.0);
    return mul(rot_z(th), U(t));
  };
  const auto h = m.sigma(l1, l2, l3);
  for (int elform : {1, 2}) {
    SCOPED_TRACE(fmt::format("ELFORM {}", elform));
    // After the stretch only: fibre stress along x. The exact F makes the stress exact up to the
    // law's own rounding (exp, the fibre frame): 1e-9 of the fibre stress.
    {
      const st::Run r = run_hexes(m.deck(1, 1), elform, U, kT);
      expect_uniform(r, {h[0], h[1], h[2], 0, 0, 0}, 1e-9 * std::fabs(h[0]));
      // Internal energy (the sum of sigma : D V dt on the mid-step geometry, with bulk viscosity far
      // below it here) equals the strain energy W(F) V0: measured 4.1e-7 (2.1e-7 at half the
      // step, 1.6e-7 at a quarter), tolerance 1e-6.
      EXPECT_NEAR(r.s().energy.internal, m.energy(l1, l2, l3), 1e-6 * m.energy(l1, l2, l3));
      std::printf("ELFORM %d stretched: internal / W(F) V0 - 1 = %.3g\n", elform,
                  r.s().energy.internal / m.energy(l1, l2, l3) - 1);
    }
    const st::Run r = run_hexes(m.deck(1, 1), elform, F, 2 * kT);
    expect_uniform(r, {h[1], h[0], h[2], 0, 0, 0}, 1e-9 * std::fabs(h[0]));
    // Rotation does no work: the internal energy is still W(F) V0 (measured 6.0e-7; rates on the
    // end-of-step geometry gave 1.4e-3 here).
    EXPECT_NEAR(r.s().energy.internal, m.energy(l1, l2, l3), 1e-6 * m.energy(l1, l2, l3));
    std::printf("ELFORM %d rotated: internal / W(F) V0 - 1 = %.3g\n", elform,
                r.s().energy.internal / m.energy(l1, l2, l3) - 1);
  }
}

// The law read from a deck with b2 != b3 and the fibre along y (AOPT 2, a = y, d = z: sheet z,
// normal x), sheared in the fibre-sheet, fibre-normal and sheet-normal planes: a swap of B2 and B3
// in the reader or the law, or of the sheet and fibre axes, changes these stresses by the factor
// b3 / b2 = 3. Exact F (every node driven): 1e-9 of the largest stress, as above.
TEST(MaterialRun, HeartTissueShearWithB2NotB3FromTheDeck) {
  Guccione m;
  m.b2 = 1.5, m.b3 = 4.5;
  const double g = 0.4;
  // (moving axis i, gradient axis j): x_i = X_i + g X_j.
  for (const auto& [i, j] : {std::pair{1, 2}, {1, 0}, {2, 0}})
    for (int elform : {1, 2}) {
      SCOPED_TRACE(fmt::format("shear {}{}, ELFORM {}", i, j, elform));
      const Motion F = [&](double t) {
        M3 f = diag(1, 1, 1);
        f[i][j] = g * std::min(t / kT, 1.0);
        return f;
      };
      const st::Run r = run_hexes(m.deck(1, 1, 1), elform, F, kT);
      const auto want = valsalva::test::guccione_simple_shear(m.c, m.b1, m.b2, m.b3, 1, i, j, g);
      double big = 0;
      for (double v : want.sigma) big = std::max(big, std::fabs(v));
      expect_uniform(r, want.sigma, 1e-9 * big);
      // Internal energy = W V0 (V0 = 1 mm^3) to the midpoint rule's O(dt^2), as above: 1e-6.
      EXPECT_NEAR(r.s().energy.internal, want.W, 1e-6 * want.W);
    }
}

// IHQ 6 on a stiffened tissue: one element is stretched isochorically along its fibre to 1.3
// over [0, T] (an affine motion: no hourglass work), then an hourglass mode of amplitude d
// (u_z = d Gamma_1, the eta-zeta mode) is ramped in over [T, 2T]. Its stiffness energy must follow
// the law's deviatoric stiffening, C e^Q (b1 + 2 |g|^2) lambda^4 / (C b1) ~ 37 here, times the
// geometry (1 / c^2 for this mode, c the z size: 1.3) ~ 48, not the ratio of c^2 itself, which
// the penalty bulk P = 100 C dominates (~5 with the same geometry).
TEST(MaterialRun, HeartTissueHourglassStiffensWithTheFibre) {
  Guccione m;
  m.p = 100 * m.c;
  const double l1 = 1.3, lt = 1 / std::sqrt(l1), d = 1e-4;
  constexpr double kGamma1[8] = {1, 1, -1, -1, -1, -1, 1, 1};
  st::Grid g{1, 1, 1, 1, 1, 1};
  auto hourglass_energy = [&](double l) {
    const double lat = 1 / std::sqrt(l);
    const NodeMotion x = [&](const std::array<double, 3>& X, double t) {
      const double a = std::min(t / kT, 1.0), b = std::clamp((t - kT) / kT, 0.0, 1.0);
      // Node k of the hex: (i, j, k) from X; LS-DYNA order 1-4 bottom (z = 0), 5-8 top.
      const int i = X[0] > 0.5, j = X[1] > 0.5, kk = X[2] > 0.5;
      static constexpr int order[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};  // [i][j][k]
      const double s = kGamma1[order[i][j][kk]];
      return std::array<double, 3>{X[0] * (1 + a * (l - 1)), X[1] * (1 + a * (lat - 1)),
                                   X[2] * (1 + a * (lat - 1)) + b * d * s};
    };
    const std::string deck = st::header(2 * kT) + m.deck(1, 1) +
                             fmt::format("*SECTION_SOLID\n{:10d}{:10d}\n*HOURGLASS\n{:10d}{:10d}{:10.4g}\n", 1, 1,
                                         1, 6, 1.0) +
                             fmt::format("*PART\nblock\n{:10d}{:10d}{:10d}{:10d}{:10d}\n", 1, 1, 1, 0, 1) +
                             st::hex_mesh(g) + drive_nodes(grid_nodes(g, false), x, 2 * kT, 800) + "*END\n";
    st::Run r(deck);
    r.until(kT);
    const double before = r.s().energy.hourglass;
    EXPECT_LT(std::fabs(before), 1e-12) << "an affine stretch does no hourglass work";
    r.until(2 * kT);
    return r.s().energy.hourglass - before;
  };
  const double e1 = hourglass_energy(1.0), e13 = hourglass_energy(l1);
  ASSERT_GT(e1, 0);
  const double e11 = 0.5 * (l1 * l1 - 1), e22 = 0.5 * (lt * lt - 1);
  const double expq = std::exp(m.b1 * e11 * e11 + 2 * m.b2 * e22 * e22);
  const double gg = m.b1 * m.b1 * e11 * e11 + 2 * m.b2 * m.b2 * e22 * e22;
  const double dev = expq * (m.b1 + 2 * gg) * l1 * l1 * l1 * l1 / m.b1;  // without the initial-stress term
  const double geometry = 1 / (lt * lt);
  // The law's own stiffening s(E) (HeartTissue::hourglass_stiffening) is exactly this fibre
  // tangent ratio: measured 47.5017 against 47.5017. The form before (the c^2 ratio with the
  // initial-stress term and the Gershgorin bound of lambda_max(C)) gave 50.3; the scaling by c^2
  // before 25a6c6f gave 5.9. Tolerance 1e-4: the energy is stored, not integrated.
  EXPECT_NEAR(e13 / e1, dev * geometry, 1e-4 * dev * geometry) << "deviatoric stiffening " << dev;
}

// IHQ 6 on a stiffening tissue, free vibration: a cantilever two one-point hexes thick, fibres
// along it, clamped at x = 0 and set swinging by v_z = V (x/L)^2, bends mostly through hourglass
// modes while its fibre strain stiffens the law. Nothing does work on it, so its total energy must
// stay constant. Moduli that follow the stiffening cycle by cycle (k(t) Q) do work
// -1/2 oint Q^2 dk each cycle; with the gradients of W_h = s(E) W0(Q, geometry) the hourglass
// energy is a potential. Measured over 0.1 s (9 600 cycles), worst |E/E0 - 1|: 1.5 % as it is,
// 4.4 % with the moduli following c^2 cycle by cycle (the form before); bound 2.5 %. What remains
// is not the stiffening: with s = 1 it is 2.6 % (softer, the beam bends further).
TEST(MaterialRun, HeartTissueHourglassDoesNotPumpEnergy) {
  Guccione m;
  m.p = 100 * m.c;
  const double V = 1500, T = 0.1;
  st::Grid h{8, 2, 2, 4, 1, 1};
  const std::string d =
      st::header(T, 0.8) + m.deck(1, 1) +
      fmt::format("*SECTION_SOLID\n{:10d}{:10d}\n*HOURGLASS\n{:10d}{:10d}{:10.4g}\n", 1, 1, 1, 6, 1.0) +
      fmt::format("*PART\nbeam\n{:10d}{:10d}{:10d}{:10d}{:10d}\n", 1, 1, 1, 0, 1) + st::hex_mesh(h) +
      st::clamped_and_swinging(h, V) + "*END\n";
  st::Run r(d);
  const double e0 = r.s().energy.total();
  double worst = 0, hg = 0;
  r.until(T, [&] {
    worst = std::max(worst, std::fabs(r.s().energy.total() / e0 - 1));
    hg = std::max(hg, r.s().energy.hourglass / e0);
  });
  EXPECT_GT(hg, 0.1) << "the hourglass modes should carry a good part of the energy";
  EXPECT_LT(worst, 0.025) << "worst |E/E0 - 1| over " << r.s().cycle << " cycles";
}

TEST(MaterialRun, HeartTissueShellPlaneStress) {
  // A membrane stretched in its plane, l1 along the fibre (element axis x), l2 across it; the
  // thickness stretch l3 is the solver's plane-stress solution, compared with sigma_33(l3) = 0
  // solved here by bisection on the closed form.
  const Guccione m;
  const double l1 = 1.25, l2 = 1.05, t0 = 0.5;
  const Motion F = [&](double t) {
    const double a = std::min(t / kT, 1.0);
    return diag(1 + a * (l1 - 1), 1 + a * (l2 - 1), 1.0);
  };
  st::Grid g{2, 2, 0, 4, 4, 0};
  const std::string d = st::header(kT) + m.deck(1, 0) +
                        fmt::format("*SECTION_SHELL\n{:10d}{:10d}{:10.4g}{:10.4g}\n{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n", 1, 2,
                                    5.0 / 6.0, 3.0, t0, t0, t0, t0) +
                        "*CONTROL_SHELL\n      20.0         0        -1         1\n" +  // ISTUPD 1
                        "*PART\nleaflet\n         1         1         1\n" + st::shell_mesh(g) +
                        drive_all(grid_nodes(g, true), F, kT, 400) + "*END\n";
  st::Run r(d);
  r.until(kT);
  const double l3 = bisect([&](double x) { return m.sigma(l1, l2, x)[2]; }, 0.3, 1.2);
  const auto h = m.sigma(l1, l2, l3);
  const auto& blk = r.model->shells[0];
  const auto& ss = r.s().shells[0];
  const int nip = blk.nip;
  for (std::size_t q = 0; q < blk.count; ++q) {
    const std::size_t b = q / 64, l = q % 64;
    for (int p = 0; p < nip; ++p) {
      // The law's Newton iteration on sigma_33 = 0 stops at a residual ~1e-10 of the stress scale:
      // 1e-7 of the fibre stress.
      EXPECT_NEAR(ss.sigma[((b * nip + p) * 3 + 0) * 64 + l], h[0], 1e-7 * h[0]) << "element " << blk.ids[q];
      EXPECT_NEAR(ss.sigma[((b * nip + p) * 3 + 1) * 64 + l], h[1], 1e-7 * h[0]) << "element " << blk.ids[q];
      EXPECT_NEAR(ss.sigma[((b * nip + p) * 3 + 2) * 64 + l], 0.0, 1e-7 * h[0]) << "element " << blk.ids[q];
      EXPECT_NEAR(ss.lambda3[(b * nip + p) * 64 + l], l3, 1e-7);
    }
    // With ISTUPD = 1 the thickness follows the thickness stretch (the mean over the points; one
    // value here).
    EXPECT_NEAR(ss.thick[b * 64 + l], t0 * l3, 1e-6 * t0);
  }
}

TEST(MaterialRun, MooneyRivlinHexGeneralDeformation) {
  // sigma = (2/J) [(A + B I1) b - B b^2 + h'(I3) I3 I], h = C (I3^-2 - 1) + D (I3 - 1)^2 with LS-DYNA's
  // C = A/2 + B and D = (A (5 nu - 2) + B (11 nu - 5)) / (2 (1 - 2 nu)); b = F F^T, I3 = J^2.
  const double A = 0.2, B = 0.05, nu = 0.495, rho = 1.1e-9;
  const double T = 0.01;  // s (K = 25 MPa: steps of ~3e-6 s)
  const M3 G{{{0.3, 0.2, -0.1}, {0.05, -0.15, 0.1}, {0.1, -0.05, 0.2}}};
  const Motion F = [&](double t) {
    const double a = std::min(t / T, 1.0);
    M3 f{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) f[i][j] = (i == j) + a * G[i][j];
    return f;
  };
  const M3 f = F(T);
  M3 bt{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) bt[i][j] += f[i][k] * f[j][k];
  const M3 b2 = mul(bt, bt);
  const double J = f[0][0] * (f[1][1] * f[2][2] - f[1][2] * f[2][1]) - f[0][1] * (f[1][0] * f[2][2] - f[1][2] * f[2][0]) +
                   f[0][2] * (f[1][0] * f[2][1] - f[1][1] * f[2][0]);
  const double I1 = bt[0][0] + bt[1][1] + bt[2][2], I3 = J * J;
  const double C = 0.5 * A + B, D = (A * (5 * nu - 2) + B * (11 * nu - 5)) / (2 * (1 - 2 * nu));
  const double hp = -2 * C / (I3 * I3 * I3) + 2 * D * (I3 - 1);
  auto sig = [&](int i, int j) { return 2 / J * ((A + B * I1) * bt[i][j] - B * b2[i][j] + (i == j) * hp * I3); };
  const std::array<double, 6> want{sig(0, 0), sig(1, 1), sig(2, 2), sig(0, 1), sig(1, 2), sig(2, 0)};
  const std::string mat = fmt::format("*MAT_MOONEY-RIVLIN_RUBBER\n{:10d}{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n", 1, rho, nu, A, B);
  for (int elform : {1, 2}) {
    SCOPED_TRACE(fmt::format("ELFORM {}", elform));
    const st::Run r = run_hexes(mat, elform, F, T);
    // Exact F, closed form: rounding of the volumetric term (D/A ~ 80) only, 1e-9 of its scale.
    expect_uniform(r, want, 1e-9 * std::fabs(D));
  }
}

TEST(MaterialRun, NullFluidPressureAndViscousShear) {
  // Water-like *MAT_NULL + *EOS_LINEAR_POLYNOMIAL (C1 = K, C2 = 2K): uniform compression to
  // J = 0.97 gives p = C1 mu + C2 mu^2 with mu = 1/J - 1, sigma = -p I. Then simple shear at the rate
  // g (v_x = g y, isochoric) gives the viscous stress sigma_xy = MU g and no pressure.
  const double rho = 1.0e-9, K = 2200.0, MU = 3.5e-9;  // tonne/mm^3, MPa, MPa s (3.5 mPa s)
  const std::string mat =
      fmt::format("*MAT_NULL\n{:10d}{:10.4g}{:10.4g}{:10.4g}\n", 1, rho, -1e20, MU) +
      fmt::format("*EOS_LINEAR_POLYNOMIAL\n{:10d}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}{:10.4g}\n", 1, 0.0, K,
                  2 * K, 0.0, 0.0, 0.0, 0.0);
  {
    // The fluid's sound speed (1.5e6 mm/s) makes steps of ~3e-7 s: 1 ms is 3000 of them.
    const double s = std::cbrt(0.97), T = 1e-3;
    const Motion F = [&](double t) {
      const double a = 1 + std::min(t / T, 1.0) * (s - 1);
      return diag(a, a, a);
    };
    const st::Run r = run_hexes(mat, 1, F, T, 1);
    const double mu = 1 / 0.97 - 1, p = K * mu + 2 * K * mu * mu;
    // Exact J; the volumetric viscous term (MU x rate ~ 1e-9 MPa) is far below 1e-7 of p.
    expect_uniform(r, {-p, -p, -p, 0, 0, 0}, 1e-7 * p);
  }
  {
    const double g = 500.0;  // 1/s, for 1 ms: shear 0.5
    const double T = 1e-3;
    // (Shearing on past T: the last step, which may overshoot T, keeps the rate.)
    const Motion F = [&](double t) { return M3{{{1, g * t, 0}, {0, 1, 0}, {0, 0, 1}}}; };
    const st::Run r = run_hexes(mat, 1, F, T, 1);
    // The last step's rate is exact (linear displacement curves); the stress is the viscous stress
    // at that rate: 2 MU D' with D_xy = g/2 in the current configuration. 1e-6 relative.
    const double txy = MU * g;
    const auto s = solid_sigma(r, 0);
    EXPECT_NEAR(s[3], txy, 1e-6 * txy);
    // J = 1 up to the rounding of the coordinates (~1e-15), times K: 1e-11 MPa.
    EXPECT_NEAR(s[0] + s[1] + s[2], 0.0, 1e-11);
  }
}

}  // namespace
