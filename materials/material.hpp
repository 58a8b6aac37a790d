// The element-material interface: a law turns the kinematics of a batch of integration points into
// Cauchy stress, for solids (3D) and for shells (plane stress in the element's corotational frame).
// Element kernels gather and scatter; materials only do the math. materials/ never includes solver/.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace valsalva::deck {
struct Record;
struct Deck;
}  // namespace valsalva::deck

namespace valsalva::mat {

struct MaterialAxes;  // materials/material_axes.hpp

/// Most points a kernel passes in one call (a block of elements is processed in batches).
inline constexpr int kBatch = 64;

/// Upper clamp of the hourglass stiffening factor (SolidBatch::hg_stiff, or the c^2 ratio).
inline constexpr double kMaxHourglassStiffening = 1e4;

/// Solid integration points. Arrays are component-major: component c of point i is a[c * n + i],
/// so that loops over points vectorise. Tensors: 3x3 row-major (00,01,02,10,...,22); symmetric
/// tensors in Voigt order (xx, yy, zz, xy, yz, zx).
struct SolidBatch {
  int n = 0;
  double dt = 0;    ///< time step of this update
  double time = 0;  ///< time at the end of the update
  const double* F = nullptr;  ///< deformation gradient, 9 x n (global frame)
  const double* D = nullptr;  ///< rate of deformation (current configuration), 6 x n
  /// Material axes per point, 9 x n, row-major 3x3 whose columns are the unit vectors a (fibre),
  /// b (sheet), c (normal) in the reference configuration; nullptr means the global axes.
  const double* Q = nullptr;
  double* hist = nullptr;    ///< history variables, history_count() x n, in/out
  double* sigma = nullptr;   ///< out: Cauchy stress, 6 x n
  double* c2 = nullptr;      ///< out: squared dilatational wave speed at the current state, n
  /// Optional out of laws with hourglass_stiffening() (nullptr: not wanted): the factor s(E) >= 1
  /// by which the hourglass stiffness follows the law's stiffening, n, and its gradient pushed
  /// forward, Fl (d ln s / dE) Fl^T (xx, yy, zz, xy, yz, zx), 6 x n. With both, the hourglass
  /// energy s(E) W0(Q) is a potential of the nodal positions (see solver/solid_kernel.cpp).
  double* hg_stiff = nullptr;
  double* hg_dlog = nullptr;
};

/// Shell integration points in the element's corotational frame (x, y in the mid-surface, z along
/// the normal). The element supplies the in-plane part of the deformation gradient relative to the
/// reference configuration expressed in that frame; the law returns plane stress (sigma_zz = 0) and
/// the thickness stretch that makes it so. Transverse shear is handled by the element with
/// shear_modulus().
struct ShellBatch {
  int n = 0;
  double dt = 0;
  double time = 0;
  const double* F = nullptr;  ///< in-plane deformation gradient, 4 x n (xx, xy, yx, yy)
  const double* D = nullptr;  ///< in-plane rate of deformation, 3 x n (xx, yy, xy)
  /// Material axes per point, 2 x n: (cos, sin) of the fibre angle from the local x axis in the
  /// reference configuration; nullptr means the fibre is along local x.
  const double* Q = nullptr;
  double* hist = nullptr;     ///< history_count() x n, in/out
  double* lambda3 = nullptr;  ///< in/out: thickness stretch (start value = last step's), n
  double* sigma = nullptr;    ///< out: Cauchy stress (xx, yy, xy), 3 x n
  double* c2 = nullptr;       ///< out: squared plane-stress wave speed, n
  /// False: c2 is not needed this call (the kernel reuses its last value); laws whose c2 costs more
  /// than the stress (the generic plane-stress tangent) may then skip it.
  bool want_c2 = true;
};

class Material {
 public:
  virtual ~Material() = default;

  virtual std::string_view keyword() const = 0;  ///< e.g. "*MAT_HEART_TISSUE"
  long long id() const { return id_; }
  double density() const { return rho_; }        ///< reference density rho0

