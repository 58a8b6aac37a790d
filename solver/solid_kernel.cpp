// Solid element kernels: one-point hexahedron (Flanagan-Belytschko uniform gradient at the centre)
// with viscous, stiffness and assumed-strain hourglass control; selective-reduced 8-point
// hexahedron (deviatoric at 8 points, pressure at one: B-bar / F-bar); constant-strain tetrahedron.
// All loops run over the kLanes elements of a batch so that they vectorise.
#include <algorithm>
#include <cmath>

#include "core/hex_geometry.hpp"
#include "solver/fastmath.hpp"
#include "solver/kernels.hpp"

namespace valsalva::solver {

namespace {

constexpr int L = kLanes;
// Isoparametric node coordinates (LS-DYNA order: 1-4 bottom face, 5-8 top face).
using hex::kEta;
using hex::kXi;
using hex::kZeta;
// Hourglass base vectors: eta*zeta, zeta*xi, xi*eta, xi*eta*zeta.
constexpr double kGamma[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                 {1, -1, -1, 1, -1, 1, 1, -1},
                                 {1, -1, 1, -1, 1, -1, 1, -1},
                                 {-1, 1, -1, 1, 1, -1, 1, -1}};
constexpr int kFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

inline std::size_t at(std::size_t b, std::size_t ncomp, std::size_t c) { return (b * ncomp + c) * L; }

/// Inverts the 3x3 matrices J (component-major, 9 x L) into inv; returns their determinants.
inline void invert3(const double (&J)[9][L], double (&inv)[9][L], double (&det)[L]) {
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    const double a = J[0][l], b = J[1][l], c = J[2][l], d = J[3][l], e = J[4][l], f = J[5][l], g = J[6][l],
                 h = J[7][l], i = J[8][l];
    const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    const double dt = a * A + b * B + c * C;
    det[l] = dt;
    const double r = dt != 0 ? 1.0 / dt : 0.0;
    inv[0][l] = A * r;
    inv[1][l] = -(b * i - c * h) * r;
    inv[2][l] = (b * f - c * e) * r;
    inv[3][l] = B * r;
    inv[4][l] = (a * i - c * g) * r;
    inv[5][l] = -(a * f - c * d) * r;
    inv[6][l] = C * r;
    inv[7][l] = -(a * h - b * g) * r;
    inv[8][l] = (a * e - b * d) * r;
  }
}

/// Velocity gradient on the mid-step geometry from the one on the end-of-step geometry: the
/// rates belong to x^{n+1/2} = x^{n+1} - dt/2 v, and for an affine motion
/// L_mid = L_end (I - h L_end)^-1, h = dt/2. Without it a rigid rotation shows a spurious
/// D ~ omega^2 dt / 2, which does stress work (1e-3 of the energy in a 90 degree turn).
/// The inverse is taken as its series I + hL + (hL)^2: the rest is (h|L|)^3 ~ 1e-15 at a stable
/// step, and it is two 3x3 products without a division, which vectorise over the lanes.
/// Returns det(I - h L_end) = V_mid / V_end (exact), for the stress work on the mid-step volume.
inline double to_midstep(double& l0, double& l1, double& l2, double& l3, double& l4, double& l5, double& l6,
                         double& l7, double& l8, double h) {
  const double a = 1 - h * l0, b = -h * l1, c = -h * l2, d = -h * l3, e = 1 - h * l4, f = -h * l5, g = -h * l6,
               k = -h * l7, i = 1 - h * l8;
  const double det = a * (e * i - f * k) - b * (d * i - f * g) + c * (d * k - e * g);
  // M = I + h L (I + h L) = I + hL + (hL)^2.
  const double p0 = 1 + h * l0, p1 = h * l1, p2 = h * l2, p3 = h * l3, p4 = 1 + h * l4, p5 = h * l5, p6 = h * l6,
               p7 = h * l7, p8 = 1 + h * l8;  // I + hL
  const double m0 = 1 + h * (l0 * p0 + l1 * p3 + l2 * p6), m1 = h * (l0 * p1 + l1 * p4 + l2 * p7),
               m2 = h * (l0 * p2 + l1 * p5 + l2 * p8), m3 = h * (l3 * p0 + l4 * p3 + l5 * p6),
               m4 = 1 + h * (l3 * p1 + l4 * p4 + l5 * p7), m5 = h * (l3 * p2 + l4 * p5 + l5 * p8),
               m6 = h * (l6 * p0 + l7 * p3 + l8 * p6), m7 = h * (l6 * p1 + l7 * p4 + l8 * p7),
               m8 = 1 + h * (l6 * p2 + l7 * p5 + l8 * p8);
  const double o0 = l0 * m0 + l1 * m3 + l2 * m6, o1 = l0 * m1 + l1 * m4 + l2 * m7, o2 = l0 * m2 + l1 * m5 + l2 * m8;
  const double o3 = l3 * m0 + l4 * m3 + l5 * m6, o4 = l3 * m1 + l4 * m4 + l5 * m7, o5 = l3 * m2 + l4 * m5 + l5 * m8;
  const double o6 = l6 * m0 + l7 * m3 + l8 * m6, o7 = l6 * m1 + l7 * m4 + l8 * m7, o8 = l6 * m2 + l7 * m5 + l8 * m8;
  l0 = o0, l1 = o1, l2 = o2, l3 = o3, l4 = o4, l5 = o5, l6 = o6, l7 = o7, l8 = o8;
  return det;
}
inline double to_midstep(double (&Lv)[9], double half_dt) {
  return to_midstep(Lv[0], Lv[1], Lv[2], Lv[3], Lv[4], Lv[5], Lv[6], Lv[7], Lv[8], half_dt);
}

/// Stable step of the batch, thesis eq. 4-5/4-6: dt = L / (Q + sqrt(Q^2 + c^2)) with
/// Q = Q2 c + Q1 L |tr D| in compression (the dimensionally consistent form of eq. 4-6; the
/// thesis prints q1 + q2 L |eps_kk|). `q2[l]` is the linear coefficient in force for element l
/// (see viscous_step_terms), the quadratic term acts while tr D < 0.
inline double element_step(double len, double c2, double trD, double q2, double q1) {
  const double c = std::sqrt(std::max(c2, 0.0));
  const double qb = q2 * c + q1 * len * std::max(-trD, 0.0);
  return len / (qb + std::sqrt(qb * qb + c * c));
}
inline void stable_step(const double* len, const double* c2, const double* trD, const double* q2, double q1,
                        int count, BatchResult& r) {
  for (int l = 0; l < count; ++l) {
    const double dt = element_step(len[l], c2[l], trD[l], q2[l], q1);
    if (dt < r.dt) {
      r.dt = dt;
      r.dt_lane = l;
    }
  }
}

/// The linear bulk-viscosity term Q2 c of eq. 4-6 stays in an element's step for kCompressionHold
/// cycles after it was last in compression, not only while tr D < 0. The fastest mode of an element
/// near its stability limit oscillates with a period of about 3 steps (sin(w dt / 2) = w dt_crit / 2)
/// and changes the sign of tr D within it; a step that followed that sign jumped by 6 % (Q2 = 0.06)
/// in step with the mode and pumped it (parametric resonance): a nearly incompressible tissue cube
/// pulled at TSSFAC 0.9 grew a lateral oscillation of period 3 steps until its volume went negative,
/// though every step was below the damped critical one. Held over more than two such periods, the
/// step is constant while the mode rings; at rest and in sustained expansion it is eq. 4-6's.
inline constexpr std::uint8_t kCompressionHold = 8;

/// Updates each element's count of cycles since its last compression and gives the Q2 it steps with.
inline void viscous_step_terms(const double* trD, double q2, std::uint8_t* since, int count, double* q2_of) {
  for (int l = 0; l < count; ++l) {
    since[l] = trD[l] < 0 ? 0 : static_cast<std::uint8_t>(std::min<int>(since[l] + 1, kCompressionHold));
    q2_of[l] = since[l] < kCompressionHold ? q2 : 0.0;
  }
}

/// Elements in a batch that exist (the rest are padding).
inline int lanes_in(const SolidBlock& blk, std::size_t b) {
  return static_cast<int>(std::min<std::size_t>(L, blk.count - b * L));
}

/// The batch's stable step with mass scaling: elements whose own step is below the target first
/// gain mass (scale_mass), then every step is taken with the scaled mass (the step grows with
/// sqrt(rho)), so that the step is already the scaled one in the cycle the mass is added.
inline void scaled_stable_step(const SolidBlock& blk, SolidBlockState& st, std::size_t b, const StepInfo& step,
                               const double* len, const double* c2, const double* trD, double rho0, int count,
                               BatchResult& r) {
  const double* v0 = &blk.vol0[b * L];
  double* am = &st.added_mass[b * L];
  alignas(64) double q2[L];
  viscous_step_terms(trD, blk.q2, &st.since_compression[b * L], count, q2);
  if (step.dt2ms != 0)
    for (int l = 0; l < count; ++l)
      if (scale_mass(element_step(len[l], c2[l], trD[l], q2[l], blk.q1), rho0 * v0[l], step, am[l]))
        r.mass_changed = true;
  alignas(64) double c2s[L];
  for (int l = 0; l < L; ++l) {
    const double me = rho0 * v0[l];
    c2s[l] = c2[l] * me / (me + am[l]);
  }
  stable_step(len, c2s, trD, q2, blk.q1, count, r);
}

/// Node permutations of the Flanagan-Belytschko volume-derivative formula (their Table 1).
constexpr int kPerm[8][8] = {{0, 1, 2, 3, 4, 5, 6, 7}, {1, 2, 3, 0, 5, 6, 7, 4}, {2, 3, 0, 1, 6, 7, 4, 5},
                             {3, 0, 1, 2, 7, 4, 5, 6}, {4, 7, 6, 5, 0, 3, 2, 1}, {5, 4, 7, 6, 1, 0, 3, 2},
                             {6, 5, 4, 7, 2, 1, 0, 3}, {7, 6, 5, 4, 3, 2, 1, 0}};

/// d(volume)/dx of node p[0] from the y and z coordinates (cyclic: dV/dy from z, x; dV/dz from x, y).
inline double dvol(const double* y, const double* z, const int* p) {
  const double y2 = y[p[1] * L], y3 = y[p[2] * L], y4 = y[p[3] * L], y5 = y[p[4] * L], y6 = y[p[5] * L],
               y8 = y[p[7] * L];
  const double z2 = z[p[1] * L], z3 = z[p[2] * L], z4 = z[p[3] * L], z5 = z[p[4] * L], z6 = z[p[5] * L],
               z8 = z[p[7] * L];
  return (y2 * ((z6 - z3) - (z4 - z5)) + y3 * (z2 - z4) + y4 * ((z3 - z8) - (z5 - z2)) +
          y5 * ((z8 - z6) - (z2 - z4)) + y6 * (z5 - z2) + y8 * (z4 - z5)) *
         (1.0 / 12.0);
}

/// Uniform gradient B = (dV/dx) / V and the exact volume V of the trilinear hexahedra of a batch.
inline void uniform_gradient(const double (&X)[3][8][L], double (&B)[3][8][L], double (&vol)[L]) {
  for (int k = 0; k < 8; ++k) {
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      B[0][k][l] = dvol(&X[1][0][l], &X[2][0][l], kPerm[k]);
      B[1][k][l] = dvol(&X[2][0][l], &X[0][0][l], kPerm[k]);
      B[2][k][l] = dvol(&X[0][0][l], &X[1][0][l], kPerm[k]);
    }
  }
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    double v = 0;
    for (int k = 0; k < 8; ++k) v += X[0][k][l] * B[0][k][l];
    vol[l] = v;
  }
  alignas(64) double rv[L];
