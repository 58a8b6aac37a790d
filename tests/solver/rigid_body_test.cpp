// Rigid bodies (*MAT_RIGID parts) against closed forms: a free tumbling block conserves momentum,
// angular momentum and kinetic energy and keeps its shape; free fall under gravity; a couple spins
// a box up at M / I (I from the lumped nodal masses, and the continuum m (a^2 + b^2) / 12 as the
// mesh is refined); CON1/CON2 (CMO = 1 and -1); an elastic bar pulled through a rigid end block by
// *BOUNDARY_PRESCRIBED_MOTION_RIGID (stress and energy balance); a deformable block bouncing off a
// free rigid plate by contact; the refusals; a rigid shell plate carrying an elastic strip.
#include <algorithm>

#include "solver_util.hpp"

namespace {

using valsalva::solver::ModelError;

const double kRho = 7800, kE = 2.1e11, kNu = 0.3;  // SI: kg/m^3, Pa

std::string rigid_mat(int mid, double cmo = 0, double con1 = 0, double con2 = 0) {
  return fmt::format("*MAT_RIGID\n{:10d}{:10.4g}{:10.4g}{:10.4g}\n{:10.4g}{:10.4g}{:10.6g}\n", mid, kRho, kE, kNu, cmo,
                     con1, con2);
}
std::string part(int pid, int sec, int mid) {
  return fmt::format("*PART\npart {}\n{:10d}{:10d}{:10d}\n", pid, pid, sec, mid);
}
std::string solid_section(int sec) { return fmt::format("*SECTION_SOLID\n{:10d}{:10d}\n", sec, 1); }

/// A box of hexes with the part of each element from `pid(i, j, k)`, shifted by (x0, y0, z0).
std::string box_mesh(const st::Grid& g, const std::function<int(int, int, int)>& pid, double x0 = 0, double y0 = 0,
                     double z0 = 0, int nid0 = 0, int eid0 = 1) {
  return st::hex_mesh_parts(
      g, pid,
      [=](int, int, int, double& x, double& y, double& z) {
        x += x0;
        y += y0;
        z += z0;
      },
      nid0, eid0);
}

/// Lumped mass of a node of a regular grid of one-point hexes: rho V_e / 8 per adjacent element.
double grid_node_mass(const st::Grid& g, int i, int j, int k) {
  const double ve = g.lx / g.nx * g.ly / g.ny * g.lz / g.nz;
  auto adj = [](int q, int n) { return (q == 0 || q == n) ? 1 : 2; };
  return kRho * ve / 8 * adj(i, g.nx) * adj(j, g.ny) * adj(k, g.nz);
}

struct Moments {
  double m = 0, p[3] = {0, 0, 0}, L[3] = {0, 0, 0}, cm[3] = {0, 0, 0};
};
/// Mass, momentum, CM and angular momentum about the CM of the nodes, at the mid-step positions
/// x^{n+1/2} = x^{n+1} - dt/2 v^{n+1/2} that go with the half-step velocities.
Moments moments(const st::Run& r, bool mid_step = true) {
  const auto& s = r.s();
  const double h = mid_step ? 0.5 * s.dt_prev : 0.0;
  Moments mo;
  const std::size_t n = r.model->node_count();
  std::vector<std::array<double, 3>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = {s.x[i] - h * s.vx[i], s.y[i] - h * s.vy[i], s.z[i] - h * s.vz[i]};
    const double m = r.model->mass[i];
    mo.m += m;
    mo.p[0] += m * s.vx[i];
    mo.p[1] += m * s.vy[i];
    mo.p[2] += m * s.vz[i];
    for (int c = 0; c < 3; ++c) mo.cm[c] += m * x[i][c];
  }
  for (double& c : mo.cm) c /= mo.m;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = r.model->mass[i];
    const double d[3] = {x[i][0] - mo.cm[0], x[i][1] - mo.cm[1], x[i][2] - mo.cm[2]};
    mo.L[0] += m * (d[1] * s.vz[i] - d[2] * s.vy[i]);
    mo.L[1] += m * (d[2] * s.vx[i] - d[0] * s.vz[i]);
    mo.L[2] += m * (d[0] * s.vy[i] - d[1] * s.vx[i]);
  }
  return mo;
}

