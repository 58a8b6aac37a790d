// Volumes, corner Jacobians and normals of translated elements.
#include "parser/cdb/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/hex_geometry.hpp"

namespace valsalva::cdb {

namespace {

Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// det of the Jacobian at (r, s, t), as the triple product of its columns dx/dr, dx/ds, dx/dt.
double jacobian_at(const std::array<Point, 8>& x, double r, double s, double t) {
  double X[8][3], J[9];
  for (int a = 0; a < 8; ++a)
    for (int c = 0; c < 3; ++c) X[a][c] = x[a][c];
  hex::jacobian(X, r, s, t, J);
  return dot(cross({J[0], J[3], J[6]}, {J[1], J[4], J[7]}), {J[2], J[5], J[8]});
}

}  // namespace

double tet_volume(const Point& a, const Point& b, const Point& c, const Point& d) {
  return dot(cross(sub(b, a), sub(c, a)), sub(d, a)) / 6.0;
}

double trilinear_volume(const std::array<Point, 8>& x) {
  const double g = hex::gauss_point();
  double v = 0;
  for (double r : {-g, g})
    for (double s : {-g, g})
      for (double t : {-g, g}) v += jacobian_at(x, r, s, t);
  return v;
}

std::array<double, 8> corner_jacobians(const std::array<Point, 8>& x) {
  std::array<double, 8> j{};
  for (int a = 0; a < 8; ++a) j[a] = jacobian_at(x, hex::kXi[a], hex::kEta[a], hex::kZeta[a]);
  return j;
}

double solid_volume(const std::array<Point, 8>& x, SolidShape shape) {
  if (shape == SolidShape::Tet) return tet_volume(x[0], x[1], x[2], x[3]);
  return trilinear_volume(x);
}

bool positively_oriented(const std::array<Point, 8>& x, SolidShape shape, double tol) {
  const double v = solid_volume(x, shape);
  if (!(v > 0)) return false;
  if (shape == SolidShape::Tet) return true;  // the trilinear corners say nothing about this form
  // A corner Jacobian is a volume density per unit reference volume (the cube has volume 8).
  const auto j = corner_jacobians(x);
  return std::all_of(j.begin(), j.end(), [&](double c) { return c >= -tol * v; });
}

DynaSolid reversed(const DynaSolid& s) {
  DynaSolid r = s;
  auto& n = r.n;
  switch (s.shape) {
    case SolidShape::Tet: std::swap(n[1], n[2]); break;
    case SolidShape::Wedge:  // keeps n5 = n6, n7 = n8
      std::swap(n[0], n[1]);
      std::swap(n[2], n[3]);
      break;
    default:  // hexahedra and pyramids: reverse the base and the top
      std::swap(n[1], n[3]);
      std::swap(n[5], n[7]);
  }
  return r;
}

Point area_normal(const std::array<Point, 4>& x) {
  Point n = cross(sub(x[2], x[0]), sub(x[3], x[1]));
  return {n[0] / 2, n[1] / 2, n[2] / 2};
}

}  // namespace valsalva::cdb