#pragma omp simd
  for (int l = 0; l < L; ++l) rv[l] = 1.0 / vol[l];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 8; ++k) {
#pragma omp simd
      for (int l = 0; l < L; ++l) B[i][k][l] *= rv[l];
    }
}

// ---- one-point hexahedron --------------------------------------------------------------------
BatchResult hex1(const SolidBlock& blk, SolidBlockState& st, std::size_t b, const NodeView& nv, double* cf,
                 const StepInfo& step) {
  BatchResult res;
  const int count = lanes_in(blk, b);
  const mat::Material& m = *blk.material;
  const std::int32_t* conn = &blk.conn[at(b, 8, 0)];

  alignas(64) double X[3][8][L], V[3][8][L];
  for (int k = 0; k < 8; ++k) {
    const std::int32_t* c = conn + k * L;
    for (int l = 0; l < L; ++l) {
      const std::int32_t n = c[l];
      X[0][k][l] = nv.x[n];
      X[1][k][l] = nv.y[n];
      X[2][k][l] = nv.z[n];
      V[0][k][l] = nv.vx[n];
      V[1][k][l] = nv.vy[n];
      V[2][k][l] = nv.vz[n];
    }
  }
  // Jacobian at the centre: J_ij = dx_i/dxi_j = 1/8 sum_k x_ik s_jk (deformation gradient, frame).
  alignas(64) double J[9][L];
  const double* S[3] = {kXi, kEta, kZeta};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        double s = 0;
        for (int k = 0; k < 8; ++k) s += X[i][k][l] * S[j][k];
        J[3 * i + j][l] = 0.125 * s;
      }
    }
  // Flanagan-Belytschko uniform gradient: b = dV/dx of the exact trilinear volume, B = b / V (the
  // volume average of the shape-function gradients), which makes the constant-strain patch test
  // exact on distorted meshes.
  alignas(64) double Bm[3][8][L], vol[L];
  uniform_gradient(X, Bm, vol);
  for (int l = 0; l < count; ++l)
    if (!(vol[l] > 0)) {
      res.bad_lane = l;
      res.bad_value = vol[l];
      return res;
    }
  // Deformation gradient F = J J0^-1 and velocity gradient L = sum_k v_k (x) b_k.
  alignas(64) double F[9][L], D[6][L];
  const double* ref = &blk.ref[at(b, 9, 0)];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