double norm3(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace

// 1. A free 0.4 x 0.2 x 0.1 block thrown with v = (1, 0.5, -0.2) and spin 20 rad/s about (1, 1, 1)
// (not a principal axis: it tumbles). Momentum, angular momentum and kinetic energy stay at their
// initial values to 1e-6 (the scheme conserves L exactly; the measures from half-step nodal
// velocities differ from the body's by (w dt)^2 ~ 1e-7), distances between nodes to 1e-12 m.
TEST(RigidBody, FreeTumblingBlockConservesMomentaAndShape) {
  const st::Grid g{4, 2, 1, 0.4, 0.2, 0.1};
  const double T = 0.1;
  const std::string deck =
      st::header(T) + rigid_mat(1) + solid_section(1) + part(1, 1, 1) + box_mesh(g, [](int, int, int) { return 1; }) +
      "*INITIAL_VELOCITY_GENERATION\n         1         2      20.0       1.0       0.5      -0.2\n"
      "       0.2       0.1      0.05       1.0       1.0       1.0\n*END\n";
  st::Run r(deck);
  ASSERT_EQ(r.model->rigid_bodies.size(), 1u);
  EXPECT_EQ(r.model->rigid_bodies[0].nodes.size(), r.model->node_count());
  const Moments m0 = moments(r, false);
  const double ke0 = r.s().energy.kinetic;
  const double w0 = 20 / std::sqrt(3.0);
  const double ke_expected = 0.5 * m0.m * (1 + 0.25 + 0.04) + 0.5 * (m0.L[0] + m0.L[1] + m0.L[2]) * w0;
  EXPECT_NEAR(ke0, ke_expected, 1e-9 * ke0) << "initial rigid KE = m v^2/2 + w.L/2";
  const auto& s = r.s();
  const std::size_t n = r.model->node_count();
  auto dist = [&](std::size_t a, std::size_t b, bool ref) {
    const double dx = ref ? r.model->x0[a] - r.model->x0[b] : s.x[a] - s.x[b];
    const double dy = ref ? r.model->y0[a] - r.model->y0[b] : s.y[a] - s.y[b];
    const double dz = ref ? r.model->z0[a] - r.model->z0[b] : s.z[a] - s.z[b];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  double worst_p = 0, worst_L = 0, worst_ke = 0, worst_d = 0;
  r.until(T, [&] {
    if (s.cycle % 50) return;
    const Moments mo = moments(r);
    double dp[3], dL[3];
    for (int c = 0; c < 3; ++c) {
      dp[c] = mo.p[c] - m0.p[c];
      dL[c] = mo.L[c] - m0.L[c];
    }
    worst_p = std::max(worst_p, norm3(dp) / norm3(m0.p));
    worst_L = std::max(worst_L, norm3(dL) / norm3(m0.L));
    worst_ke = std::max(worst_ke, std::fabs(s.energy.kinetic - ke0) / ke0);
    for (std::size_t a = 0; a < n; a += 7)
      for (std::size_t b = a + 1; b < n; ++b)
        worst_d = std::max(worst_d, std::fabs(dist(a, b, false) - dist(a, b, true)));
  });
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_L, 1e-6);
  EXPECT_LT(worst_ke, 1e-6);
  EXPECT_LT(worst_d, 1e-12);
  EXPECT_NEAR(s.energy.internal, 0.0, 0.0);
  // The CM moves with the initial velocity (no force).
  EXPECT_NEAR(r.s().rigid[0].x[0], 0.2 + 1.0 * s.time, 1e-12);
  EXPECT_NEAR(r.s().rigid[0].x[2], 0.05 - 0.2 * s.time, 1e-12);
  // It did tumble: the angular velocity turned away from its initial direction.
  const auto& w = r.s().rigid[0].w;
  const double cosang = (w[0] + w[1] + w[2]) / std::sqrt(3.0) / std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  EXPECT_LT(cosang, 0.999);
  std::printf(
      "free block: %lld cycles, dt %.4g, |dp|/p %.3g, |dL|/L %.3g, dKE/KE %.3g, shape %.3g m, cos(w, w0) %.6f\n",
      s.cycle, s.dt, worst_p, worst_L, worst_ke, worst_d, cosang);
}

// 2. Free fall: z_cm = z0 - g t^2 / 2. Central differences integrate a constant acceleration
// exactly (also with a varying step), so to 1e-9 of the drop (round-off only).
TEST(RigidBody, FreeFallUnderGravity) {
  const st::Grid g{2, 2, 2, 0.2, 0.2, 0.2};
  const double T = 0.05, grav = 9.81;
  const std::string deck = st::header(T) + rigid_mat(1) + solid_section(1) + part(1, 1, 1) +
                           box_mesh(g, [](int, int, int) { return 1; }) + "*LOAD_BODY_Z\n         1\n" +
                           st::curve(1, {{0, grav}, {1, grav}}) + "*END\n";
  st::Run r(deck);
  r.until(T);
  const double t = r.s().time, drop = 0.5 * grav * t * t;
  EXPECT_NEAR(r.s().rigid[0].x[2], 0.1 - drop, 1e-9 * drop);
  const auto top = r.node(g.id(2, 2, 2));
  EXPECT_NEAR(r.s().z[top], 0.2 - drop, 1e-9 * drop);
  EXPECT_NEAR(r.s().x[top], 0.2, 1e-15);
  // Energies: gravity's work is M g (drop at t) exactly; the kinetic energy is that of the
  // half-step velocity g (t - dt/2), as for every node of the central-difference scheme.
  const double M = r.model->rigid_bodies[0].mass, th = t - 0.5 * r.s().dt_prev;
  EXPECT_NEAR(r.s().energy.external, M * grav * drop, 1e-9 * M * grav * drop);
  EXPECT_NEAR(r.s().energy.kinetic, 0.5 * M * grav * grav * th * th, 1e-9 * M * grav * drop);
  std::printf("free fall: t %.6g, z_cm %.12g, expected %.12g\n", t, r.s().rigid[0].x[2], 0.1 - drop);
}

// 3. A couple F a about z on an a x b x c box: w_z = (M / I_zz) t. I_zz from the lumped masses,
// computed here from the grid (rho V_e / 8 per adjacent element), to 1e-6; the lumped inertia
// against the continuum m (a^2 + b^2) / 12: the trapezoid rule's sum of x^2 is (1 + 2 / n^2) times
// the integral, so the gap is exactly 2 / n^2 (n x n elements in the plane) and shrinks with refinement.
TEST(RigidBody, CoupleSpinsUpAtMomentOverInertia) {
  const double a = 0.4, b = 0.2, c = 0.1, F = 10;
  double last_gap = 1;
  for (int n : {2, 4, 8}) {
    SCOPED_TRACE(n);
    const st::Grid g{n, n, 2, a, b, c};
    double m = 0, Izz = 0;
    for (int k = 0; k <= g.nz; ++k)
      for (int j = 0; j <= g.ny; ++j)
        for (int i = 0; i <= g.nx; ++i) {
          const double mi = grid_node_mass(g, i, j, k);
          const double x = a * i / n - a / 2, y = b * j / n - b / 2;
          m += mi;
          Izz += mi * (x * x + y * y);
        }
    const double T = 2e-3;
    const int A = g.id(n, n / 2, 1), B = g.id(0, n / 2, 1);
    const std::string deck = st::header(T) + rigid_mat(1) + solid_section(1) + part(1, 1, 1) +
                             box_mesh(g, [](int, int, int) { return 1; }) +
                             fmt::format("*LOAD_NODE_POINT\n{:10d}{:10d}{:10d}{:10.4g}\n{:10d}{:10d}{:10d}{:10.4g}\n",
                                         A, 2, 1, F, B, 2, 1, -F) +
                             st::curve(1, {{0, 1}, {1, 1}}) + "*END\n";
    st::Run r(deck);
    const auto& body = r.model->rigid_bodies[0];
    EXPECT_NEAR(body.mass, m, 1e-12 * m);
    EXPECT_NEAR(body.inertia0[8], Izz, 1e-9 * Izz);
    r.until(T);
    const double th = r.s().time - 0.5 * r.s().dt_prev;  // the half-step time of the velocities
    const double alpha = F * a / Izz, w = r.s().rigid[0].w[2];
    EXPECT_NEAR(w, alpha * th, 1e-6 * alpha * th);
    EXPECT_NEAR(r.s().vy[r.node(A)], w * a / 2, 1e-6 * w * a / 2);  // the nodes follow the spin
    EXPECT_NEAR(r.s().rigid[0].w[0], 0, 1e-9 * w);
    const double cont = m * (a * a + b * b) / 12, gap = Izz / cont - 1;
    EXPECT_NEAR(gap, 2.0 / (n * n), 1e-9);  // exact for the trapezoid sums of x^2 and y^2
    EXPECT_LT(gap, last_gap);
    last_gap = gap;
    std::printf("couple n=%d: w %.9g, M/I t %.9g (rel %.2g), I_lumped/I_continuum - 1 = %.4g\n", n, w, alpha * th,
                w / (alpha * th) - 1, gap);
  }
}

// 4. Constraints: CMO = 1 with CON1 = CON2 = 7 holds the body under gravity and an off-centre force;
// CON1 = 3 (z) under gravity in z keeps z while the initial x velocity carries on; CMO = -1 with
// CON2 = 001000 (z translation) does the same.
TEST(RigidBody, Con1Con2Constraints) {
  const st::Grid g{2, 2, 2, 0.2, 0.2, 0.2};
  const double T = 0.02, grav = 9.81;
  const std::string gravity = "*LOAD_BODY_Z\n         1\n" + st::curve(1, {{0, grav}, {1, grav}});
  {
    const std::string deck = st::header(T) + rigid_mat(1, 1, 7, 7) + solid_section(1) + part(1, 1, 1) +
                             box_mesh(g, [](int, int, int) { return 1; }) + gravity +
                             fmt::format("*LOAD_NODE_POINT\n{:10d}{:10d}{:10d}{:10.4g}\n", g.id(2, 0, 2), 1, 1, 1e3) +
                             "*END\n";
    st::Run r(deck);
    r.until(T);
    double worst = 0;
    for (std::size_t i = 0; i < r.model->node_count(); ++i)
      worst = std::max({worst, std::fabs(r.s().x[i] - r.model->x0[i]), std::fabs(r.s().y[i] - r.model->y0[i]),
                        std::fabs(r.s().z[i] - r.model->z0[i]), std::fabs(r.s().vx[i]), std::fabs(r.s().vz[i])});
    EXPECT_EQ(worst, 0.0);
    EXPECT_EQ(r.s().energy.kinetic, 0.0);
  }
  for (const std::string& mat : {rigid_mat(1, 1, 3, 0), rigid_mat(1, -1, 0, 1000)}) {
    SCOPED_TRACE(mat);
    const std::string deck = st::header(T) + mat + solid_section(1) + part(1, 1, 1) +
                             box_mesh(g, [](int, int, int) { return 1; }) + gravity +
                             "*INITIAL_VELOCITY_GENERATION\n         1         2       0.0       2.0\n\n*END\n";
    st::Run r(deck);
    r.until(T);
    const auto n = r.node(g.id(2, 2, 2));
    EXPECT_EQ(r.s().z[n], 0.2);
    EXPECT_EQ(r.s().vz[n], 0.0);
    EXPECT_NEAR(r.s().vx[n], 2.0, 1e-12);
    EXPECT_NEAR(r.s().x[n], 0.2 + 2.0 * r.s().time, 1e-12);
  }
}

// 5. An elastic bar (1 m, 10 one-point hexes, nu = 0) fixed at x = 0 and ending in a rigid block that
// shares its end nodes, pulled by *BOUNDARY_PRESCRIBED_MOTION_RIGID with v(t) = v0 (1 - cos(pi t/T))/2:
// at t = T the acceleration is 0 and the bar (50 wave transits later) is quasi-static, so its stress
// is St. Venant-Kirchhoff's uniaxial sigma = E lambda (lambda^2 - 1) / 2 (= E eps (1 + 1.5 eps)) to
// 1e-4 (what is left of the transients), and the work of the prescribed motion is internal + kinetic
// energy to 1e-3 (the trapezoid of the constraint force; 1.3e-5 measured).
TEST(RigidBody, BarPulledByPrescribedRigidMotion) {
  const double L = 1.0, E = 2e11, T = 1e-2, eps = 1e-3, v0 = 2 * L * eps / T;
  const st::Grid g{11, 1, 1, 1.1, 0.1, 0.1};
  std::vector<std::pair<double, double>> vel;
  for (int q = 0; q <= 200; ++q) vel.push_back({T * q / 200, v0 * 0.5 * (1 - std::cos(M_PI * q / 200))});
  vel.push_back({10 * T, v0});
  std::vector<int> fixed;
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j) fixed.push_back(g.id(0, j, k));
  const std::string deck =
      st::header(T) + st::elastic(1, kRho, E, 0.0) + rigid_mat(2, 1, 5, 7) + solid_section(1) + part(1, 1, 1) +
      part(2, 1, 2) + box_mesh(g, [](int i, int, int) { return i == 10 ? 2 : 1; }) + st::node_set(1, fixed) +
      "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n" +
      "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         2         1         0         7\n" + st::curve(7, vel) + "*END\n";
  st::Run r(deck);
  ASSERT_EQ(r.model->rigid_bodies.size(), 1u);
  EXPECT_EQ(r.model->rigid_bodies[0].nodes.size(), 8u);  // the shared face and the far face
  double t_prev = 0, t_now = 0;
  r.until(T, [&] {
    t_prev = t_now;
    t_now = r.s().time;
  });
  const auto& s = r.s();
  const double u = s.rigid[0].x[0] - r.model->rigid_bodies[0].cm0[0];
  const double lam = 1 + u / L, expected = E * lam * (lam * lam - 1) / 2;
  const double sxx = s.solids[0].sigma[0 * valsalva::solver::kLanes + 5];  // xx of element 6 (lane 5)
  EXPECT_NEAR(u, L * eps, 0.01 * L * eps);
  EXPECT_NEAR(sxx, expected, 1e-4 * expected);
  const double balance = (s.energy.internal + s.energy.kinetic + s.energy.hourglass) / s.energy.external;
  EXPECT_NEAR(balance, 1.0, 1e-3);
  // The body's velocity is the half-step one: the curve's at the middle of the last step, which
  // may still lie on the ramp just before T.
  EXPECT_NEAR(s.rigid[0].v[0], r.deck.curve(7)->eval(0.5 * (t_prev + t_now)), 1e-9 * v0);
  EXPECT_EQ(s.rigid[0].v[1], 0.0);
  std::printf(
      "bar: u %.6g (eps %.6g), sigma_xx %.6g, expected %.6g (rel %.3g), E eps %.6g; "
      "W_ext %.6g, IE %.6g, KE %.6g, balance %.6f\n",
      u, u / L, sxx, expected, sxx / expected - 1, E * u / L, s.energy.external, s.energy.internal, s.energy.kinetic,
      balance);
}

