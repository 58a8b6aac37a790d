// The default plane-stress shell update: Newton's method on the thickness stretch so that the
// solid law gives sigma_zz = 0, then a condensed tangent (finite differences) for the in-plane
// wave speed.
#include <cmath>
#include <numbers>

#include "materials/material.hpp"

namespace valsalva::mat {
namespace {

// Newton: converged when |sigma_zz| <= kTolModulus * M0 + kTolStress * max |in-plane sigma|,
// M0 = longitudinal_modulus(); at most kMaxIterations updates (then the last iterate is used).
constexpr double kTolModulus = 1e-10;
constexpr double kTolStress = 1e-8;
constexpr int kMaxIterations = 30;
// Relative finite-difference step for d sigma / d lambda3 and for the tangent used by c2: forward
// differences, error ~ step * relative curvature, far below what Newton and c2 need.
constexpr double kStep = 1e-6;
// In-plane directions sampled for the largest acoustic eigenvalue, starting at the fibre; the
// best one is refined by parabolic interpolation.
constexpr int kDirections = 12;
// cos, sin of j pi / 12.
constexpr double kCos[kDirections] = {1.0,
                                      0.96592582628906831,
                                      0.86602540378443865,
                                      0.70710678118654752,
                                      0.5,
                                      0.25881904510252076,
                                      0.0,
                                      -0.25881904510252076,
                                      -0.5,
                                      -0.70710678118654752,
                                      -0.86602540378443865,
                                      -0.96592582628906831};
constexpr double kSin[kDirections] = {0.0,
                                      0.25881904510252076,
                                      0.5,
                                      0.70710678118654752,
                                      0.86602540378443865,
                                      0.96592582628906831,
                                      1.0,
                                      0.96592582628906831,
                                      0.86602540378443865,
                                      0.70710678118654752,
                                      0.5,
                                      0.25881904510252076};

}  // namespace

void Material::shell_stress(ShellBatch& b) const {
  const int n = b.n;
  double F[9 * kBatch], Fp[9 * kBatch], Q[9 * kBatch], D[6 * kBatch];
  double s0[6 * kBatch], s1[6 * kBatch], dz[6 * kBatch], ds[3][6 * kBatch], c2[kBatch];
  double lam[kBatch];
  unsigned char conv[kBatch];
  const bool axes = anisotropic() && b.Q;
  for (int i = 0; i < n; ++i) {
    const double fxx = b.F[i], fxy = b.F[n + i], fyx = b.F[2 * n + i], fyy = b.F[3 * n + i];
    const double f[9] = {fxx, fxy, 0, fyx, fyy, 0, 0, 0, 1};
    for (int c = 0; c < 9; ++c) F[c * n + i] = f[c];
    const double l = b.lambda3[i];
    lam[i] = (l > 0 && std::isfinite(l)) ? l : 1.0;  // warm start from the last step
    if (b.D) {
      const double d[6] = {b.D[i], b.D[n + i], 0, b.D[2 * n + i], 0, 0};
      for (int c = 0; c < 6; ++c) D[c * n + i] = d[c];
    }
    if (axes) {
      const double cs = b.Q[i], sn = b.Q[n + i];
      const double q[9] = {cs, -sn, 0, sn, cs, 0, 0, 0, 1};
      for (int c = 0; c < 9; ++c) Q[c * n + i] = q[c];
    }
  }
  SolidBatch sb;
  sb.n = n;
  sb.dt = b.dt;
  sb.time = b.time;
  sb.D = b.D ? D : nullptr;
  sb.Q = axes ? Q : nullptr;
  sb.hist = nullptr;
  sb.c2 = c2;
  auto eval = [&](const double* f, double* sigma) {
    sb.F = f;
    sb.sigma = sigma;
    solid_stress(sb);
  };

  const double m0 = longitudinal_modulus();
  bool have_slope = false;
  for (int it = 0;; ++it) {
    for (int i = 0; i < n; ++i) F[8 * n + i] = lam[i];
    eval(F, s0);
    bool all = true;
    for (int i = 0; i < n; ++i) {
      const double in_plane =
          std::fmax(std::fabs(s0[i]), std::fmax(std::fabs(s0[n + i]), std::fabs(s0[3 * n + i])));
      conv[i] = std::fabs(s0[2 * n + i]) <= kTolModulus * m0 + kTolStress * in_plane;
      all = all && conv[i];
    }
    if (all || it == kMaxIterations) break;
    for (int k = 0; k < 9 * n; ++k) Fp[k] = F[k];
    for (int i = 0; i < n; ++i) Fp[8 * n + i] = lam[i] * (1.0 + kStep);
    eval(Fp, s1);
    for (int i = 0; i < n; ++i) {
      const double inv_h = 1.0 / (lam[i] * kStep);
      for (int c = 0; c < 6; ++c) dz[c * n + i] = (s1[c * n + i] - s0[c * n + i]) * inv_h;
      const double slope = dz[2 * n + i], r = s0[2 * n + i];
      // A non-positive slope (material instability) falls back to the small-strain stiffness.
      double step = slope > 0 ? -r / slope : -r * lam[i] / m0;
      step = std::fmin(std::fmax(step, -0.5 * lam[i]), lam[i]);  // keep lambda3 in (0.5, 2) x
      lam[i] += conv[i] ? 0.0 : step;
    }
    have_slope = true;
  }
  for (int i = 0; i < n; ++i) {
    b.sigma[i] = s0[i];
    b.sigma[n + i] = s0[n + i];
    b.sigma[2 * n + i] = s0[3 * n + i];
    b.lambda3[i] = lam[i];
  }
  if (!b.want_c2) return;

  if (!have_slope) {
    for (int k = 0; k < 9 * n; ++k) Fp[k] = F[k];
    for (int i = 0; i < n; ++i) Fp[8 * n + i] = lam[i] * (1.0 + kStep);
    eval(Fp, s1);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 6; ++c)
        dz[c * n + i] = (s1[c * n + i] - s0[c * n + i]) / (lam[i] * kStep);
  }