#pragma omp simd
      for (int l = 0; l < L; ++l)
        F[3 * i + j][l] = J[3 * i + 0][l] * ref[(0 * 3 + j) * L + l] + J[3 * i + 1][l] * ref[(1 * 3 + j) * L + l] +
                          J[3 * i + 2][l] * ref[(2 * 3 + j) * L + l];
    }
  alignas(64) double Lv[9][L], vmid[L];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        double s = 0;
        for (int k = 0; k < 8; ++k) s += V[i][k][l] * Bm[j][k][l];
        Lv[3 * i + j][l] = s;
      }
    }
  const double half_dt = 0.5 * step.dt;
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    vmid[l] = to_midstep(Lv[0][l], Lv[1][l], Lv[2][l], Lv[3][l], Lv[4][l], Lv[5][l], Lv[6][l], Lv[7][l], Lv[8][l],
                         half_dt) * vol[l];
    D[0][l] = Lv[0][l];
    D[1][l] = Lv[4][l];
    D[2][l] = Lv[8][l];
    D[3][l] = 0.5 * (Lv[1][l] + Lv[3][l]);
    D[4][l] = 0.5 * (Lv[5][l] + Lv[7][l]);
    D[5][l] = 0.5 * (Lv[6][l] + Lv[2][l]);
  }
  // Material.
  const int nh = m.history_count();
  double* sig = &st.sigma[at(b, 6, 0)];
  alignas(64) double sold[6][L], c2[L];
  for (int c = 0; c < 6; ++c)
    for (int l = 0; l < L; ++l) sold[c][l] = sig[c * L + l];
  mat::SolidBatch mb;
  mb.n = L;
  mb.dt = step.dt;
  mb.time = step.time;
  mb.F = &F[0][0];
  mb.D = &D[0][0];
  mb.Q = blk.axes.empty() ? nullptr : &blk.axes[at(b, 9, 0)];
  mb.hist = nh ? &st.hist[at(b, nh, 0)] : nullptr;
  mb.sigma = sig;
  mb.c2 = c2;
  // Laws that stiffen their hourglass control themselves (energy-consistent form, below).
  const bool stiffness_form = blk.hourglass == HourglassType::StiffnessFB || blk.hourglass == HourglassType::AssumedStrain;
  const bool own_stiffening = stiffness_form && m.hourglass_stiffening();
  alignas(64) double hs[L], hds[6][L];
  if (own_stiffening) {
    mb.hg_stiff = hs;
    mb.hg_dlog = &hds[0][0];
  }
  m.solid_stress(mb);

  // Bulk viscosity, stress work, corner forces.
  const double rho0 = m.density();
  const double* v0 = &blk.vol0[b * L];
  alignas(64) double q[L], trD[L], len[L], de[L], hcb[L];
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    trD[l] = D[0][l] + D[1][l] + D[2][l];
    const double rho = rho0 * v0[l] / vol[l];
    const double h = cbrt_positive(vol[l]);
    hcb[l] = h;
    const double c = std::sqrt(std::max(c2[l], 0.0));
    q[l] = trD[l] < 0 ? rho * h * (blk.q1 * h * trD[l] * trD[l] - blk.q2 * c * trD[l]) : 0.0;
    double w = 0;
    for (int c6 = 0; c6 < 3; ++c6) w += (0.5 * (sold[c6][l] + sig[c6 * L + l]) - q[l]) * D[c6][l];
    for (int c6 = 3; c6 < 6; ++c6) w += 2.0 * 0.5 * (sold[c6][l] + sig[c6 * L + l]) * D[c6][l];
    de[l] = w * vmid[l] * step.dt;
  }
  // f_ik = V sum_j s_ij b_jk, s = sigma - q I.
  alignas(64) double Fc[3][8][L];
  for (int k = 0; k < 8; ++k) {
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      const double sxx = sig[0 * L + l] - q[l], syy = sig[1 * L + l] - q[l], szz = sig[2 * L + l] - q[l];
      const double sxy = sig[3 * L + l], syz = sig[4 * L + l], szx = sig[5 * L + l];
      const double bx = Bm[0][k][l], by = Bm[1][k][l], bz = Bm[2][k][l];
      Fc[0][k][l] = vol[l] * (sxx * bx + sxy * by + szx * bz);
      Fc[1][k][l] = vol[l] * (sxy * bx + syy * by + syz * bz);
      Fc[2][k][l] = vol[l] * (szx * bx + syz * by + szz * bz);
    }
  }

  // Hourglass control.
  alignas(64) double ehg[L];
  for (int l = 0; l < L; ++l) ehg[l] = 0;
  if (blk.hourglass != HourglassType::None) {
    // gamma_ak = Gamma_ak - (sum_j x_ij Gamma_aj) b_ik: orthogonal to every linear field.
    alignas(64) double g[4][8][L];
    for (int a = 0; a < 4; ++a) {
      alignas(64) double h[3][L];
      for (int i = 0; i < 3; ++i) {
#pragma omp simd
        for (int l = 0; l < L; ++l) {
          double s = 0;
          for (int k = 0; k < 8; ++k) s += X[i][k][l] * kGamma[a][k];
          h[i][l] = s;
        }
      }
      for (int k = 0; k < 8; ++k) {
#pragma omp simd
        for (int l = 0; l < L; ++l)
          g[a][k][l] = kGamma[a][k] - (h[0][l] * Bm[0][k][l] + h[1][l] * Bm[1][k][l] + h[2][l] * Bm[2][k][l]);
      }
    }
    // Hourglass velocities qd_ia = sum_k v_ik g_ak (Gamma for the standard viscous form).
    const bool plain = blk.hourglass == HourglassType::Viscous;
    alignas(64) double qd[3][4][L];
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 4; ++a) {
#pragma omp simd
        for (int l = 0; l < L; ++l) {
          double s = 0;
          for (int k = 0; k < 8; ++k) s += V[i][k][l] * (plain ? kGamma[a][k] : g[a][k][l]);
          qd[i][a][l] = s;
        }
      }
    alignas(64) double fh[3][4][L];  // generalized hourglass forces (global frame)
    const bool viscous = blk.hourglass == HourglassType::Viscous || blk.hourglass == HourglassType::ViscousFB;
    if (blk.hourglass == HourglassType::Viscous || blk.hourglass == HourglassType::ViscousFB) {
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        const double rho = rho0 * v0[l] / vol[l];
        const double ah = blk.qm * rho * std::sqrt(std::max(c2[l], 0.0)) * hcb[l] * hcb[l] * 0.25;
        for (int i = 0; i < 3; ++i)
          for (int a = 0; a < 4; ++a) fh[i][a][l] = ah * qd[i][a][l];
      }
    } else {
      // Corotational frame from the Jacobian columns: e1 along dx/dxi, e2 in the xi-eta plane.
      alignas(64) double R[9][L], hl[3][L];
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        const double j1x = J[0][l], j1y = J[3][l], j1z = J[6][l];
        const double j2x = J[1][l], j2y = J[4][l], j2z = J[7][l];
        const double j3x = J[2][l], j3y = J[5][l], j3z = J[8][l];
        const double a = std::sqrt(j1x * j1x + j1y * j1y + j1z * j1z);
        const double bb = std::sqrt(j2x * j2x + j2y * j2y + j2z * j2z);
        const double cc = std::sqrt(j3x * j3x + j3y * j3y + j3z * j3z);
        double e1x = j1x / a, e1y = j1y / a, e1z = j1z / a;
        const double p = j2x * e1x + j2y * e1y + j2z * e1z;
        double e2x = j2x - p * e1x, e2y = j2y - p * e1y, e2z = j2z - p * e1z;
        const double n2 = std::sqrt(e2x * e2x + e2y * e2y + e2z * e2z);
        e2x /= n2;
        e2y /= n2;
        e2z /= n2;
        R[0][l] = e1x; R[1][l] = e1y; R[2][l] = e1z;
        R[3][l] = e2x; R[4][l] = e2y; R[5][l] = e2z;
        R[6][l] = e1y * e2z - e1z * e2y;
        R[7][l] = e1z * e2x - e1x * e2z;
        R[8][l] = e1x * e2y - e1y * e2x;
        hl[0][l] = a;
        hl[1][l] = bb;
        hl[2][l] = cc;
      }
      double* hq = &st.hg[at(b, 12, 0)];
      alignas(64) double whg[L], gla[L], glb[L], glc[L], pvol[L];
      double* hstored = &st.hg_stored[b * L];
      const double* c20 = &st.c2_0[b * L];
      const double E0 = 9.0 * m.bulk_modulus() * m.shear_modulus() / (3.0 * m.bulk_modulus() + m.shear_modulus());
      const double G0 = m.shear_modulus();
      const double M0 = m.longitudinal_modulus();
      // The stiffening of the law is that of c^2 without a penalty bulk term: with P = 100 C the
      // bulk part hides the exponential stiffening of the tissue (c^2 up 36 % while the fibre
      // modulus is up 5x), and hourglass modes that grow soft against a stiffened wall take over a
      // pressurised valve root (hourglass energy 43 % of the internal energy at t = 0.15 s).
      const double pb = m.penalty_bulk() / rho0;
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        // Local hourglass rates, integrated in the corotational frame (objective).
        double Q[3][4], Qm[3][4], rate[3][4];
        for (int mm = 0; mm < 3; ++mm)
          for (int a = 0; a < 4; ++a) {
            const double r = R[3 * mm][l] * qd[0][a][l] + R[3 * mm + 1][l] * qd[1][a][l] + R[3 * mm + 2][l] * qd[2][a][l];
            double& s = hq[(mm * 4 + a) * L + l];
            s += step.dt * r;
            Q[mm][a] = s;
            Qm[mm][a] = s - 0.5 * step.dt * r;  // mid-step value, for the energy
            rate[mm][a] = r;
          }
        // Stiffening: the law's own s(E), or the current wave speed without its penalty bulk part.
        const double J = vol[l] / v0[l];
        const double dev0 = c20[l] - pb;
        const double stiff =
            own_stiffening ? hs[l]
                           : std::clamp((c2[l] - 0.5 * pb * (J * J + 1.0)) / (dev0 > 0 ? dev0 : 1.0), 1.0,
                                        mat::kMaxHourglassStiffening);
        const double Vv = vol[l];
        const double a = hl[0][l], bb = hl[1][l], cc = hl[2][l];
        // Generalised hourglass forces P(Q) of the stiffness forms (linear in Q this step).
        auto generalized = [&](const double (&Qx)[3][4], double (&P)[3][4]) {
          for (int mm = 0; mm < 3; ++mm)
            for (int q4 = 0; q4 < 4; ++q4) P[mm][q4] = 0;
          if (blk.hourglass == HourglassType::AssumedStrain) {
            // Energy of the assumed strain field of the hourglass modes (amplitudes Q/8): normal
            // strains of all modes; shear only the parts linear in the third coordinate, which
            // leave pure bending and twist free of spurious shear (Belytschko-Bindeman).
            const double E = blk.qm * E0 * stiff, G = blk.qm * G0 * stiff;
            const double ia2 = 1 / (a * a), ib2 = 1 / (bb * bb), ic2 = 1 / (cc * cc);
            double A[3][4];
            for (int mm = 0; mm < 3; ++mm)
              for (int q4 = 0; q4 < 4; ++q4) A[mm][q4] = Qx[mm][q4] * 0.125;
            P[0][1] = E * Vv / 3 * ia2 * A[0][1];
            P[0][2] = E * Vv / 3 * ia2 * A[0][2];
            P[0][3] = E * Vv / 9 * ia2 * A[0][3];
            P[1][0] = E * Vv / 3 * ib2 * A[1][0];
            P[1][2] = E * Vv / 3 * ib2 * A[1][2];
            P[1][3] = E * Vv / 9 * ib2 * A[1][3];
            P[2][0] = E * Vv / 3 * ic2 * A[2][0];
            P[2][1] = E * Vv / 3 * ic2 * A[2][1];
            P[2][3] = E * Vv / 9 * ic2 * A[2][3];
            const double s1 = A[0][0] / bb + A[1][1] / a;   // gamma_xy ~ zeta
            const double s2 = A[1][1] / cc + A[2][2] / bb;  // gamma_yz ~ xi
            const double s3 = A[2][2] / a + A[0][0] / cc;   // gamma_zx ~ eta
            P[0][0] = G * Vv / 3 * (s1 / bb + s3 / cc);
            P[1][1] = G * Vv / 3 * (s1 / a + s2 / cc);
            P[2][2] = G * Vv / 3 * (s2 / bb + s3 / a);
            // dQ_amplitude/du = g/8
            for (int mm = 0; mm < 3; ++mm)
              for (int q4 = 0; q4 < 4; ++q4) P[mm][q4] *= 0.125;
          } else {
            const double k = blk.qm * M0 * stiff * hcb[l] * 0.25;
            for (int mm = 0; mm < 3; ++mm)
              for (int q4 = 0; q4 < 4; ++q4) P[mm][q4] = k * Qx[mm][q4];
          }
        };
        double P[3][4];
        generalized(Q, P);
        if (!own_stiffening) {
          // Work of the (linear) hourglass stiffness over the step: P at mid step times the rate,
          // exactly the change of its stored energy while the moduli stand still.
          double Pm[3][4], w = 0;
          generalized(Qm, Pm);
          for (int mm = 0; mm < 3; ++mm)
            for (int q4 = 0; q4 < 4; ++q4) w += Pm[mm][q4] * rate[mm][q4];
          ehg[l] = step.dt * w;
        }
        // A law's own stiffening makes the stored energy W_h = s(E) W0(Q) = Q . P / 2 (P is linear in
        // Q) a potential: its gradient through the mean strain, the stress W_h / V Fl (d ln s/dE) Fl^T,
        // is added below, so that no cycle of E and Q creates energy (k(t) Q alone does work
        // -1/2 oint Q^2 dk). The hourglass energy is then W_h itself.
        if (own_stiffening) {
          double wh = 0;
          for (int mm = 0; mm < 3; ++mm)
            for (int q4 = 0; q4 < 4; ++q4) wh += 0.5 * Q[mm][q4] * P[mm][q4];
          whg[l] = wh;
          ehg[l] = wh - hstored[l];
          hstored[l] = wh;
          // The moduli also depend on the geometry: W_h grows with the volume (as V for IHQ 6/7, as
          // V^(1/3) for 4/5) and IHQ 6/7 falls with the element's lengths a, b, c (|dx/dxi| ...),
          // da/dx_k = (j1 / a) xi_k / 8. Their gradients complete the potential.
          double dwa = 0, dwb = 0, dwc = 0, dwv = wh / (3 * Vv);
          if (blk.hourglass == HourglassType::AssumedStrain) {
            const double Es = blk.qm * E0 * stiff * Vv / 6, Gs = blk.qm * G0 * stiff * Vv / 3;
            double A[3][4];
            for (int mm = 0; mm < 3; ++mm)
              for (int q4 = 0; q4 < 4; ++q4) A[mm][q4] = Q[mm][q4] * 0.125;
            const double s1 = A[0][0] / bb + A[1][1] / a, s2 = A[1][1] / cc + A[2][2] / bb,
                         s3 = A[2][2] / a + A[0][0] / cc;
            const double na = A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[0][3] * A[0][3] / 3;
            const double nb = A[1][0] * A[1][0] + A[1][2] * A[1][2] + A[1][3] * A[1][3] / 3;
            const double nc = A[2][0] * A[2][0] + A[2][1] * A[2][1] + A[2][3] * A[2][3] / 3;
            dwa = -(2 * Es * na / a + Gs * (s1 * A[1][1] + s3 * A[2][2])) / (a * a);
            dwb = -(2 * Es * nb / bb + Gs * (s1 * A[0][0] + s2 * A[2][2])) / (bb * bb);
            dwc = -(2 * Es * nc / cc + Gs * (s2 * A[1][1] + s3 * A[0][0])) / (cc * cc);
            dwv = wh / Vv;
          }
          gla[l] = 0.125 * dwa / a;
          glb[l] = 0.125 * dwb / bb;
          glc[l] = 0.125 * dwc / cc;
          pvol[l] = Vv * dwv;
        }
        // Back to the global frame.
        for (int i = 0; i < 3; ++i)
          for (int a = 0; a < 4; ++a)
            fh[i][a][l] = R[i][l] * P[0][a] + R[3 + i][l] * P[1][a] + R[6 + i][l] * P[2][a];
      }
      if (own_stiffening)
        for (int k = 0; k < 8; ++k) {
#pragma omp simd
          for (int l = 0; l < L; ++l) {
            const double t0 = hds[0][l], t1 = hds[1][l], t2 = hds[2][l], t3 = hds[3][l], t4 = hds[4][l],
                         t5 = hds[5][l];
            const double bx = Bm[0][k][l], by = Bm[1][k][l], bz = Bm[2][k][l], w = whg[l], pv = pvol[l];
            const double ga = gla[l] * kXi[k], gb = glb[l] * kEta[k], gc = glc[l] * kZeta[k];
            Fc[0][k][l] += w * (t0 * bx + t3 * by + t5 * bz) + pv * bx + ga * J[0][l] + gb * J[1][l] + gc * J[2][l];
            Fc[1][k][l] += w * (t3 * bx + t1 * by + t4 * bz) + pv * by + ga * J[3][l] + gb * J[4][l] + gc * J[5][l];
            Fc[2][k][l] += w * (t5 * bx + t4 * by + t2 * bz) + pv * bz + ga * J[6][l] + gb * J[7][l] + gc * J[8][l];
          }
        }
    }
    for (int k = 0; k < 8; ++k) {
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        double f[3];
        for (int i = 0; i < 3; ++i) {
          double s = 0;
          for (int a = 0; a < 4; ++a) s += fh[i][a][l] * (plain ? kGamma[a][k] : g[a][k][l]);
          f[i] = s;
        }
        Fc[0][k][l] += f[0];
        Fc[1][k][l] += f[1];
        Fc[2][k][l] += f[2];
        if (viscous) ehg[l] += step.dt * (f[0] * V[0][k][l] + f[1] * V[1][k][l] + f[2] * V[2][k][l]);
      }
    }
  }
  // Corner forces out.
  double* out = cf + at(b, 8 * 3, 0);
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 3; ++i) {
      double* o = out + (k * 3 + i) * L;
#pragma omp simd
      for (int l = 0; l < L; ++l) o[l] = l < count ? Fc[i][k][l] : 0.0;
    }
  // Characteristic length V / A_max and the stable step.