// 6. A deformable block (2 x 2 x 2 hexes of 10 mm) at 1 m/s onto a free rigid plate (4 x 4 x 1 hexes,
// the same density) by *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE: the contact forces are equal and
// opposite, so the momentum of the two is conserved to round-off (1e-9); the block's nodes never
// sink into the plate by more than 5 % of an element; the block rebounds from the plate, which
// takes the momentum the block loses, nearly as in an elastic collision.
TEST(RigidBody, BlockBouncesOffFreeRigidPlateByContact) {
  const double h = 0.01, v0 = 1.0, gap = 1e-3, T = 3e-3;
  const st::Grid gp{4, 4, 1, 4 * h, 4 * h, h}, gb{2, 2, 2, 2 * h, 2 * h, 2 * h};
  const std::string deck =
      st::header(T) + rigid_mat(1) + st::elastic(2, kRho, 1e9, 0.3) + solid_section(1) + part(1, 1, 1) + part(2, 1, 2) +
      box_mesh(gp, [](int, int, int) { return 1; }) +
      box_mesh(
          gb, [](int, int, int) { return 2; }, h, h, h + gap, 1000, 1000) +
      "*INITIAL_VELOCITY_GENERATION\n         2         2       0.0       0.0       0.0" +
      fmt::format("{:10.4g}", -v0) +
      "\n\n*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n         2         1         3         3\n\n\n*END\n";
  st::Run r(deck);
  const auto& s = r.s();
  const Moments m0 = moments(r, false);
  const int top = static_cast<int>(r.node(gp.id(2, 2, 1)));
  double worst_p = 0, max_pen = 0;
  r.until(T, [&] {
    const Moments mo = moments(r);
    worst_p = std::max(worst_p, std::fabs(mo.p[2] - m0.p[2]) / std::fabs(m0.p[2]));
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) max_pen = std::max(max_pen, s.z[top] - s.z[r.node(1000 + gb.id(i, j, 0))]);
  });
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(max_pen, 0.05 * h);
  double pb = 0, mb = 0;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 2; ++i) {
        const auto n = r.node(1000 + gb.id(i, j, k));
        pb += r.model->mass[n] * s.vz[n];
        mb += r.model->mass[n];
      }
  const double vb = pb / mb, vp = s.rigid[0].v[2];
  EXPECT_GT(vb, vp) << "the block moves away from the plate after the impact";
  EXPECT_LT(vp, 0.0);
  EXPECT_NEAR(r.model->rigid_bodies[0].mass * vp + pb, m0.p[2], 1e-9 * std::fabs(m0.p[2]));
  // Nearly the elastic exchange of a block on a plate twice its mass: v_plate = -2/3 v0 (2 %; some
  // energy stays in the block's vibration), energy conserved to 2 %.
  EXPECT_NEAR(vp, -2.0 / 3 * v0, 0.02 * v0);
  const double e0 = 0.5 * mb * v0 * v0;
  EXPECT_NEAR((s.energy.kinetic + s.energy.internal + s.energy.hourglass + s.energy.contact) / e0, 1.0, 0.02);
  std::printf("contact: block v %.6g, plate v %.6g, |dp|/p %.3g, max penetration %.4g h, (KE+IE+contact)/KE0 %.6f\n",
              vb, vp, worst_p, max_pen / h, (s.energy.kinetic + s.energy.internal + s.energy.contact) / e0);
}

