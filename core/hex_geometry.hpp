// Reference geometry of the 8-node hexahedron: node sign table, 2x2x2 Gauss point, Jacobian and 3x3
// inverse (the model builder, the solid kernel and the CDB translator).
#pragma once

#include <cmath>

namespace valsalva::hex {

/// Reference coordinates (xi, eta, zeta) of node k: the sign table of the trilinear shape functions
/// N_k = (1 + xi xi_k)(1 + eta eta_k)(1 + zeta zeta_k) / 8. Gauss point g of the 2x2x2 rule sits at
/// gauss_point() times the signs of node g.
inline constexpr double kXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr double kEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr double kZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

/// The 2-point Gauss-Legendre abscissa 1/sqrt(3) (weight 1 per direction).
inline double gauss_point() { return 1.0 / std::sqrt(3.0); }

/// J[3 i + j] = dx_i / dxi_j at (xi, eta, zeta) for nodes X[k][i]. Keep its form: run's masses and
/// steps depend on it bit for bit (a template over the node type compiled to other FMA contractions
/// and changed the valve decks' glstat).
inline void jacobian(const double (*X)[3], double xi, double eta, double zeta, double J[9]) {
  for (int i = 0; i < 9; ++i) J[i] = 0;
  for (int k = 0; k < 8; ++k) {
    const double d[3] = {0.125 * kXi[k] * (1 + eta * kEta[k]) * (1 + zeta * kZeta[k]),
                         0.125 * kEta[k] * (1 + xi * kXi[k]) * (1 + zeta * kZeta[k]),
                         0.125 * kZeta[k] * (1 + xi * kXi[k]) * (1 + eta * kEta[k])};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J[3 * i + j] += X[k][i] * d[j];
  }
}

/// Inverts the 3x3 matrix J (row-major) into inv by cofactors; returns det J (inv is 0 when it is 0).
inline double invert3(const double J[9], double inv[9]) {
  const double a = J[0], b = J[1], c = J[2], d = J[3], e = J[4], f = J[5], g = J[6], h = J[7], i = J[8];
  const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const double det = a * A + b * B + c * C;
  const double r = det != 0 ? 1 / det : 0;
  inv[0] = A * r;
  inv[1] = -(b * i - c * h) * r;
  inv[2] = (b * f - c * e) * r;
  inv[3] = B * r;
  inv[4] = (a * i - c * g) * r;
  inv[5] = -(a * f - c * d) * r;
  inv[6] = C * r;
  inv[7] = -(a * h - b * g) * r;
  inv[8] = (a * e - b * d) * r;
  return det;
}

}  // namespace valsalva::hex
