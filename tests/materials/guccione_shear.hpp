// Closed form of *MAT_HEART_TISSUE (Guccione) in simple shear, independent of the law's code: shared
// by the material-point tests and the solver tests that read the same law from a deck.
#pragma once

#include <array>
#include <cmath>

namespace valsalva::test {

struct GuccioneShear {
  std::array<double, 6> sigma{};  ///< Cauchy stress, Voigt (xx, yy, zz, xy, yz, zx)
  double W = 0;                   ///< strain energy per unit volume
};

/// Simple shear x_i = X_i + g X_j (i != j, global axes) of a Guccione law whose fibre frame lies on
/// the global axes with the fibre along axis `fibre` (sheet and normal the other two: both take
/// b2). E_ij = g/2, E_jj = g^2/2, so Q = 2 b_ij (g/2)^2 + b_jj (g^2/2)^2 with b_ij = b3 for a pair
/// with the fibre (E_fs, E_fn) and b2 for sheet-normal, b_jj = b1 along the fibre and b2 across
/// (keywords.md, thesis eq. 4-10). S_ij = C e^Q b_ij g/2, S_jj = C e^Q b_jj g^2/2; J = 1, so the
/// penalty term gives no stress; sigma = F S F^T: sigma_ii = 2 g S_ij + g^2 S_jj,
/// sigma_ij = S_ij + g S_jj, sigma_jj = S_jj; W = C/2 (e^Q - 1).
inline GuccioneShear guccione_simple_shear(double C, double b1, double b2, double b3, int fibre, int i, int j,
                                           double g) {
  static constexpr int voigt[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
  const double bs = (i == fibre || j == fibre) ? b3 : b2, bj = j == fibre ? b1 : b2;
  const double q = 2 * bs * (g / 2) * (g / 2) + bj * (g * g / 2) * (g * g / 2), k = C * std::exp(q);
  const double sij = k * bs * g / 2, sjj = k * bj * g * g / 2;
  GuccioneShear r;
  r.sigma[voigt[i][i]] = 2 * g * sij + g * g * sjj;
  r.sigma[voigt[i][j]] = sij + g * sjj;
  r.sigma[voigt[j][j]] = sjj;
  r.W = 0.5 * C * (std::exp(q) - 1);
  return r;
}

}  // namespace valsalva::test
