// Rigid bodies: mass properties from the lumped nodal masses, and the body update of each step —
// force and moment about the CM from the nodal forces, half-step translational velocity and
// spatial angular momentum, the angular velocity from the inertia rotated to the mid-step
// orientation, constraints (CON1/CON2, prescribed motion) as impulses, and the rigid motion of the
// nodes. Serial loops in node order: the sums do not depend on the number of threads.
#include "solver/rigid_body.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "solver/model.hpp"
#include "solver/state.hpp"

namespace valsalva::solver {

namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<double, 9>;
using Quat = std::array<double, 4>;

V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

V3 mul(const M3& A, const V3& x) {
  return {A[0] * x[0] + A[1] * x[1] + A[2] * x[2], A[3] * x[0] + A[4] * x[1] + A[5] * x[2],
          A[6] * x[0] + A[7] * x[1] + A[8] * x[2]};
}

M3 rotation(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

/// q rotated by the spatial angular velocity w over dt (exponential map), renormalised.
Quat advance(const Quat& q, const V3& w, double dt) {
  const V3 th = {w[0] * dt, w[1] * dt, w[2] * dt};
  const double a = std::sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
  const double f = a > 1e-6 ? std::sin(0.5 * a) / a : 0.5 - a * a / 48;  // sin(a/2)/a
  const Quat d = {std::cos(0.5 * a), f * th[0], f * th[1], f * th[2]};
  Quat r = {
      d[0] * q[0] - d[1] * q[1] - d[2] * q[2] - d[3] * q[3], d[0] * q[1] + q[0] * d[1] + d[2] * q[3] - d[3] * q[2],
      d[0] * q[2] + q[0] * d[2] + d[3] * q[1] - d[1] * q[3], d[0] * q[3] + q[0] * d[3] + d[1] * q[2] - d[2] * q[1]};
  const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (double& c : r) c /= n;
  return r;
}

double det3(const M3& A) {
  return A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) + A[2] * (A[3] * A[7] - A[4] * A[6]);
}

M3 inverse3(const M3& A) {
  const double r = 1.0 / det3(A);
  return {(A[4] * A[8] - A[5] * A[7]) * r, (A[2] * A[7] - A[1] * A[8]) * r, (A[1] * A[5] - A[2] * A[4]) * r,
          (A[5] * A[6] - A[3] * A[8]) * r, (A[0] * A[8] - A[2] * A[6]) * r, (A[2] * A[3] - A[0] * A[5]) * r,
          (A[3] * A[7] - A[4] * A[6]) * r, (A[1] * A[6] - A[0] * A[7]) * r, (A[0] * A[4] - A[1] * A[3]) * r};
}

/// Inverse of the spatial inertia R I0 R^T = R I0^-1 R^T.
M3 spatial_inverse(const M3& I0inv, const M3& R) {
  M3 T{}, out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) T[3 * i + j] += R[3 * i + k] * I0inv[3 * k + j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) out[3 * i + j] += T[3 * i + k] * R[3 * j + k];
  return out;
}

/// Angular velocity w = Iinv (L_free + lambda) with w_c = target_c on the axes in `mask`: solves
/// the small system Iinv_CC lambda = target_C - (Iinv L_free)_C for the constraint impulses.
void constrained_spin(const M3& Iinv, const V3& L_free, std::uint8_t mask, const V3& target, V3& L, V3& w, V3& lambda) {
  L = L_free;
  lambda = {0, 0, 0};
  w = mul(Iinv, L);
  if (!mask) return;
  int C[3], k = 0;
  for (int c = 0; c < 3; ++c)
    if (mask & (1u << c)) C[k++] = c;
  double A[3][4];
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) A[i][j] = Iinv[3 * C[i] + C[j]];
    A[i][k] = target[C[i]] - w[C[i]];
  }
  // Gaussian elimination (the matrix is a principal block of an SPD matrix: no pivoting needed).
  for (int p = 0; p < k; ++p)
    for (int i = p + 1; i < k; ++i) {
      const double f = A[i][p] / A[p][p];
      for (int j = p; j <= k; ++j) A[i][j] -= f * A[p][j];
    }
  double x[3] = {0, 0, 0};
  for (int i = k - 1; i >= 0; --i) {
    double s = A[i][k];
    for (int j = i + 1; j < k; ++j) s -= A[i][j] * x[j];
    x[i] = s / A[i][i];
  }
  for (int i = 0; i < k; ++i) {
    lambda[C[i]] = x[i];
    L[C[i]] += x[i];
  }
  w = mul(Iinv, L);
  for (int i = 0; i < k; ++i) w[C[i]] = target[C[i]];  // exactly, not to round-off
}

}  // namespace

