// Objectivity and prescribed motion: a block and a plate rotated rigidly by 90 degrees gain no
// strain energy; a displacement curve is reproduced exactly; the stable step is thesis eq. 4-5.
#include "solver_util.hpp"

namespace {
const double kQuarter = M_PI / 2;

/// Displacement curves d(t) = R(theta(t)) X - X for a rotation about axis `ax` (0 x, 1 y, 2 z).
std::string rotate_nodes(const std::vector<std::pair<int, std::array<double, 3>>>& nodes, int ax, double T,
                         int samples, int first_curve) {
  std::string s = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n", curves;
  int cid = first_curve;
  for (const auto& [id, X] : nodes) {
    for (int c = 0; c < 3; ++c) {
      s += fmt::format("{:10d}{:10d}{:10d}{:10d}\n", id, c + 1, 2, cid);
      std::vector<std::pair<double, double>> pts;
      for (int q = 0; q <= samples; ++q) {
        const double t = T * q / samples, th = kQuarter * q / samples;
        const double cs = std::cos(th), sn = std::sin(th);
        double x[3] = {X[0], X[1], X[2]};
        const int a = (ax + 1) % 3, b = (ax + 2) % 3;
        x[a] = cs * X[a] - sn * X[b];
        x[b] = sn * X[a] + cs * X[b];
        pts.push_back({t, x[c] - X[c]});
      }
      pts.push_back({10 * T, pts.back().second});
      curves += st::curve(cid, pts);
      ++cid;
    }
  }
  return s + curves;
}
}  // namespace

TEST(Objectivity, HexBlockRotatedNinetyDegrees) {
  for (const char* sec : {"*SECTION_SOLID\n         1         1\n*HOURGLASS\n         1         6       1.0\n",
                          "*SECTION_SOLID\n         1         1\n*HOURGLASS\n         1         4       0.1\n",
                          "*SECTION_SOLID\n         1         2\n*HOURGLASS\n         1         1       0.1\n"}) {
    SCOPED_TRACE(sec);
    st::Grid g{2, 2, 2, 1, 2, 0.5};
    std::vector<std::pair<int, std::array<double, 3>>> nodes;
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 2; ++i) nodes.push_back({g.id(i, j, k), {0.5 * i, 1.0 * j, 0.25 * k}});
    const double T = 1e-3;
    std::string d = st::header(T) + st::elastic(1, 1e-9, 1000.0, 0.3) + sec +
                    "*PART\nblock\n         1         1         1         0         1\n" + st::hex_mesh(g) +
                    rotate_nodes(nodes, 0, T, 400, 100) + "*END\n";
    st::Run r(d);
    r.until(T);
    // The chords of the sampled rotation shorten edges by ~ (pi/2/400)^2 / 8 = 2e-6: strains of that
    // order are all that may remain; a non-objective update would leave strains of order 1.
    double smax = 0;
    for (double v : r.s().solids[0].sigma) smax = std::max(smax, std::fabs(v));
    EXPECT_LT(smax, 1000.0 * 1e-5);
    EXPECT_LT(std::fabs(r.s().energy.internal), 1e-6);
    EXPECT_LT(std::fabs(r.s().energy.hourglass), 1e-6);
    const auto n = r.node(g.id(2, 2, 2));
    EXPECT_NEAR(r.s().y[n], -0.5, 1e-9);  // (0.5*2, 2, 0.5) rotated about x: y' = -z
    EXPECT_NEAR(r.s().z[n], 2.0, 1e-9);
  }
}

TEST(Objectivity, ShellPlateRotatedNinetyDegrees) {
  for (int ax : {0, 2}) {
    SCOPED_TRACE(ax);
    st::Grid g{3, 2, 0, 3, 2, 0};
    std::vector<std::pair<int, std::array<double, 3>>> nodes;
    for (int j = 0; j <= 2; ++j)
      for (int i = 0; i <= 3; ++i) nodes.push_back({g.id(i, j, 0), {1.0 * i, 1.0 * j, 0.0}});
    const double T = 1e-3;
    // The rotations follow the rigid spin (DOF 5 about x, 7 about z).
    std::string spin = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
    for (const auto& [id, X] : nodes) spin += fmt::format("{:10d}{:10d}{:10d}{:10d}\n", id, ax == 0 ? 5 : 7, 0, 300);
    spin += st::curve(300, {{0, kQuarter / T}, {10 * T, kQuarter / T}});
    std::string d = st::header(T) + st::elastic(1, 1e-9, 1000.0, 0.3) +
                    "*SECTION_SHELL\n         1         2       1.0         3\n       0.1       0.1       0.1       0.1\n" +
                    "*PART\nplate\n         1         1         1\n" + st::shell_mesh(g) +
                    rotate_nodes(nodes, ax, T, 400, 100) + spin + "*END\n";
    st::Run r(d);
    // Stop just short of T: past it the translations stop while the spin curve goes on.
    r.until(0.99 * T);
    double smax = 0;
    for (double v : r.s().shells[0].sigma) smax = std::max(smax, std::fabs(v));
    EXPECT_LT(smax, 1000.0 * 1e-5);
    EXPECT_LT(std::fabs(r.s().energy.internal), 1e-7);
  }
}