#pragma omp simd
  for (int l = 0; l < L; ++l) {
    double amax = 0;
    for (const auto& f : kFaces) {
      const double ax = X[0][f[2]][l] - X[0][f[0]][l], ay = X[1][f[2]][l] - X[1][f[0]][l],
                   az = X[2][f[2]][l] - X[2][f[0]][l];
      const double bx = X[0][f[3]][l] - X[0][f[1]][l], by = X[1][f[3]][l] - X[1][f[1]][l],
                   bz = X[2][f[3]][l] - X[2][f[1]][l];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      amax = std::max(amax, cx * cx + cy * cy + cz * cz);  // (2 A)^2: one square root below
    }
    len[l] = vol[l] / (0.5 * std::sqrt(amax));
  }
  BatchResult sr;
  scaled_stable_step(blk, st, b, step, len, c2, trD, rho0, count, sr);
  res.mass_changed = res.mass_changed || sr.mass_changed;
  res.dt = sr.dt;
  res.dt_lane = sr.dt_lane;
  double* ei = &st.eint[b * L];
  double* eh = &st.ehg[b * L];
  for (int l = 0; l < count; ++l) {
    if (!std::isfinite(de[l]) || !std::isfinite(sig[l]) || !std::isfinite(ehg[l])) {
      res.bad_lane = l;
      res.bad_value = std::nan("");
      return res;
    }
    ei[l] += de[l];
    eh[l] += ehg[l];
    res.d_internal += de[l];
    res.d_hourglass += ehg[l];
  }
  return res;
}