std::uint8_t rigid_constraint_bits(int code) {
  static const std::uint8_t bits[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  return code >= 0 && code <= 7 ? bits[code] : 0xff;
}

void build_rigid_bodies(Model& m) {
  constexpr int L = kLanes;
  const std::size_t nn = m.node_count();
  m.rigid_of.assign(nn, -1);
  m.rigid_bodies.clear();
  for (std::size_t p = 0; p < m.parts.size(); ++p) {
    if (!m.materials[m.parts[p].material]->rigid()) continue;
    std::set<std::int32_t> nodes;
    for (const auto& b : m.solids)
      if (b.part == static_cast<int>(p))
        for (std::size_t q = 0; q < b.count; ++q)
          for (int k = 0; k < b.nodes_per_element(); ++k)
            nodes.insert(b.conn[((q / L) * b.nodes_per_element() + k) * L + q % L]);
    for (const auto& b : m.shells)
      if (b.part == static_cast<int>(p))
        for (std::size_t q = 0; q < b.count; ++q)
          for (int k = 0; k < 4; ++k) nodes.insert(b.conn[((q / L) * 4 + k) * L + q % L]);
    if (nodes.empty()) continue;
    const int index = static_cast<int>(m.rigid_bodies.size());
    RigidBody body;
    body.part = static_cast<int>(p);
    body.nodes.assign(nodes.begin(), nodes.end());
    V3 s{0, 0, 0};
    for (std::int32_t n : body.nodes) {
      if (m.rigid_of[n] >= 0)
        throw ModelError({}, fmt::format("node {} belongs to rigid parts {} and {}; merging rigid bodies "
                                         "(*CONSTRAINED_RIGID_BODIES) is not supported",
                                         m.node_ids[n], m.parts[m.rigid_bodies[m.rigid_of[n]].part].id, m.parts[p].id));
      m.rigid_of[n] = index;
      body.mass += m.mass[n];
      s[0] += m.mass[n] * m.x0[n];
      s[1] += m.mass[n] * m.y0[n];
      s[2] += m.mass[n] * m.z0[n];
      m.inertia[n] = 0;  // the body's inertia governs the rotations of its shell nodes
    }
    for (int c = 0; c < 3; ++c) body.cm0[c] = s[c] / body.mass;
    double size2 = 0;
    for (std::int32_t n : body.nodes) {
      const V3 r = {m.x0[n] - body.cm0[0], m.y0[n] - body.cm0[1], m.z0[n] - body.cm0[2]};
      body.r0.push_back(r);
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      size2 = std::max(size2, r2);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) body.inertia0[3 * i + j] += m.mass[n] * ((i == j ? r2 : 0.0) - r[i] * r[j]);
    }
    const double scale = body.mass * size2;
    if (!(det3(body.inertia0) > 1e-12 * scale * scale * scale))
      throw ModelError(
          {}, fmt::format("rigid part {}: its inertia tensor is singular (its nodes are collinear)", m.parts[p].id));
    m.rigid_bodies.push_back(std::move(body));
  }
}

