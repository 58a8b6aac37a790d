// *MAT_HEART_TISSUE (*MAT_128), passive: the Guccione-McCulloch-Waldman (1991) exponential law in
// the fibre frame plus a penalty volumetric term with P as bulk modulus (see README.md).
#pragma once

#include <cstdint>

#include "materials/material.hpp"
#include "materials/material_axes.hpp"
#include "materials/params.hpp"

namespace valsalva::mat {

struct HeartTissueParams {
  std::int64_t mid = 0;
  double ro = 0;  ///< density, mass/length^3
  double c = 0;   ///< C, stress
  double b1 = 0;  ///< fibre-fibre exponent coefficient (dimensionless)
  double b2 = 0;  ///< transverse (sheet/normal) coefficient
  double b3 = 0;  ///< fibre-transverse shear coefficient
  double p = 0;   ///< P, used as penalty bulk modulus, stress
  double b = 0;   ///< systolic coefficient: read, ignored (passive law only)
  // Card 2 (active tension: L0 CA0MAX LR M BB CA0 TMAX TACT) is not bound: passive use only.
  double aopt = 0;        ///< material axes option 0..4 (real field in the card)
  std::int64_t macf = 1;  ///< axes switch
  double xp = 0, yp = 0, zp = 0;
  double a1 = 0, a2 = 0, a3 = 0;
  double v1 = 0, v2 = 0, v3 = 0;
  double d1 = 0, d2 = 0, d3 = 0;
  double beta = 0;  ///< degrees
};

inline constexpr Bind<HeartTissueParams> kHeartTissueFields[] = {
    {"MID", &HeartTissueParams::mid},   {"RO", &HeartTissueParams::ro},
    {"C", &HeartTissueParams::c},       {"B1", &HeartTissueParams::b1},
    {"B2", &HeartTissueParams::b2},     {"B3", &HeartTissueParams::b3},
    {"P", &HeartTissueParams::p},       {"B", &HeartTissueParams::b},
    {"AOPT", &HeartTissueParams::aopt}, {"MACF", &HeartTissueParams::macf},
    {"XP", &HeartTissueParams::xp},     {"YP", &HeartTissueParams::yp},
    {"ZP", &HeartTissueParams::zp},     {"A1", &HeartTissueParams::a1},
    {"A2", &HeartTissueParams::a2},     {"A3", &HeartTissueParams::a3},
    {"V1", &HeartTissueParams::v1},     {"V2", &HeartTissueParams::v2},
    {"V3", &HeartTissueParams::v3},     {"D1", &HeartTissueParams::d1},
    {"D2", &HeartTissueParams::d2},     {"D3", &HeartTissueParams::d3},
    {"BETA", &HeartTissueParams::beta},
};

/// W = C/2 (e^Q - 1) + P/4 (J^2 - 1 - 2 ln J),
/// Q = b1 E_ff^2 + b2 (E_ss^2 + E_nn^2 + 2 E_sn^2) + 2 b3 (E_fs^2 + E_fn^2), E the full Green
/// strain in the fibre frame Q (columns f, s, n).
class HeartTissue final : public Material {
 public:
  /// Throws std::runtime_error for RO, C, P <= 0, negative b's, or invalid axes (AOPT, MACF,
  /// vectors).
  explicit HeartTissue(const HeartTissueParams& p);
  std::string_view keyword() const override { return "*MAT_HEART_TISSUE"; }
  /// P + C (b1 + 2 b2) / 9: the exponential term in full E adds its own volumetric stiffness.
  double bulk_modulus() const override;
  /// C max(b2, b3) / 2, the largest small-strain shear modulus (G_fs = G_fn = C b3/2, G_sn = C
  /// b2/2).
  double shear_modulus() const override;
  /// P + C max(b1, b2, b3): the stiffest small-strain longitudinal wave (along the fibre for the
  /// usual b1 > b2).
  double longitudinal_modulus() const override;
  double penalty_bulk() const override { return p_.p; }
  bool hourglass_stiffening() const override { return true; }
  bool anisotropic() const override { return true; }
  const MaterialAxes* axes() const override { return &axes_; }
  void solid_stress(SolidBatch& b) const override;
  bool strain_energy(const double F[9], const double Q[9], double* W) const override;
  const HeartTissueParams& params() const { return p_; }

 private:
  template <bool kHasAxes, bool kHourglass>
  void stress_loop(SolidBatch& b) const;
  HeartTissueParams p_;
  MaterialAxes axes_;
};

}  // namespace valsalva::mat