// 7. Refusals, with the deck location and the field.
TEST(RigidBody, Refusals) {
  const st::Grid g{1, 1, 1, 0.1, 0.1, 0.1};
  const std::string mesh = box_mesh(g, [](int, int, int) { return 1; });
  auto error_of = [&](const std::string& deck) -> std::string {
    try {
      st::Run r(deck);
    } catch (const ModelError& e) {
      return e.what();
    }
    return "";
  };
  // CMO = -1 with a local coordinate system in CON1.
  std::string e =
      error_of(st::header(1e-3) + rigid_mat(1, -1, 5, 100000) + solid_section(1) + part(1, 1, 1) + mesh + "*END\n");
  EXPECT_NE(e.find("solver_test.k:"), std::string::npos) << e;
  EXPECT_NE(e.find("field CON1 = 5"), std::string::npos) << e;
  // |CMO| = 2, a bad constraint code.
  e = error_of(st::header(1e-3) + rigid_mat(1, 2, 0, 0) + solid_section(1) + part(1, 1, 1) + mesh + "*END\n");
  EXPECT_NE(e.find("field CMO = 2"), std::string::npos) << e;
  e = error_of(st::header(1e-3) + rigid_mat(1, 1, 8, 0) + solid_section(1) + part(1, 1, 1) + mesh + "*END\n");
  EXPECT_NE(e.find("field CON1 = 8"), std::string::npos) << e;
  // Prescribed rigid motion of a deformable part.
  e = error_of(st::header(1e-3) + st::elastic(1, kRho, kE, kNu) + solid_section(1) + part(1, 1, 1) + mesh +
               "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         1         1         0         7\n" +
               st::curve(7, {{0, 1}, {1, 1}}) + "*END\n");
  EXPECT_NE(e.find("solver_test.k:"), std::string::npos) << e;
  EXPECT_NE(e.find("part 1 is not rigid"), std::string::npos) << e;
  // A prescribed DOF the material already constrains.
  e = error_of(st::header(1e-3) + rigid_mat(1, 1, 7, 0) + solid_section(1) + part(1, 1, 1) + mesh +
               "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         1         1         0         7\n" +
               st::curve(7, {{0, 1}, {1, 1}}) + "*END\n");
  EXPECT_NE(e.find("already constrained"), std::string::npos) << e;
  // An SPC on a rigid body's node.
  e = error_of(st::header(1e-3) + rigid_mat(1) + solid_section(1) + part(1, 1, 1) + mesh +
               "*BOUNDARY_SPC_NODE\n         1         0         1\n*END\n");
  EXPECT_NE(e.find("belongs to rigid part 1"), std::string::npos) << e;
}