// ---- selective-reduced hexahedron ------------------------------------------------------------
BatchResult hex2(const SolidBlock& blk, SolidBlockState& st, std::size_t b, const NodeView& nv, double* cf,
                 const StepInfo& step) {
  BatchResult res;
  const int count = lanes_in(blk, b);
  const mat::Material& m = *blk.material;
  const std::int32_t* conn = &blk.conn[at(b, 8, 0)];
  alignas(64) double X[3][8][L], V[3][8][L];
  for (int k = 0; k < 8; ++k)
    for (int l = 0; l < L; ++l) {
      const std::int32_t n = conn[k * L + l];
      X[0][k][l] = nv.x[n];
      X[1][k][l] = nv.y[n];
      X[2][k][l] = nv.z[n];
      V[0][k][l] = nv.vx[n];
      V[1][k][l] = nv.vy[n];
      V[2][k][l] = nv.vz[n];
    }
  const double gp = hex::gauss_point();
  alignas(64) double Bg[8][3][8][L], wJ[8][L], rmid[8][L], Fg[8][9][L], Dg[8][6][L];
  alignas(64) double vol[L], trDbar[L], bbar[3][8][L];
  for (int l = 0; l < L; ++l) {
    vol[l] = 0;
    trDbar[l] = 0;
  }
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 8; ++k)
      for (int l = 0; l < L; ++l) bbar[i][k][l] = 0;
  for (int g = 0; g < 8; ++g) {
    const double xg = gp * kXi[g], eg = gp * kEta[g], zg = gp * kZeta[g];
    double dN[3][8];
    for (int k = 0; k < 8; ++k) {
      dN[0][k] = 0.125 * kXi[k] * (1 + eg * kEta[k]) * (1 + zg * kZeta[k]);
      dN[1][k] = 0.125 * kEta[k] * (1 + xg * kXi[k]) * (1 + zg * kZeta[k]);
      dN[2][k] = 0.125 * kZeta[k] * (1 + xg * kXi[k]) * (1 + eg * kEta[k]);
    }
    alignas(64) double J[9][L], Ji[9][L], det[L];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < L; ++l) {
          double s = 0;
          for (int k = 0; k < 8; ++k) s += X[i][k][l] * dN[j][k];
          J[3 * i + j][l] = s;
        }
    invert3(J, Ji, det);
    for (int l = 0; l < count; ++l)
      if (!(det[l] > 0)) {
        res.bad_lane = l;
        res.bad_value = det[l];
        return res;
      }
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 8; ++k)
        for (int l = 0; l < L; ++l)
          Bg[g][i][k][l] = dN[0][k] * Ji[0 * 3 + i][l] + dN[1][k] * Ji[1 * 3 + i][l] + dN[2][k] * Ji[2 * 3 + i][l];
    const double* ref = &blk.ref_gp[((b * 8 + g) * 9) * L];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int l = 0; l < L; ++l)
          Fg[g][3 * i + j][l] = J[3 * i][l] * ref[j * L + l] + J[3 * i + 1][l] * ref[(3 + j) * L + l] +
                                J[3 * i + 2][l] * ref[(6 + j) * L + l];
    for (int l = 0; l < L; ++l) {
      wJ[g][l] = det[l];
      vol[l] += det[l];
    }
    for (int l = 0; l < L; ++l) {
      double Lv[9];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          double s = 0;
          for (int k = 0; k < 8; ++k) s += V[i][k][l] * Bg[g][j][k][l];
          Lv[3 * i + j] = s;
        }
      rmid[g][l] = to_midstep(Lv, 0.5 * step.dt);
      Dg[g][0][l] = Lv[0];
      Dg[g][1][l] = Lv[4];
      Dg[g][2][l] = Lv[8];
      Dg[g][3][l] = 0.5 * (Lv[1] + Lv[3]);
      Dg[g][4][l] = 0.5 * (Lv[5] + Lv[7]);
      Dg[g][5][l] = 0.5 * (Lv[6] + Lv[2]);
      trDbar[l] += det[l] * (Lv[0] + Lv[4] + Lv[8]);
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 8; ++k) bbar[i][k][l] += det[l] * Bg[g][i][k][l];
    }
  }
  const double* v0 = &blk.vol0[b * L];
  for (int l = 0; l < L; ++l) {
    trDbar[l] /= vol[l];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 8; ++k) bbar[i][k][l] /= vol[l];
  }
  // F-bar and B-bar: the volumetric part of F and D is the element average.
  for (int g = 0; g < 8; ++g)
    for (int l = 0; l < L; ++l) {
      double* f = &Fg[g][0][l];
      const double a = f[0], bq = f[L], c = f[2 * L], d = f[3 * L], e = f[4 * L], ff = f[5 * L], gg = f[6 * L],
                   h = f[7 * L], i = f[8 * L];
      const double detF = a * (e * i - ff * h) - bq * (d * i - ff * gg) + c * (d * h - e * gg);
      const double Jbar = vol[l] / v0[l];
      const double s = std::cbrt(Jbar / detF);
      for (int q9 = 0; q9 < 9; ++q9) Fg[g][q9][l] *= s;
      const double tr = Dg[g][0][l] + Dg[g][1][l] + Dg[g][2][l];
      for (int q3 = 0; q3 < 3; ++q3) Dg[g][q3][l] += (trDbar[l] - tr) / 3.0;
    }
  const int nh = m.history_count();
  alignas(64) double c2g[8][L], sold[6][L];
  alignas(64) double Fc[3][8][L];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 8; ++k)
      for (int l = 0; l < L; ++l) Fc[i][k][l] = 0;
  alignas(64) double de[L], pbar[L];
  for (int l = 0; l < L; ++l) {
    de[l] = 0;
    pbar[l] = 0;
  }
  for (int g = 0; g < 8; ++g) {
    double* sig = &st.sigma[((b * 8 + g) * 6) * L];
    for (int c = 0; c < 6; ++c)
      for (int l = 0; l < L; ++l) sold[c][l] = sig[c * L + l];
    mat::SolidBatch mb;
    mb.n = L;
    mb.dt = step.dt;
    mb.time = step.time;
    mb.F = &Fg[g][0][0];
    mb.D = &Dg[g][0][0];
    mb.Q = blk.axes.empty() ? nullptr : &blk.axes[at(b, 9, 0)];
    mb.hist = nh ? &st.hist[((b * 8 + g) * nh) * L] : nullptr;
    mb.sigma = sig;
    mb.c2 = c2g[g];
    m.solid_stress(mb);
    for (int l = 0; l < L; ++l) {
      double w = 0;
      for (int c = 0; c < 3; ++c) w += 0.5 * (sold[c][l] + sig[c * L + l]) * Dg[g][c][l];
      for (int c = 3; c < 6; ++c) w += (sold[c][l] + sig[c * L + l]) * Dg[g][c][l];
      de[l] += w * wJ[g][l] * rmid[g][l] * step.dt;
      const double p = (sig[l] + sig[L + l] + sig[2 * L + l]) / 3.0;
      pbar[l] += p * wJ[g][l];
      // Deviatoric part at the point.
      const double sxx = sig[l] - p, syy = sig[L + l] - p, szz = sig[2 * L + l] - p;
      const double sxy = sig[3 * L + l], syz = sig[4 * L + l], szx = sig[5 * L + l];
      for (int k = 0; k < 8; ++k) {
        const double bx = Bg[g][0][k][l], by = Bg[g][1][k][l], bz = Bg[g][2][k][l];
        Fc[0][k][l] += wJ[g][l] * (sxx * bx + sxy * by + szx * bz);
        Fc[1][k][l] += wJ[g][l] * (sxy * bx + syy * by + syz * bz);
        Fc[2][k][l] += wJ[g][l] * (szx * bx + syz * by + szz * bz);
      }
    }
  }
  // Volumetric part with the mean pressure and the averaged gradient, plus bulk viscosity.
  const double rho0 = m.density();
  alignas(64) double c2[L], len[L], q[L];
  for (int l = 0; l < L; ++l) {
    c2[l] = 0;
    for (int g = 0; g < 8; ++g) c2[l] = std::max(c2[l], c2g[g][l]);
    const double rho = rho0 * v0[l] / vol[l];
    const double h = cbrt_positive(vol[l]);
    const double c = std::sqrt(std::max(c2[l], 0.0));
    q[l] = trDbar[l] < 0 ? rho * h * (blk.q1 * h * trDbar[l] * trDbar[l] - blk.q2 * c * trDbar[l]) : 0.0;
    const double pm = pbar[l] - q[l] * vol[l];  // integral of (mean stress - q) over the element
    for (int k = 0; k < 8; ++k)
      for (int i = 0; i < 3; ++i) Fc[i][k][l] += pm * bbar[i][k][l];
    de[l] += -q[l] * trDbar[l] * vol[l] * step.dt;
  }
  double* out = cf + at(b, 8 * 3, 0);
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 3; ++i)
      for (int l = 0; l < L; ++l) out[(k * 3 + i) * L + l] = l < count ? Fc[i][k][l] : 0.0;
  for (int l = 0; l < L; ++l) {
    double amax = 0;
    for (const auto& f : kFaces) {
      const double ax = X[0][f[2]][l] - X[0][f[0]][l], ay = X[1][f[2]][l] - X[1][f[0]][l],
                   az = X[2][f[2]][l] - X[2][f[0]][l];
      const double bx = X[0][f[3]][l] - X[0][f[1]][l], by = X[1][f[3]][l] - X[1][f[1]][l],
                   bz = X[2][f[3]][l] - X[2][f[1]][l];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      amax = std::max(amax, cx * cx + cy * cy + cz * cz);  // (2 A)^2: one square root below
    }
    len[l] = vol[l] / (0.5 * std::sqrt(amax));
  }
  scaled_stable_step(blk, st, b, step, len, c2, trDbar, rho0, count, res);
  double* ei = &st.eint[b * L];
  for (int l = 0; l < count; ++l) {
    if (!std::isfinite(de[l])) {
      res.bad_lane = l;
      res.bad_value = std::nan("");
      return res;
    }
    ei[l] += de[l];
    res.d_internal += de[l];
  }
  return res;
}

