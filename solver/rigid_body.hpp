// Rigid bodies: every *PART with a *MAT_RIGID material moves as one rigid body. Its nodes (those of
// its elements, including nodes it shares with deformable elements, whose mass joins the body) are
// slaved to the motion of the centre of mass and the orientation of the body. The body integrates
// the forces and moments gathered at its nodes with the same half-step central differences as the
// nodes (translational velocity, spatial angular momentum), honours the *MAT_RIGID constraints
// (CMO, CON1, CON2) and *BOUNDARY_PRESCRIBED_MOTION_RIGID, and sets its nodes' positions from the
// rigid motion exactly (no drift of the shape) and their velocities to the secant of that motion.
// Rigid elements produce no forces and are never run by the element kernels.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace valsalva::solver {

struct Model;
struct State;
struct PrescribedMotion;

/// Model data of one rigid body (fixed at build time).
struct RigidBody {
  int part = -1;                          ///< index into Model::parts
  std::vector<std::int32_t> nodes;        ///< node indices, ascending
  std::vector<std::array<double, 3>> r0;  ///< per node: reference offset from the centre of mass
  double mass = 0;                        ///< sum of the nodal masses of its nodes
  std::array<double, 3> cm0{};            ///< reference centre of mass
  std::array<double, 9> inertia0{};       ///< reference inertia tensor about the CM (row-major, lumped masses)
  std::uint8_t fix_translation = 0;       ///< bits 0-2: x, y, z velocity of the CM held at 0 (CON1)
  std::uint8_t fix_rotation = 0;          ///< bits 0-2: angular velocity about global x, y, z held at 0 (CON2)
  std::vector<int> motions;               ///< indices into Model::rigid_motions
};

/// What the time loop changes for one body.
struct RigidBodyState {
  std::array<double, 3> x{};            ///< centre of mass x^n
  std::array<double, 3> v{};            ///< CM velocity v^{n+1/2}
  std::array<double, 3> L{};            ///< spatial angular momentum about the CM at n+1/2
  std::array<double, 3> w{};            ///< angular velocity at n+1/2 (global axes)
  std::array<double, 4> q{1, 0, 0, 0};  ///< orientation (unit quaternion, w x y z) at n
  double pending_work = 0;  ///< prescribed motion: the estimated work of the next half step (see rigid_update)
};

/// CON1/CON2 code (0 free, 1 x, 2 y, 3 z, 4 x+y, 5 y+z, 6 z+x, 7 all) -> bits x=1, y=2, z=4.
/// Returns 0xff for a code outside 0-7.
std::uint8_t rigid_constraint_bits(int code);

/// Collects the bodies' nodes and mass properties from the element blocks and the lumped nodal
/// masses of `m` (one body per part whose material is rigid) and fills Model::rigid_of. Constraint
/// bits and motions are set by the model builder. Throws ModelError (without a location) for a node
/// in two rigid parts or a body whose inertia is singular.
void build_rigid_bodies(Model& m);

/// t = 0: each body takes the mass-weighted mean velocity and the angular momentum of its nodes'
/// initial velocities, applies its constraints and gives its nodes the rigid velocity field.
void rigid_initialize(const Model& m, State& s);

/// After the free nodes' velocity update of a step from s.time to s.time + dt: the bodies' forces
/// and moments at x^n, their velocities v^{n+1/2}, constraints and prescribed motion, and the
/// nodes' velocities that carry them to their rigid positions x^{n+1}. Adds the work of the
/// prescribed motion to s.energy.external (the time loop books f_ext . v of the nodes as usual).
void rigid_update(const Model& m, State& s, double dt, double dt_avg);

/// After the positions update: puts the bodies' nodes exactly on the rigid motion (CM and
/// orientation advanced in rigid_update) so that round-off never distorts a body.
void rigid_positions(const Model& m, State& s);

}  // namespace valsalva::solver