TEST(PrescribedMotion, DisplacementCurveIsReproducedExactly) {
  st::Grid g{1, 1, 1, 1, 1, 1};
  std::vector<std::pair<double, double>> pts;
  for (int q = 0; q <= 50; ++q) pts.push_back({2e-5 * q, 0.01 * std::sin(q * 0.3)});
  // A single free cube: its dilatation mode needs TSSFAC below 0.73 at nu = 0.3 (see README).
  std::string d = st::header(1e-3, 0.6) + st::elastic(1, 1e-9, 1000.0, 0.3) +
                  "*SECTION_SOLID\n         1         1\n*PART\nb\n         1         1         1\n" + st::hex_mesh(g) +
                  fmt::format("*BOUNDARY_PRESCRIBED_MOTION_NODE\n{:10d}         3         2         7       2.0\n",
                              g.id(1, 1, 1)) +
                  st::curve(7, pts) + "*END\n";
  st::Run r(d);
  const auto n = r.node(g.id(1, 1, 1));
  const valsalva::deck::Curve* c = r.deck.curve(7);
  r.until(1e-3, [&] {
    const double want = r.model->z0[n] + 2.0 * c->eval(r.s().time);
    ASSERT_NEAR(r.s().z[n], want, 1e-14) << "t = " << r.s().time;
  });
}

TEST(TimeStep, SolidIsEquation45) {
  // A 2 x 1 x 0.5 brick: L = V / A_max = 1 / 2; c = sqrt(E(1-nu)/((1+nu)(1-2nu)rho)) (eq. 4-7).
  const double E = 1000, nu = 0.3, rho = 1e-9, tssfac = 0.9;
  std::string mesh = "*NODE\n" + st::node_line(1, 0, 0, 0) + st::node_line(2, 2, 0, 0) + st::node_line(3, 2, 1, 0) +
                     st::node_line(4, 0, 1, 0) + st::node_line(5, 0, 0, 0.5) + st::node_line(6, 2, 0, 0.5) +
                     st::node_line(7, 2, 1, 0.5) + st::node_line(8, 0, 1, 0.5) +
                     "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n";
  const double c = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  {
    st::Run r(st::header(1e-3, tssfac) + st::elastic(1, rho, E, nu) +
              "*SECTION_SOLID\n         1         1\n*PART\nb\n         1         1         1\n" + mesh + "*END\n");
    EXPECT_NEAR(r.s().dt, tssfac * 0.5 / c, 1e-6 * r.s().dt);
  }
  {
    // In compression the bulk viscosity term Q = Q2 c + Q1 L |tr D| lowers it (eq. 4-5, 4-6).
    const double rate = 1000;  // 1/s, v_x = -rate x
    std::string iv = "*INITIAL_VELOCITY_NODE\n";
    for (int id : {2, 3, 6, 7}) iv += fmt::format("{:10d}{:10.6g}\n", id, -rate * 2);
    st::Run r(st::header(1e-3, tssfac) + st::elastic(1, rho, E, nu) +
              "*SECTION_SOLID\n         1         1\n*PART\nb\n         1         1         1\n" + mesh + iv + "*END\n");
    const double Le = 0.5, Q = 0.06 * c + 1.5 * Le * rate;
    EXPECT_NEAR(r.s().dt, tssfac * Le / (Q + std::sqrt(Q * Q + c * c)), 1e-6 * r.s().dt);
  }
}