  /// Small-strain moduli at the reference state (time step estimate, contact penalty, hourglass).
  virtual double bulk_modulus() const = 0;
  virtual double shear_modulus() const = 0;
  /// Small-strain longitudinal (P-wave) modulus rho0 c^2 at the reference state, stress units: the
  /// largest over propagation directions. K + 4G/3 for isotropic laws; anisotropic laws override it
  /// because K + 4G/3 of averaged moduli can underestimate the stiffest direction (fibres).
  virtual double longitudinal_modulus() const {
    return bulk_modulus() + 4.0 / 3.0 * shear_modulus();
  }
  /// P of a penalty volumetric energy U = P/4 (J^2 - 1 - 2 ln J), whose part of rho0 c^2 is
  /// P (J^2 + 1) / 2 and does not stiffen with the deviatoric law; 0 for laws without one. The
  /// hourglass control takes its stiffening from c^2 without this part.
  virtual double penalty_bulk() const { return 0; }
  /// True if solid_stress() fills SolidBatch::hg_stiff and hg_dlog when they are given: the
  /// stiffness hourglass forms then scale with s(E) and add the stress that s(E) does on the mean
  /// strain. Other laws stiffen their hourglass control with c^2 (without the penalty_bulk part).
  virtual bool hourglass_stiffening() const { return false; }
  /// Small-strain dilatational wave speed sqrt(longitudinal_modulus() / rho0), length/time. Equals
  /// SolidBatch::c2 at F = I (square root).
  double initial_wave_speed() const;

  virtual int history_count() const { return 0; }
  virtual void init_history(int n, double* hist) const {}
  /// True if the law uses material axes (SolidBatch::Q / ShellBatch::Q).
  virtual bool anisotropic() const { return false; }
  /// The material-axes definition (AOPT, MACF, vectors) of an anisotropic law, for the model
  /// builder to compute Q per element with solid_axes() / shell_axes(); nullptr when isotropic.
  /// Owned by the material.
  virtual const MaterialAxes* axes() const { return nullptr; }
  virtual bool rigid() const { return false; }
  /// True for fluids (MAT_NULL): no deviatoric elasticity; pressure from an equation of state.
  virtual bool fluid() const { return false; }

  virtual void solid_stress(SolidBatch& b) const = 0;
  /// Plane stress. The default solves sigma_zz(lambda3) = 0 by Newton's method on solid_stress()
  /// (materials/plane_stress.cpp states tolerance and iteration limit) and condenses the tangent
  /// for c2; laws with a closed form override it. The default is for history-free laws (its
  /// solid_stress() calls pass hist = nullptr): a law with history overrides it.
  virtual void shell_stress(ShellBatch& b) const;

  /// Strain energy per unit reference volume for a deformation gradient (global frame) and axes Q
  /// (as in SolidBatch, may be nullptr). Hyperelastic laws implement it; used by the tests.
  virtual bool strain_energy(const double F[9], const double Q[9], double* W) const { return false; }

 protected:
  long long id_ = 0;
  double rho_ = 0;
};

/// Builds the law for a material record (*MAT_ELASTIC, *MAT_HEART_TISSUE, ...) with its EOS record
/// if any. Throws std::runtime_error with a message naming the keyword and field when the
/// parameters are invalid or the keyword has no implementation. `deck` (may be nullptr) resolves
/// curve references: *MAT_MOONEY-RIVLIN_RUBBER with LCID needs it.
std::unique_ptr<Material> make_material(const deck::Record& mat, const deck::Record* eos,
                                        const deck::Deck* deck = nullptr);

/// The keywords make_material implements (canonical names), for `run`'s refusal message and docs.
std::vector<std::string> implemented_material_keywords();
/// The equation-of-state keywords make_material accepts with *MAT_NULL (canonical names).
std::vector<std::string> implemented_eos_keywords();

}  // namespace valsalva::mat
