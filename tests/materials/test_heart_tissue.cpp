// *MAT_HEART_TISSUE (Guccione): uniaxial and equibiaxial responses against hand formulas, fibre vs
// cross-fibre with the thesis constants, the incompressible limit, near-incompressibility with
// P = 100 C, rotated fibre frames, the shell path, parameter errors.
#include <gtest/gtest.h>

#include <utility>

#include "guccione_shear.hpp"
#include "laws.hpp"
#include "support.hpp"

namespace valsalva::mat::test {
namespace {

// Hand formula for F = diag(l) with the fibre frame on the global axes: E_ii = (l_i^2 - 1)/2,
// Q = b1 E11^2 + b2 (E22^2 + E33^2), S_ii = C e^Q b_i E_ii, sigma_ii = l_i^2 S_ii / J + P/2 (J -
// 1/J).
std::array<double, 3> hand_sigma(const HeartTissueParams& p, double l1, double l2, double l3) {
  const double e[3] = {0.5 * (l1 * l1 - 1), 0.5 * (l2 * l2 - 1), 0.5 * (l3 * l3 - 1)};
  const double bi[3] = {p.b1, p.b2, p.b2}, l[3] = {l1, l2, l3};
  const double q = p.b1 * e[0] * e[0] + p.b2 * (e[1] * e[1] + e[2] * e[2]);
  const double J = l1 * l2 * l3;
  std::array<double, 3> s;
  for (int i = 0; i < 3; ++i)
    s[i] = l[i] * l[i] * p.c * std::exp(q) * bi[i] * e[i] / J + 0.5 * p.p * (J - 1 / J);
  return s;
}

TEST(HeartTissue, UniaxialAlongFibreMatchesHandFormula) {
  const auto p = guccione_params();
  const HeartTissue law(p);
  for (double l1 : {0.9, 1.05, 1.15, 1.3}) {
    // Lateral stretch from sigma_22 = 0 (= sigma_33 by symmetry) with the hand formula.
    const double l2 = bisect([&](double x) { return hand_sigma(p, l1, x, x)[1]; }, 0.5, 1.5);
    const auto h = hand_sigma(p, l1, l2, l2);
    const V6 s = solid(law, diag(l1, l2, l2)).sigma;
    // Bisection to 1e-14 in l2 and round-off: 1e-9 of the axial stress (P = 100 C amplifies l2
    // errors into the pressure term by ~P / sigma).
    EXPECT_NEAR(s[0], h[0], 1e-9 * std::fabs(h[0]));
    EXPECT_NEAR(s[1], 0.0, 1e-9 * std::fabs(h[0]));
    EXPECT_NEAR(s[2], 0.0, 1e-9 * std::fabs(h[0]));
  }
}

TEST(HeartTissue, IncompressibleLimitAndFibreVersusCrossFibre) {
  // With P = 1e4 C the law is close to incompressible. Incompressible closed forms: along the
  // fibre l2 = l3 = l^-1/2, sigma = C e^Q (b1 E11 l^2 - b2 E22 l2^2); across (stretch along the
  // sheet axis s), the lateral f, n stretches satisfy l_f l_n = 1/l and b1 E_f l_f^2 = b2 E_n l_n^2
  // (equal lateral stresses), sigma = C e^Q b2 (E_s l^2 - E_n l_n^2).
  auto p = guccione_params();
  p.p = 1e4 * p.c;
  const HeartTissue law(p);
  auto ee = [](double l) { return 0.5 * (l * l - 1); };
  for (double l : {1.05, 1.1, 1.2}) {
    const double l2 = 1 / std::sqrt(l);
    const double qf = p.b1 * ee(l) * ee(l) + 2 * p.b2 * ee(l2) * ee(l2);
    const double sf = p.c * std::exp(qf) * (p.b1 * ee(l) * l * l - p.b2 * ee(l2) * l2 * l2);
    const double lf = bisect(
        [&](double x) {
          const double ln = 1 / (l * x);
          return p.b1 * ee(x) * x * x - p.b2 * ee(ln) * ln * ln;
        },
        0.5, 1.5);
    const double ln = 1 / (l * lf);
    const double qc = p.b1 * ee(lf) * ee(lf) + p.b2 * (ee(l) * ee(l) + ee(ln) * ee(ln));
    const double sc = p.c * std::exp(qc) * p.b2 * (ee(l) * l * l - ee(ln) * ln * ln);
    const double fibre = solid(law, uniaxial_F(law, 0, l)).sigma[0];
    const double cross = solid(law, uniaxial_F(law, 1, l)).sigma[1];
    // The compressible solution differs from the incompressible one by O(sigma / P) ~ 1e-3.
    EXPECT_NEAR(fibre, sf, 5e-3 * sf);
    EXPECT_NEAR(cross, sc, 5e-3 * sc);
    // The thesis constants make the fibre direction several times stiffer.
    EXPECT_GT(fibre / cross, 3.0);
    EXPECT_NEAR(fibre / cross, sf / sc, 1e-2 * sf / sc);
  }
}

// Simple shear in each plane of the fibre frame (f, s, n = x, y, z) with b2 != b3, so that a swap
// of B2 and B3 in the law shows: against the closed form of guccione_shear.hpp.
TEST(HeartTissue, SimpleShearInEachPlaneWithB2NotB3) {
  auto p = guccione_params();
  p.b2 = 1.0, p.b3 = 4.0;
  const HeartTissue law(p);
  for (const auto& [i, j] : {std::pair{0, 1}, {1, 0}, {0, 2}, {2, 0}, {1, 2}, {2, 1}})
    for (double g : {0.05, 0.4}) {
      const auto want = valsalva::test::guccione_simple_shear(p.c, p.b1, p.b2, p.b3, 0, i, j, g);
      M3 F = identity();
      F[3 * i + j] = g;
      const V6 s = solid(law, F).sigma;
      // Closed form against the law's exp (2 ulp) and products: 1e-12 of the largest component.
      for (int c = 0; c < 6; ++c)
        EXPECT_NEAR(s[c], want.sigma[c], 1e-12 * max_abs(want.sigma))
            << "shear " << i << j << " g " << g << " component " << c;
      double W = 0;
      ASSERT_TRUE(law.strain_energy(F.data(), nullptr, &W));
      EXPECT_NEAR(W, want.W, 1e-12 * want.W) << "shear " << i << j << " g " << g;
    }
  // The small-shear moduli tell the coefficients apart: C b3 / 2 with the fibre, C b2 / 2 without.
  const double g = 1e-4;
  M3 Ffs = identity(), Fsn = identity();
  Ffs[1] = g, Fsn[5] = g;
  EXPECT_NEAR(solid(law, Ffs).sigma[3] / g, 0.5 * p.c * p.b3, 1e-6 * p.c * p.b3);
  EXPECT_NEAR(solid(law, Fsn).sigma[4] / g, 0.5 * p.c * p.b2, 1e-6 * p.c * p.b3);
}

TEST(HeartTissue, NearlyIncompressibleWithPenalty100C) {
  const HeartTissue law(guccione_params());  // P = 100 C
  for (int axis = 0; axis < 3; ++axis) {
    const M3 F = uniaxial_F(law, axis, 1.3);
    EXPECT_NEAR(det(F), 1.0, 0.01) << "stretch along axis " << axis;
  }
  // Hydrostatic compression to J = 0.5: the volumetric term keeps growing (no softening).
  const double s = std::cbrt(0.5);
  EXPECT_LT(solid(law, diag(s, s, s)).sigma[0], -0.5 * guccione_params().p);
}

TEST(HeartTissue, RotatedFibreFrameRotatesTheResponse) {
  // Fibre along a = R e_x and stretch along a: sigma = R sigma_0 R^T, sigma_0 the response with
  // fibre along x (material symmetry, not objectivity: R acts on both F and the axes).
  const HeartTissue law(guccione_params());
  const M3 F0 = uniaxial_F(law, 0, 1.2);
  const V6 s0 = solid(law, F0).sigma;
  std::mt19937 rng(4);
  for (int k = 0; k < 5; ++k) {
    const M3 R = random_rotation(rng);
    const M3 F = mul(mul(R, F0), transpose(R));
    const V6 s = solid(law, F, R.data()).sigma;
    const V6 e = rotate(R, s0);
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(s[c], e[c], 1e-11 * max_abs(s0));
  }
}

TEST(HeartTissue, ShellUniaxialEqualsSolidUniaxial) {
  const HeartTissue law(guccione_params());
  for (double l : {0.95, 1.1, 1.25}) {
    const M3 F = uniaxial_F(law, 0, l);  // lateral y, z stress-free
    const V6 s = solid(law, F).sigma;
    double ly = 0;
    const auto sh = shell_uniaxial(law, l, nullptr, &ly);
    // Shell: sigma_zz = 0 by Newton (1e-8 |sigma|), sigma_yy = 0 by bisection: 1e-6 of sigma.
    EXPECT_NEAR(sh.sigma[0], s[0], 1e-6 * std::fabs(s[0]));
    EXPECT_NEAR(ly, F[4], 1e-8);
    EXPECT_NEAR(sh.lambda3, F[8], 1e-8);
  }
}

TEST(HeartTissue, ShellFibreAngle) {
  // Fibre at 30 degrees in the shell plane, stretch along the fibre: the stress is the
  // fibre-along-x response rotated by 30 degrees.
  const HeartTissue law(guccione_params());
  const double l = 1.15, th = M_PI / 6, c = std::cos(th), s = std::sin(th);
  double ly = 0;
  const auto ref = shell_uniaxial(law, l, nullptr, &ly);
  const double cs[2] = {c, s};
  // F2 = R diag(l, ly) R^T.
  const std::array<double, 4> F2 = {c * c * l + s * s * ly, c * s * (l - ly), c * s * (l - ly),
                                    s * s * l + c * c * ly};
  const auto r = shell(law, F2, cs);
  const double sx = ref.sigma[0];
  EXPECT_NEAR(r.sigma[0], c * c * sx, 1e-6 * sx);
  EXPECT_NEAR(r.sigma[1], s * s * sx, 1e-6 * sx);
  EXPECT_NEAR(r.sigma[2], c * s * sx, 1e-6 * sx);
  EXPECT_NEAR(r.lambda3, ref.lambda3, 1e-8);
  EXPECT_NEAR(r.c2, ref.c2, 1e-4 * ref.c2);
}

TEST(HeartTissue, EquibiaxialSolidAndShell) {
  const auto p = guccione_params();
  const HeartTissue law(p);
  for (double l : {1.05, 1.1, 1.2}) {
    const double l3 = bisect([&](double x) { return hand_sigma(p, l, l, x)[2]; }, 0.3, 1.5);
    const auto h = hand_sigma(p, l, l, l3);
    const V6 s = solid(law, diag(l, l, l3)).sigma;
    EXPECT_NEAR(s[0], h[0], 1e-9 * h[0]);
    EXPECT_NEAR(s[1], h[1], 1e-9 * h[0]);
    const auto sh = shell(law, {l, 0, 0, l});
    EXPECT_NEAR(sh.sigma[0], h[0], 1e-6 * h[0]);
    EXPECT_NEAR(sh.sigma[1], h[1], 1e-6 * h[0]);
    EXPECT_NEAR(sh.lambda3, l3, 1e-8);
    EXPECT_GT(h[0], h[1]);  // fibre stiffer than cross-fibre
  }
}

TEST(HeartTissue, ShellWaveSpeedAtIdentity) {
  // Plane stress along the fibre at small strain: sigma_zz = P (e_xx + e_yy) + (P + C b2) e_zz = 0
  // condenses the fibre modulus P + C b1 to P + C b1 - P^2 / (P + C b2).
  const auto p = guccione_params();
  const HeartTissue law(p);
  const double m = p.p + p.c * p.b1 - p.p * p.p / (p.p + p.c * p.b2);
  // Finite-difference tangent (step 1e-6) on a modulus dominated by P: 1e-4.
  EXPECT_NEAR(shell(law, {1, 0, 0, 1}).c2, m / p.ro, 1e-4 * m / p.ro);
}

// The hourglass stiffening s(E) (SolidBatch::hg_stiff) and its pushed-forward log-gradient
// (hg_dlog) that make the stiffness hourglass energy s W0(Q) a potential: d ln s along a velocity
// gradient L (F -> (I + h L) F) must equal hg_dlog : sym(L).
TEST(HeartTissue, HourglassStiffeningGradient) {
  const HeartTissue law(guccione_params());
  ASSERT_TRUE(law.hourglass_stiffening());
  auto eval = [&](const M3& F, const double* Q, double& s, V6& tau) {
    V6 sig{};
    double c2 = 0;
    SolidBatch b;
    b.n = 1;
    b.F = F.data();
    b.Q = Q;
    b.sigma = sig.data();
    b.c2 = &c2;
    b.hg_stiff = &s;
    b.hg_dlog = tau.data();
    law.solid_stress(b);
  };
  double s = 0;
  V6 tau{};
  eval(identity(), nullptr, s, tau);
  EXPECT_EQ(s, 1.0);
  // Along the fibre, isochoric: s = l^4 e^Q (1 + 2 |g|^2 / b1), the fibre tangent over C b1.
  {
    const auto p = guccione_params();
    const double l = 1.2, lt = 1 / std::sqrt(l), e1 = 0.5 * (l * l - 1), e2 = 0.5 * (lt * lt - 1);
    const double q = p.b1 * e1 * e1 + 2 * p.b2 * e2 * e2;
    const double gg = p.b1 * p.b1 * e1 * e1 + 2 * p.b2 * p.b2 * e2 * e2;
    eval(diag(l, lt, lt), nullptr, s, tau);
    EXPECT_NEAR(s, l * l * l * l * std::exp(q) * (1 + 2 * gg / p.b1), 1e-12 * s);
  }
  std::mt19937 rng(11);
  for (int k = 0; k < 6; ++k) {
    const M3 R = random_rotation(rng);
    // Stretched along the fibre (R e_x), so that s is above its clamp at 1.
    const M3 F = mul(random_F(rng, 0.1), mul(mul(R, diag(1.15, 0.95, 0.92)), transpose(R)));
    eval(F, R.data(), s, tau);
    ASSERT_GT(s, 1.0);
    for (int c = 0; c < 6; ++c) {
      // Symmetric unit rate in component c.
      static constexpr int ij[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
      M3 L{};
      L[3 * ij[c][0] + ij[c][1]] = 1;
      L[3 * ij[c][1] + ij[c][0]] = 1;
      const double h = 1e-6;
      M3 Fp = F, Fm = F;
      const M3 LF = mul(L, F);
      for (int m = 0; m < 9; ++m) {
        Fp[m] += h * LF[m];
        Fm[m] -= h * LF[m];
      }
      double sp = 0, sm = 0;
      V6 t{};
      eval(Fp, R.data(), sp, t);
      eval(Fm, R.data(), sm, t);
      const double numeric = (std::log(sp) - std::log(sm)) / (2 * h);
      const double analytic = c < 3 ? tau[c] : 2 * tau[c];
      // Central difference, step 1e-6 on terms of order 10: truncation ~1e-11, round-off ~1e-9.
      EXPECT_NEAR(numeric, analytic, 1e-7 * (1 + std::fabs(analytic))) << "sample " << k << " component " << c;
    }
  }
}

TEST(HeartTissue, ParameterErrors) {
  auto p = guccione_params();
  p.c = -1;
  expect_error([&] { HeartTissue law(p); }, "*MAT_HEART_TISSUE 3: field C must be > 0, got -1");
  p = guccione_params();
  p.p = 0;
  EXPECT_THROW(HeartTissue{p}, std::runtime_error);
  p = guccione_params();
  p.aopt = 2;  // vectors a, d left zero
  EXPECT_THROW(HeartTissue{p}, std::runtime_error);
  p = guccione_params();
  p.aopt = -5;
  EXPECT_THROW(HeartTissue{p}, std::runtime_error);
  p = guccione_params();
  p.macf = 7;
  EXPECT_THROW(HeartTissue{p}, std::runtime_error);
  p = guccione_params();
  p.aopt = 2, p.a1 = 1, p.d2 = 1;
  EXPECT_NO_THROW(HeartTissue{p});
}

}  // namespace
}  // namespace valsalva::mat::test