  // Tangent for c2: stress response to the spatial in-plane perturbations F2 <- (I + h H) F2,
  // H = ex(x)ex, ey(x)ey, ex(x)ey + ey(x)ex, at fixed lambda3; condensed for sigma_zz = 0 below.
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 9 * n; ++j) Fp[j] = F[j];
    for (int i = 0; i < n; ++i) {
      const double fxx = F[i], fxy = F[n + i], fyx = F[3 * n + i], fyy = F[4 * n + i];
      double r0[2] = {fxx, fxy}, r1[2] = {fyx, fyy};
      if (k == 0) r0[0] += kStep * fxx, r0[1] += kStep * fxy;
      if (k == 1) r1[0] += kStep * fyx, r1[1] += kStep * fyy;
      if (k == 2)
        r0[0] += kStep * fyx, r0[1] += kStep * fyy, r1[0] += kStep * fxx, r1[1] += kStep * fxy;
      Fp[i] = r0[0], Fp[n + i] = r0[1], Fp[3 * n + i] = r1[0], Fp[4 * n + i] = r1[1];
    }
    eval(Fp, ds[k]);
  }

  const double inv_rho = 1.0 / rho_;
  for (int i = 0; i < n; ++i) {
    const double sxx = s0[i], syy = s0[n + i], sxy = s0[3 * n + i];
    // Membrane waves move the thickness-integrated stress: with mass per area rho0 h0 / det F2
    // conserved, the relevant stress is sigma_m = lambda3 sigma (per h0) and c^2 = det F2
    // lambda_max(acoustic tensor of sigma_m) / rho0 = J lambda_max(of sigma_m / lambda3) / rho0.
    // T(alpha, k) = d(sigma_m / lambda3)_alpha / d H_k with lambda3 following sigma_zz = 0:
    // d lambda3 = -(d sigma_zz / d H) / (d sigma_zz / d lambda3), alpha in (xx, yy, xy). Without
    // a positive d sigma_zz / d lambda3, lambda3 is held fixed.
    const int comp[3] = {0, 1, 3};
    const double dzz = dz[2 * n + i];
    double T[3][3];
    for (int k = 0; k < 3; ++k) {
      const double dsz = (ds[k][2 * n + i] - s0[2 * n + i]) / kStep;
      const double dl3 = dzz > 0 ? -dsz / dzz : 0.0;
      for (int a = 0; a < 3; ++a) {
        const int c = comp[a];
        const double dsa = (ds[k][c * n + i] - s0[c * n + i]) / kStep;
        T[a][k] = dsa + dl3 * (dz[c * n + i] + s0[c * n + i] / lam[i]);
      }
    }
    // Acoustic tensor in the plane for direction n = (cs, sn), t = (-sn, cs): columns
    // d sigma[m (x) n] n for m = n, t, with the spin part W sigma - sigma W for m = t.
    auto eig = [&](double cs, double sn) {
      const double wn[3] = {cs * cs, sn * sn, cs * sn};
      const double wt[3] = {-sn * cs, sn * cs, 0.5 * (cs * cs - sn * sn)};
      double v[3], w[3];
      for (int a = 0; a < 3; ++a) {
        v[a] = T[a][0] * wn[0] + T[a][1] * wn[1] + T[a][2] * wn[2];
        w[a] = T[a][0] * wt[0] + T[a][1] * wt[1] + T[a][2] * wt[2];
      }
      w[0] -= sxy, w[1] += sxy, w[2] += 0.5 * (sxx - syy);
      auto nn = [&](const double* u) {
        return cs * cs * u[0] + sn * sn * u[1] + 2 * cs * sn * u[2];
      };
      auto tn = [&](const double* u) {
        return -sn * cs * u[0] + cs * sn * u[1] + (cs * cs - sn * sn) * u[2];
      };
      const double qnn = nn(v), qtn = tn(v), qnt = nn(w), qtt = tn(w);
      const double off = 0.5 * (qtn + qnt), half = 0.5 * (qnn - qtt);
      return 0.5 * (qnn + qtt) + std::sqrt(half * half + off * off);
    };
    // Sample from the fibre direction (exact where the state is aligned with it), then refine
    // the best sample by the vertex of the parabola through it and its neighbours. Directions
    // by the angle-addition formulas: no trigonometric calls per point.
    const double c0 = axes ? b.Q[i] : 1.0, s0n = axes ? b.Q[n + i] : 0.0;
    double val[kDirections];
    int jb = 0;
    for (int j = 0; j < kDirections; ++j) {
      val[j] = eig(c0 * kCos[j] - s0n * kSin[j], s0n * kCos[j] + c0 * kSin[j]);
      if (val[j] > val[jb]) jb = j;
    }
    const double fm = val[(jb + kDirections - 1) % kDirections], f0 = val[jb];
    const double fp = val[(jb + 1) % kDirections], curv = fm - 2 * f0 + fp;
    double best = f0;
    if (curv < 0) {
      // Offset x = shift * step, |x| <= step / 2 = pi/24: cos, sin by Taylor series to ~1e-10.
      const double x = 0.5 * (fm - fp) / curv * (std::numbers::pi / kDirections), x2 = x * x;
      const double cx = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
      const double sx = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42)));
      const double cj = c0 * kCos[jb] - s0n * kSin[jb], sj = s0n * kCos[jb] + c0 * kSin[jb];
      best = std::fmax(best, eig(cj * cx - sj * sx, sj * cx + cj * sx));
    }
    best = std::fmax(best, 0.0);
    const double J = (F[i] * F[4 * n + i] - F[n + i] * F[3 * n + i]) * lam[i];
    b.c2[i] = J * best * inv_rho;
  }
}

}  // namespace valsalva::mat
