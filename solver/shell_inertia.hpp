// The shell's stable-step length and the scaled rotary inertia that keeps the rotations (transverse
// shear and bending) from setting the step, for any Poisson ratio and shear factor.
#pragma once

#include <algorithm>
#include <cmath>

namespace valsalva::solver {

/// Characteristic length of the shell step dt = L / c: (1 + beta) A / longest side, beta = 1 for
/// triangles (tri = 1), 0 for quadrilaterals (tri = 0).
inline double shell_step_length(double area, double longest_side_sq, double tri) {
  return (1.0 + tri) * area / std::sqrt(longest_side_sq);
}

/// Rotary inertia per unit nodal mass (length^2) of a Belytschko-Lin-Tsai shell with corners X (tri:
/// N3 = N4), thickness t, area A, transverse shear stiffness kG = SHRF G and plane-stress
/// membrane modulus Em = E / (1 - nu^2), both at the reference state.
///
/// The step dt = L / c with c^2 = Em / rho bounds the membrane frequency by w_m^2 = 4 Em / (rho L^2).
/// With nodal mass m = rho t A / nd (nd distinct corners) and inertia I = alpha m, the transverse shear
/// strains gamma = sum B_k w_k + sum s_k theta_k (s_k = 1/4 per corner slot, summed over a repeated
/// corner) give, by the Gram matrix of the two shear strains and Gershgorin, frequencies below
///   w_s^2 = kG nd / rho (S_b + S_t / alpha),  S_b = max(sum B1^2, sum B2^2) + |sum B1 B2|, S_t = sum s^2,
/// and bending (same B acting on the rotations, t^2 / 12 of the membrane stiffness) adds at most
/// w_m^2 t^2 / (12 alpha). Requiring w_s^2 + w_b^2 <= w_m^2 gives the alpha below; it is never taken
/// under the classic (t^2 + A) / 12. The ratio kG / Em = SHRF (1 - nu) / 2 is largest at small nu:
/// with (t^2 + A) / 12 alone, a cantilever strip of 5 x 5 x 1 squares (SHRF 5/6, TSSFAC 0.9) has a
/// largest w dt of 2.14 > 2 at nu = 0 (eigenvalues of the assembled linear system) and blows up; at
/// nu = 0.3 the shear-rotation mode sits at 1.79, just under the membrane's 1.80.
inline double shell_rotary_inertia(const double (&X)[4][3], bool tri, double t, double area, double kG, double Em) {
  const double classic = (t * t + area) / 12.0;
  if (!(kG > 0) || !(Em > 0) || !(area > 0)) return classic;
  // Local frame: e3 from the diagonals, e1 along edge 1-2 (as the kernel's corotational frame).
  const double d1[3] = {X[2][0] - X[0][0], X[2][1] - X[0][1], X[2][2] - X[0][2]};
  const double d2[3] = {X[3][0] - X[1][0], X[3][1] - X[1][1], X[3][2] - X[1][2]};
  double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
  const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& c : n) c /= nn;
  double e1[3] = {X[1][0] - X[0][0], X[1][1] - X[0][1], X[1][2] - X[0][2]};
  const double p = e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2];
  for (int i = 0; i < 3; ++i) e1[i] -= p * n[i];
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& c : e1) c /= l1;
  const double e2[3] = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
  double x[4], y[4];
  for (int k = 0; k < 4; ++k) {
    const double r[3] = {X[k][0] - X[0][0], X[k][1] - X[0][1], X[k][2] - X[0][2]};
    x[k] = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2];
    y[k] = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
  }
  const double r2a = 1.0 / (2.0 * area);
  double B1[4] = {(y[1] - y[3]) * r2a, (y[2] - y[0]) * r2a, (y[3] - y[1]) * r2a, (y[0] - y[2]) * r2a};
  double B2[4] = {(x[3] - x[1]) * r2a, (x[0] - x[2]) * r2a, (x[1] - x[3]) * r2a, (x[2] - x[0]) * r2a};
  double s[4] = {0.25, 0.25, 0.25, 0.25};
  const int nd = tri ? 3 : 4;
  if (tri) B1[2] += B1[3], B2[2] += B2[3], s[2] += s[3];  // the repeated corner is one node
  double s11 = 0, s22 = 0, s12 = 0, st = 0, smax = 0;
  for (int k = 0; k < nd; ++k) {
    s11 += B1[k] * B1[k];
    s22 += B2[k] * B2[k];
    s12 += B1[k] * B2[k];
    st += s[k] * s[k];
  }
  for (int k = 0; k < 4; ++k) {
    const int j = (k + 1) & 3;
    smax = std::max(smax, (x[j] - x[k]) * (x[j] - x[k]) + (y[j] - y[k]) * (y[j] - y[k]));
  }
  const double len = shell_step_length(area, smax, tri ? 1.0 : 0.0);
  // All frequencies times rho: w_m^2, and the translational part of w_s^2.
  const double wm2 = 4.0 * Em / (len * len), ww2 = kG * nd * (std::max(s11, s22) + std::fabs(s12));
  // Where the shear wave alone outruns the membrane estimate (SHRF (1 - nu) near 1 on distorted
  // elements), no inertia can help; the floor keeps alpha finite and large.
  const double need = (kG * nd * st + wm2 * t * t / 12.0) / std::max(wm2 - ww2, 0.25 * wm2);
  return std::max(classic, need);
}

}  // namespace valsalva::solver