void rigid_initialize(const Model& m, State& s) {
  s.rigid.assign(m.rigid_bodies.size(), RigidBodyState{});
  for (std::size_t b = 0; b < m.rigid_bodies.size(); ++b) {
    const RigidBody& body = m.rigid_bodies[b];
    RigidBodyState& st = s.rigid[b];
    V3 P{0, 0, 0}, Lm{0, 0, 0};
    for (std::size_t j = 0; j < body.nodes.size(); ++j) {
      const std::int32_t i = body.nodes[j];
      const double mi = m.mass[i];
      const V3 v = {s.vx[i], s.vy[i], s.vz[i]};
      const V3 rv = cross(body.r0[j], v);
      for (int c = 0; c < 3; ++c) {
        P[c] += mi * v[c];
        Lm[c] += mi * rv[c];
      }
    }
    st.x = body.cm0;
    st.q = {1, 0, 0, 0};
    for (int c = 0; c < 3; ++c) st.v[c] = (body.fix_translation & (1u << c)) ? 0.0 : P[c] / body.mass;
    V3 lambda;
    constrained_spin(inverse3(body.inertia0), Lm, body.fix_rotation, {0, 0, 0}, st.L, st.w, lambda);
    for (std::size_t j = 0; j < body.nodes.size(); ++j) {
      const std::int32_t i = body.nodes[j];
      const V3 wr = cross(st.w, body.r0[j]);
      s.vx[i] = st.v[0] + wr[0];
      s.vy[i] = st.v[1] + wr[1];
      s.vz[i] = st.v[2] + wr[2];
      if (m.rotational[i]) {
        s.wx[i] = st.w[0];
        s.wy[i] = st.w[1];
        s.wz[i] = st.w[2];
      }
    }
  }
}