// ---- constant-strain tetrahedron -------------------------------------------------------------
BatchResult tet1(const SolidBlock& blk, SolidBlockState& st, std::size_t b, const NodeView& nv, double* cf,
                 const StepInfo& step) {
  BatchResult res;
  const int count = lanes_in(blk, b);
  const mat::Material& m = *blk.material;
  const std::int32_t* conn = &blk.conn[at(b, 4, 0)];
  alignas(64) double X[3][4][L], V[3][4][L];
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < L; ++l) {
      const std::int32_t n = conn[k * L + l];
      X[0][k][l] = nv.x[n];
      X[1][k][l] = nv.y[n];
      X[2][k][l] = nv.z[n];
      V[0][k][l] = nv.vx[n];
      V[1][k][l] = nv.vy[n];
      V[2][k][l] = nv.vz[n];
    }
  // Edge matrix E_ij = x_i(node j+1) - x_i(node 0); F = E E0^-1; grad N_j = rows of E^-1.
  alignas(64) double E[9][L], Ei[9][L], det[L];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < L; ++l) E[3 * i + j][l] = X[i][j + 1][l] - X[i][0][l];
  invert3(E, Ei, det);
  alignas(64) double vol[L];
  for (int l = 0; l < L; ++l) vol[l] = det[l] / 6.0;
  for (int l = 0; l < count; ++l)
    if (!(vol[l] > 0)) {
      res.bad_lane = l;
      res.bad_value = vol[l];
      return res;
    }
  alignas(64) double Bm[3][4][L];
  for (int i = 0; i < 3; ++i)
    for (int l = 0; l < L; ++l) {
      double s = 0;
      for (int j = 0; j < 3; ++j) {
        Bm[i][j + 1][l] = Ei[3 * j + i][l];
        s += Ei[3 * j + i][l];
      }
      Bm[i][0][l] = -s;
    }
  alignas(64) double F[9][L], D[6][L], vmid[L];
  const double* ref = &blk.ref[at(b, 9, 0)];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int l = 0; l < L; ++l)
        F[3 * i + j][l] = E[3 * i][l] * ref[j * L + l] + E[3 * i + 1][l] * ref[(3 + j) * L + l] +
                          E[3 * i + 2][l] * ref[(6 + j) * L + l];
  for (int l = 0; l < L; ++l) {
    double Lv[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += V[i][k][l] * Bm[j][k][l];
        Lv[3 * i + j] = s;
      }
    vmid[l] = to_midstep(Lv, 0.5 * step.dt) * vol[l];
    D[0][l] = Lv[0];
    D[1][l] = Lv[4];
    D[2][l] = Lv[8];
    D[3][l] = 0.5 * (Lv[1] + Lv[3]);
    D[4][l] = 0.5 * (Lv[5] + Lv[7]);
    D[5][l] = 0.5 * (Lv[6] + Lv[2]);
  }
  const int nh = m.history_count();
  double* sig = &st.sigma[at(b, 6, 0)];
  alignas(64) double sold[6][L], c2[L];
  for (int c = 0; c < 6; ++c)
    for (int l = 0; l < L; ++l) sold[c][l] = sig[c * L + l];
  mat::SolidBatch mb;
  mb.n = L;
  mb.dt = step.dt;
  mb.time = step.time;
  mb.F = &F[0][0];
  mb.D = &D[0][0];
  mb.Q = blk.axes.empty() ? nullptr : &blk.axes[at(b, 9, 0)];
  mb.hist = nh ? &st.hist[at(b, nh, 0)] : nullptr;
  mb.sigma = sig;
  mb.c2 = c2;
  m.solid_stress(mb);
  const double rho0 = m.density();
  const double* v0 = &blk.vol0[b * L];
  alignas(64) double trD[L], len[L];
  double* out = cf + at(b, 4 * 3, 0);
  double* ei = &st.eint[b * L];
  for (int l = 0; l < L; ++l) {
    trD[l] = D[0][l] + D[1][l] + D[2][l];
    const double rho = rho0 * v0[l] / vol[l];
    // Characteristic length: the smallest altitude, 3V / largest face area.
    double amax = 0;
    static constexpr int faces[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    for (const auto& f : faces) {
      const double ax = X[0][f[1]][l] - X[0][f[0]][l], ay = X[1][f[1]][l] - X[1][f[0]][l],
                   az = X[2][f[1]][l] - X[2][f[0]][l];
      const double bx = X[0][f[2]][l] - X[0][f[0]][l], by = X[1][f[2]][l] - X[1][f[0]][l],
                   bz = X[2][f[2]][l] - X[2][f[0]][l];
      const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
      amax = std::max(amax, 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz));
    }
    len[l] = 3.0 * vol[l] / amax;
    const double h = len[l];
    const double c = std::sqrt(std::max(c2[l], 0.0));
    const double q = trD[l] < 0 ? rho * h * (blk.q1 * h * trD[l] * trD[l] - blk.q2 * c * trD[l]) : 0.0;
    double w = 0;
    for (int c6 = 0; c6 < 3; ++c6) w += (0.5 * (sold[c6][l] + sig[c6 * L + l]) - q) * D[c6][l];
    for (int c6 = 3; c6 < 6; ++c6) w += (sold[c6][l] + sig[c6 * L + l]) * D[c6][l];
    const double de = w * vmid[l] * step.dt;
    const double sxx = sig[l] - q, syy = sig[L + l] - q, szz = sig[2 * L + l] - q;
    const double sxy = sig[3 * L + l], syz = sig[4 * L + l], szx = sig[5 * L + l];
    for (int k = 0; k < 4; ++k) {
      const double bx = Bm[0][k][l], by = Bm[1][k][l], bz = Bm[2][k][l];
      const bool real = l < count;
      out[(k * 3 + 0) * L + l] = real ? vol[l] * (sxx * bx + sxy * by + szx * bz) : 0.0;
      out[(k * 3 + 1) * L + l] = real ? vol[l] * (sxy * bx + syy * by + syz * bz) : 0.0;
      out[(k * 3 + 2) * L + l] = real ? vol[l] * (szx * bx + syz * by + szz * bz) : 0.0;
    }
    if (l < count) {
      if (!std::isfinite(de)) {
        res.bad_lane = l;
        res.bad_value = std::nan("");
        return res;
      }
      ei[l] += de;
      res.d_internal += de;
    }
  }
  scaled_stable_step(blk, st, b, step, len, c2, trD, rho0, count, res);
  return res;
}

}  // namespace