TEST(TimeStep, ShellIsAreaOverLongestSide) {
  const double E = 1000, nu = 0.3, rho = 1e-9;
  const double cp = std::sqrt(E / (rho * (1 - nu * nu)));
  std::string sec = "*SECTION_SHELL\n         1         2       1.0         2\n       0.1\n";
  std::string quad = "*NODE\n" + st::node_line(1, 0, 0, 0) + st::node_line(2, 2, 0, 0) + st::node_line(3, 2, 1, 0) +
                     st::node_line(4, 0, 1, 0) + "*ELEMENT_SHELL\n       1       1       1       2       3       4\n";
  st::Run r(st::header(1e-3) + st::elastic(1, rho, E, nu) + sec + "*PART\np\n         1         1         1\n" + quad +
            "*END\n");
  EXPECT_NEAR(r.s().dt, 0.9 * (2.0 / 2.0) / cp, 1e-6 * r.s().dt);
  std::string tri = "*NODE\n" + st::node_line(1, 0, 0, 0) + st::node_line(2, 2, 0, 0) + st::node_line(3, 0, 1, 0) +
                    "*ELEMENT_SHELL\n       1       1       1       2       3       3\n";
  st::Run t(st::header(1e-3) + st::elastic(1, rho, E, nu) + sec + "*PART\np\n         1         1         1\n" + tri +
            "*END\n");
  // Triangle: (1 + beta) A / longest side with beta = 1: 2 x 1 / sqrt(5).
  EXPECT_NEAR(t.s().dt, 0.9 * 2.0 * 1.0 / std::sqrt(5.0) / cp, 1e-6 * t.s().dt);
}

// Loads on held degrees of freedom do no work. A block whose nodes are all held in z by SPCs
// carries z forces on its top face: nothing moves, so the external work stays exactly 0 (it grew
// by F^2 dt^2 / m per step when the power was taken on the unconstrained velocity). The same block
// pressed onto a rigid wall by the same forces: the work done equals the energy stored in the
// compressed block (total energy ratio 1 within 1 %: the ringing is damped by the rigid wall only
// through bulk viscosity, so the balance is checked, not the rest state).
TEST(Kinematics, LoadsOnHeldNodesDoNoWork) {
  st::Grid g{2, 2, 2, 1, 1, 1};
  const std::vector<int> all = st::grid_nodes(g), top = st::grid_nodes(g, [&](int, int, int k) { return k == g.nz; });
  const std::string common = st::elastic(1, 7.85e-9, 210000.0, 0.3) + "*SECTION_SOLID\n         1         1\n" +
                             "*PART\nblock\n         1         1         1\n" + st::hex_mesh(g) +
                             st::node_set(2, top) + "*LOAD_NODE_SET\n         2         3         1    -100.0\n" +
                             st::curve(1, {{0, 1}, {1, 1}});
  {
    st::Run r(st::header(2e-4) + common + st::node_set(1, all) +
              "*BOUNDARY_SPC_SET\n         1         0         0         0         1\n*END\n");
    r.until(2e-4);
    EXPECT_EQ(r.s().energy.external, 0.0);
    EXPECT_EQ(r.s().energy.internal, 0.0);
  }
  {
    st::Run r(st::header(2e-4) + common +
              "*RIGIDWALL_PLANAR\n         0\n       0.0       0.0       0.0       0.0       0.0       1.0\n*END\n");
    r.until(2e-4);
    const auto& e = r.s().energy;
    EXPECT_GT(e.external, 0.0);
    EXPECT_NEAR(e.total(), e.external, 0.01 * e.external)
        << "kinetic " << e.kinetic << " internal " << e.internal << " hourglass " << e.hourglass << " rigid wall "
        << e.rigidwall;
    std::printf("block on a rigid wall: external %.4g, kinetic %.4g, internal %.4g, hourglass %.4g, wall %.4g\n",
                e.external, e.kinetic, e.internal, e.hourglass, e.rigidwall);
  }
}