void rigid_update(const Model& m, State& s, double dt, double dt_avg) {
  const double t = s.time;
  double work = 0;
  for (std::size_t b = 0; b < m.rigid_bodies.size(); ++b) {
    const RigidBody& body = m.rigid_bodies[b];
    RigidBodyState& st = s.rigid[b];
    // Force and moment about the CM at x^n: everything gathered at the body's nodes.
    V3 F{0, 0, 0}, M{0, 0, 0};
    for (std::int32_t i : body.nodes) {
      const V3 f = {s.ex[i] - s.fx[i], s.ey[i] - s.fy[i], s.ez[i] - s.fz[i]};
      const V3 rf = cross({s.x[i] - st.x[0], s.y[i] - st.x[1], s.z[i] - st.x[2]}, f);
      F[0] += f[0];
      F[1] += f[1];
      F[2] += f[2];
      M[0] += rf[0] + s.emx[i] - s.mx[i];
      M[1] += rf[1] + s.emy[i] - s.my[i];
      M[2] += rf[2] + s.emz[i] - s.mz[i];
    }
    const V3 a_free = {F[0] / body.mass, F[1] / body.mass, F[2] / body.mass};
    V3 v = {st.v[0] + dt_avg * a_free[0], st.v[1] + dt_avg * a_free[1], st.v[2] + dt_avg * a_free[2]};
    const V3 L_free = {st.L[0] + dt_avg * M[0], st.L[1] + dt_avg * M[1], st.L[2] + dt_avg * M[2]};
    // Prescribed motion: translations set the CM velocity (the impulse does the work), rotations
    // join the rotational constraints.
    std::uint8_t mask = body.fix_rotation, prescribed = 0;
    double pending = 0;
    V3 target{0, 0, 0};
    for (int k : body.motions) {
      const PrescribedMotion& pm = m.rigid_motions[k];
      if (!pm.active(t, dt)) continue;
      if (pm.dof >= 5) {
        const int c = pm.dof - 5;
        target[c] = pm.angular_velocity(t, dt, dt_avg, st.w[c]);
        mask |= static_cast<std::uint8_t>(1u << c);
        prescribed |= static_cast<std::uint8_t>(1u << c);
        continue;
      }
      V3 e{0, 0, 0};
      if (pm.dof == 4)
        e = pm.direction;
      else
        e[pm.dof - 1] = 1;
      const double vcur = e[0] * v[0] + e[1] * v[1] + e[2] * v[2];
      const double vnew = pm.velocity(t, dt, dt_avg, vcur, e[0] * a_free[0] + e[1] * a_free[1] + e[2] * a_free[2],
                                      e[0] * st.x[0] + e[1] * st.x[1] + e[2] * st.x[2],
                                      e[0] * body.cm0[0] + e[1] * body.cm0[1] + e[2] * body.cm0[2]);
      for (int c = 0; c < 3; ++c) v[c] += (vnew - vcur) * e[c];
      const double vold = e[0] * st.v[0] + e[1] * st.v[1] + e[2] * st.v[2];
      const double J = body.mass * (vnew - vcur);  // the impulse of the constraint force at t^n
      work += J * 0.5 * (vold + vnew);
      pending += 0.5 * J / dt_avg * dt * vnew;
    }
    for (int c = 0; c < 3; ++c)
      if (body.fix_translation & (1u << c)) v[c] = 0;
    // Angular velocity from the angular momentum with the inertia at the mid-step orientation
    // (two fixed-point passes from the orientation at n).
    const M3 I0inv = inverse3(body.inertia0);
    V3 L, w, lambda;
    constrained_spin(spatial_inverse(I0inv, rotation(st.q)), L_free, mask, target, L, w, lambda);
    for (int it = 0; it < 2; ++it)
      constrained_spin(spatial_inverse(I0inv, rotation(advance(st.q, w, 0.5 * dt))), L_free, mask, target, L, w,
                       lambda);
    for (int c = 0; c < 3; ++c)
      if (prescribed & (1u << c)) {
        work += lambda[c] * 0.5 * (st.w[c] + w[c]);
        pending += 0.5 * lambda[c] / dt_avg * dt * w[c];
      }
    // Work of the constraint impulses J^n at the mean of the velocities before and after (exactly
    // the kinetic energy they give the body), plus the estimate 0.5 F^n dt v^{n+1/2} of the half
    // step of F^{n+1} still to come, so that the work reaches x^{n+1} like the internal energy; the
    // estimate is replaced by the real term next step.
    work += pending - st.pending_work;
    st.pending_work = pending;
    st.v = v;
    st.L = L;
    st.w = w;
    // Rigid motion to n+1; the nodes' velocities are its secant, so that x += dt v lands on it.
    st.x = {st.x[0] + dt * v[0], st.x[1] + dt * v[1], st.x[2] + dt * v[2]};
    st.q = advance(st.q, w, dt);
    const M3 R = rotation(st.q);
    for (std::size_t j = 0; j < body.nodes.size(); ++j) {
      const std::int32_t i = body.nodes[j];
      const V3 r = mul(R, body.r0[j]);
      s.vx[i] = (st.x[0] + r[0] - s.x[i]) / dt;
      s.vy[i] = (st.x[1] + r[1] - s.y[i]) / dt;
      s.vz[i] = (st.x[2] + r[2] - s.z[i]) / dt;
      if (m.rotational[i]) {
        s.wx[i] = w[0];
        s.wy[i] = w[1];
        s.wz[i] = w[2];
      }
    }
  }
  s.energy.external += work;
}

void rigid_positions(const Model& m, State& s) {
  for (std::size_t b = 0; b < m.rigid_bodies.size(); ++b) {
    const RigidBody& body = m.rigid_bodies[b];
    const RigidBodyState& st = s.rigid[b];
    const M3 R = rotation(st.q);
    for (std::size_t j = 0; j < body.nodes.size(); ++j) {
      const std::int32_t i = body.nodes[j];
      const V3 r = mul(R, body.r0[j]);
      s.x[i] = st.x[0] + r[0];
      s.y[i] = st.x[1] + r[1];
      s.z[i] = st.x[2] + r[2];
    }
  }
}

}  // namespace valsalva::solver