BatchResult solid_batch(const SolidBlock& blk, SolidBlockState& st, std::size_t batch, const NodeView& nv,
                        double* corner_f, const StepInfo& step) {
  double* cf = corner_f + blk.corner_offset;
  switch (blk.form) {
    case SolidBlock::Form::Hex1: return hex1(blk, st, batch, nv, cf, step);
    case SolidBlock::Form::Hex2: return hex2(blk, st, batch, nv, cf, step);
    case SolidBlock::Form::Tet1: return tet1(blk, st, batch, nv, cf, step);
  }
  return {};
}

void init_solid_state(const SolidBlock& blk, SolidBlockState& st) {
  const std::size_t n = blk.batches * L;
  const int P = blk.points();
  const int nh = blk.material->history_count();
  st.sigma.assign(n * P * 6, 0.0);
  st.hist.assign(n * P * static_cast<std::size_t>(nh), 0.0);
  if (nh)
    for (std::size_t b = 0; b < blk.batches * P; ++b) blk.material->init_history(L, &st.hist[b * nh * L]);
  st.hg.assign(n * static_cast<std::size_t>(blk.hourglass_components()), 0.0);
  st.added_mass.assign(n, 0.0);
  st.since_compression.assign(n, kCompressionHold);
  st.eint.assign(n, 0.0);
  st.ehg.assign(n, 0.0);
  st.hg_stored.assign(n, 0.0);
  const double c20 = blk.material->longitudinal_modulus() / blk.material->density();
  st.c2_0.assign(n, c20);
}

}  // namespace valsalva::solver