// 8. Shells: a rigid plate of shells with an elastic shell strip along one edge, all spinning at
// 50 rad/s about the normal through the centre (the strip only feels its centrifugal load): the
// rigid nodes' rotations are the body's spin, the plate keeps its shape (1e-12 m) and the energy
// (kinetic + internal) stays at its initial value to 1e-6.
TEST(RigidBody, ShellPlateSpinsWithItsNodes) {
  const st::Grid g{4, 2, 0, 0.04, 0.02, 0};
  const double w0 = 50, T = 2e-3;
  std::string mesh = st::shell_mesh(g);
  // Elements 1-4 (j = 0) stay elastic, 5-8 become the rigid part 2.
  std::string shells;
  int e = 1;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i, ++e)
      shells += fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", e, j == 0 ? 1 : 2, g.id(i, j, 0), g.id(i + 1, j, 0),
                            g.id(i + 1, j + 1, 0), g.id(i, j + 1, 0));
  mesh = mesh.substr(0, mesh.find("*ELEMENT_SHELL")) + "*ELEMENT_SHELL\n" + shells;
  const std::string deck =
      st::header(T) + st::elastic(1, kRho, kE, kNu) + rigid_mat(2) +
      "*SECTION_SHELL\n         1         2       1.0         2\n     0.002     0.002     0.002     0.002\n" +
      part(1, 1, 1) + part(2, 1, 2) + mesh +
      fmt::format(
          "*INITIAL_VELOCITY_GENERATION\n         0         2{:10.4g}\n      0.02      0.01       0.0       "
          "0.0       0.0       1.0\n",
          w0) +
      "*END\n";
  st::Run r(deck);
  ASSERT_EQ(r.model->rigid_bodies.size(), 1u);
  EXPECT_EQ(r.model->rigid_bodies[0].nodes.size(), 10u);  // rows j = 1 and 2
  const double ke0 = r.s().energy.kinetic;
  const auto a = r.node(g.id(0, 2, 0)), b = r.node(g.id(4, 1, 0));
  auto d = [&](bool ref) {
    const double dx = ref ? r.model->x0[a] - r.model->x0[b] : r.s().x[a] - r.s().x[b];
    const double dy = ref ? r.model->y0[a] - r.model->y0[b] : r.s().y[a] - r.s().y[b];
    return std::sqrt(dx * dx + dy * dy);
  };
  r.until(T);
  EXPECT_EQ(r.s().wz[a], r.s().rigid[0].w[2]);
  EXPECT_EQ(r.s().wz[b], r.s().rigid[0].w[2]);
  EXPECT_NEAR(d(false), d(true), 1e-12);
  EXPECT_NEAR(r.s().energy.kinetic + r.s().energy.internal + r.s().energy.hourglass, ke0, 1e-6 * ke0);
  std::printf("shell plate: w %.9g (w0 %g), KE %.9g (KE0 %.9g), IE %.3g\n", r.s().rigid[0].w[2], w0,
              r.s().energy.kinetic, ke0, r.s().energy.internal);
}

