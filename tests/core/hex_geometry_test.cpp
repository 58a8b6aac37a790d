// The shared hexahedron reference geometry of core/hex_geometry.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "core/hex_geometry.hpp"

using namespace valsalva;

TEST(HexGeometry, SignTableListsTheEightCornersInLsDynaOrder) {
  std::set<std::tuple<double, double, double>> corners;
  for (int k = 0; k < 8; ++k) corners.insert({hex::kXi[k], hex::kEta[k], hex::kZeta[k]});
  EXPECT_EQ(corners.size(), 8u);
  // Nodes 1-4 on the bottom face (zeta = -1), counterclockwise seen from the top; 5-8 above them.
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(hex::kZeta[k], -1);
    EXPECT_EQ(hex::kXi[k + 4], hex::kXi[k]);
    EXPECT_EQ(hex::kEta[k + 4], hex::kEta[k]);
  }
  EXPECT_EQ(hex::kXi[1], 1);
  EXPECT_EQ(hex::kEta[1], -1);
  EXPECT_EQ(hex::kEta[2], 1);
  // 2-point Gauss-Legendre integrates x^2 exactly: 2 g^2 = 2/3 (to 2 ulps of the rounded sqrt).
  EXPECT_NEAR(hex::gauss_point() * hex::gauss_point(), 1.0 / 3.0, 4e-16);
}

TEST(HexGeometry, JacobianOfAStretchedCubeIsItsStretchAtEveryPoint) {
  // x = (a xi, b eta, c zeta) + x0: J = diag(a, b, c) anywhere; each entry sums 8 rounded terms of
  // size <= |x| ~ 10, so it is exact to ~1e-14; 1e-13 leaves a margin of ten.
  const double a = 2, b = 3, c = 0.5, x0[3] = {1, -2, 7};
  double X[8][3];
  for (int k = 0; k < 8; ++k) {
    X[k][0] = x0[0] + a * hex::kXi[k];
    X[k][1] = x0[1] + b * hex::kEta[k];
    X[k][2] = x0[2] + c * hex::kZeta[k];
  }
  const double g = hex::gauss_point();
  for (double xi : {-g, 0.0, 0.3})
    for (double eta : {g, -0.7})
      for (double zeta : {-g, 1.0}) {
        double J[9];
        hex::jacobian(X, xi, eta, zeta, J);
        const double want[9] = {a, 0, 0, 0, b, 0, 0, 0, c};
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(J[i], want[i], 1e-13) << i;
      }
}

TEST(HexGeometry, InverseTimesMatrixIsIdentityAndSingularGivesZero) {
  const double J[9] = {2, 1, 0.5, -1, 3, 0.25, 0.1, 0.2, 4};
  double inv[9];
  const double det = hex::invert3(J, inv);
  // det by the rule of Sarrus, independently: 24 + 0.025 - 0.1 - 0.15 + 4 - 0.1 = 27.675.
  EXPECT_NEAR(det, 27.675, 1e-13);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += J[3 * i + k] * inv[3 * k + j];
      EXPECT_NEAR(s, i == j ? 1.0 : 0.0, 1e-14) << i << j;  // entries O(1), det O(30): rounding only
    }
  const double flat[9] = {1, 2, 3, 2, 4, 6, 0, 1, 1};
  EXPECT_EQ(hex::invert3(flat, inv), 0.0);
  for (double v : inv) EXPECT_EQ(v, 0.0);
}