// A block pushed into the corner of two rigid walls (planes x = 0 and y = 0.577 x, 60 degrees
// apart, as the valve's two symmetry planes), its edges parallel to them, comes to rest with one
// node on their intersection. Once it rests the walls absorb nothing: the rigid-wall energy stays
// put (to 1e-3 of the work). The total energy equals the external work within 5 %: the walls stop
// the block's nodes in single steps, and the energy each stop removes is taken from the half-step
// velocities around it (m dv (v^{n-1/2} + v^{n+1/2}) / 2), which is exact for a node that arrives
// and stops but only approximate while the block rings against the walls. Before the walls were swept until none was violated, the two corrections fought every
// step at the corner node and the absorbed energy grew without bound.
TEST(Kinematics, BlockRestsInTheCornerOfTwoWalls) {
  st::Grid g{1, 1, 1, 1, 1, 1};
  const std::vector<int> all = st::grid_nodes(g);
  const double c = 0.5, s = std::sqrt(0.75);  // second wall's normal (-c, s, 0): y >= 0.577 x allowed
  // Unit cube -> parallelogram along the walls, (0.05, 0.1) from the corner.
  auto shape = [&](int, int, int, double& x, double& y, double&) {
    const double u = x, v = y;
    x = 0.05 + s * u;
    y = 0.1 + c * u + v;
  };
  const double f = 0.01;  // N per node along the wedge's bisector (c, s), toward the corner
  // TSSFAC 0.5: a single free skewed ELFORM 2 hex is unstable at 0.9 (see README, stability).
  const std::string deck =
      st::header(5e-3, 0.5) + "*DAMPING_GLOBAL\n         0    2000.0\n" + st::elastic(1, 7.85e-9, 210000.0, 0.3) +
      "*SECTION_SOLID\n         1         2\n*PART\nblock\n         1         1         1\n" + st::hex_mesh(g, 1, shape) +
      st::node_set(1, all) + fmt::format("*LOAD_NODE_SET\n         1         1         1{:10.6f}\n", -f * c) +
      fmt::format("*LOAD_NODE_SET\n         1         2         1{:10.6f}\n", -f * s) + st::curve(1, {{0, 1}, {1, 1}}) +
      "*RIGIDWALL_PLANAR\n         0\n       0.0       0.0       0.0       1.0       0.0       0.0\n" +
      fmt::format("*RIGIDWALL_PLANAR\n         0\n       0.0       0.0       0.0{:10.6f}{:10.6f}       0.0\n", -c, s) +
      "*END\n";
  st::Run r(deck);
  r.until(3.5e-3);
  const double wall_mid = r.s().energy.rigidwall;
  r.until(5e-3);
  const auto& e = r.s().energy;
  const auto corner = r.node(g.id(0, 0, 0));
  EXPECT_NEAR(r.s().x[corner], 0.0, 1e-9) << "the corner node is on the first wall";
  EXPECT_NEAR(-c * r.s().x[corner] + s * r.s().y[corner], 0.0, 1e-9) << "and on the second";
  EXPECT_NEAR(e.rigidwall, wall_mid, 1e-3 * e.external) << "walls absorb nothing once the block rests";
  EXPECT_NEAR(e.total(), e.external, 0.05 * e.external)
      << "kinetic " << e.kinetic << " internal " << e.internal << " damping " << e.damping << " wall " << e.rigidwall;
  std::printf("block in a corner: external %.4g, internal %.4g, damping %.4g, wall %.4g (at 3.5 ms %.4g)\n",
              e.external, e.internal, e.damping, e.rigidwall, wall_mid);
}

// A free block set moving at V by a prescribed velocity from t = 0 (a jump on the first step):
// the constraint's work is the kinetic energy it gives, M V^2 / 2, to rounding (it was booked
// four times over), and stays so while the block coasts at V.
TEST(PrescribedMotion, VelocityJumpBooksItsKineticEnergy) {
  st::Grid g{2, 1, 1, 2, 1, 1};
  const std::vector<int> all = st::grid_nodes(g);
  const double V = 100;
  st::Run r(st::header(1e-5, 0.5) + st::elastic(1, 7.85e-9, 210000.0, 0.3) +
            "*SECTION_SOLID\n         1         2\n*PART\nblock\n         1         1         1\n" + st::hex_mesh(g) +
            st::node_set(1, all) + fmt::format("*BOUNDARY_PRESCRIBED_MOTION_SET\n         1         1         0         1{:10.4g}\n", V) +
            st::curve(1, {{0, 1}, {1, 1}}) + "*END\n");
  r.until(1e-5);
  double m = 0;
  for (int id : all) m += r.s().mass[r.node(id)];
  const double ke = 0.5 * m * V * V;
  EXPECT_NEAR(r.s().energy.kinetic, ke, 1e-12 * ke);
  EXPECT_NEAR(r.s().energy.external, ke, 1e-9 * ke);
  EXPECT_NEAR(r.s().energy.internal, 0, 1e-12 * ke);
}