// 9. *BOUNDARY_PRESCRIBED_MOTION_RIGID on rotations and displacements: a free box spun up at once to
// w = 10 rad/s about z (DOF 7, VAD 0; z is a principal axis, so no moment is needed after the
// start) while its CM follows y(t) = y0 + 0.01 t / T (DOF 2, VAD 2). The nodes sit on the rotation by
// w t about the CM (1e-12 m), the CM on the displacement curve (1e-12 m), and the work of the
// prescribed motion is the kinetic energy I w^2 / 2 + m vy^2 / 2 (1e-6; the impulse at the start
// is counted at the mean of the velocities before and after it).
TEST(RigidBody, PrescribedRotationAndDisplacement) {
  const st::Grid g{4, 2, 1, 0.4, 0.2, 0.1};
  const double w0 = 10, T = 0.02, dy = 0.01;
  const std::string deck = st::header(T) + rigid_mat(1) + solid_section(1) + part(1, 1, 1) +
                           box_mesh(g, [](int, int, int) { return 1; }) +
                           "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         1         7         0         7\n"
                           "         1         2         2         8\n" +
                           st::curve(7, {{0, w0}, {1, w0}}) + st::curve(8, {{0, 0}, {T, dy}, {1, dy / T}}) + "*END\n";
  st::Run r(deck);
  r.until(T);
  const auto& s = r.s();
  const auto& body = r.model->rigid_bodies[0];
  const double t = s.time, th = w0 * t;
  EXPECT_NEAR(s.rigid[0].x[1], 0.1 + dy * t / T, 1e-12);
  EXPECT_NEAR(s.rigid[0].x[0], 0.2, 1e-12);
  double worst = 0;
  for (std::size_t j = 0; j < body.nodes.size(); ++j) {
    const auto i = body.nodes[j];
    const double* r0 = body.r0[j].data();
    const double xe = s.rigid[0].x[0] + std::cos(th) * r0[0] - std::sin(th) * r0[1];
    const double ye = s.rigid[0].x[1] + std::sin(th) * r0[0] + std::cos(th) * r0[1];
    worst = std::max({worst, std::fabs(s.x[i] - xe), std::fabs(s.y[i] - ye), std::fabs(s.z[i] - r.model->z0[i])});
  }
  EXPECT_LT(worst, 1e-12);
  const double ke = 0.5 * body.inertia0[8] * w0 * w0 + 0.5 * body.mass * (dy / T) * (dy / T);
  EXPECT_NEAR(s.energy.external, ke, 1e-6 * ke);
  EXPECT_NEAR(s.energy.kinetic, ke, 1e-6 * ke);
  std::printf("prescribed: angle %.9g rad, worst node %.3g m, W_ext %.9g, KE %.9g, I w^2/2 + m v^2/2 %.9g\n", th, worst,
              s.energy.external, s.energy.kinetic, ke);
}
