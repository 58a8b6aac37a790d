// Material axes: AOPT 0-4 frames for solids, fibre angles for shells, MACF switches, overrides.
#include "materials/material_axes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace valsalva::mat {
namespace {

// Below this length (relative to the inputs) a direction is taken as undefined.
constexpr double kTiny = 1e-12;

double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const double a[3]) { return std::sqrt(dot(a, a)); }
void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
void sub(const double a[3], const double b[3], double c[3]) {
  for (int k = 0; k < 3; ++k) c[k] = a[k] - b[k];
}
// Normalises in place; false if |a| <= tiny * scale.
bool normalize(double a[3], double scale = 1.0) {
  const double l = norm(a);
  if (!(l > kTiny * scale)) return false;
  for (int k = 0; k < 3; ++k) a[k] /= l;
  return true;
}
void fail(const char* what) { throw std::domain_error(std::string("material axes: ") + what); }

// Frame from a and d: c = a x d, b = c x a (all unit).
void frame_from_a_d(const double a_in[3], const double d[3], double a[3], double b[3], double c[3],
                    const char* what) {
  for (int k = 0; k < 3; ++k) a[k] = a_in[k];
  if (!normalize(a)) fail(what);
  cross(a, d, c);
  if (!normalize(c, norm(d))) fail(what);
  cross(c, a, b);
}

// Direction of the AOPT before any rotation (the fibre a), and for solids the full frame.
void base_frame(const MaterialAxes& ax, const double (*x)[3], int nn, const double centroid[3],
                const double normal[3], const AxesOverride& ov, double a[3], double b[3],
                double c[3]) {
  if (ov.a && ov.d) {
    frame_from_a_d(ov.a, ov.d, a, b, c, "element vectors a and d are parallel or zero");
    return;
  }
  switch (ax.aopt) {
    case 0: {
      if (nn < 4) fail("AOPT=0 needs element nodes 1, 2 and 4");
      double e12[3], e14[3];
      sub(x[1], x[0], e12);
      sub(x[3], x[0], e14);
      frame_from_a_d(e12, e14, a, b, c, "AOPT=0: nodes 1, 2, 4 are collinear");
      return;
    }
    case 1: {
      double r[3];
      sub(centroid, ax.p, r);
      if (!normalize(r)) fail("AOPT=1: the element centre coincides with point P");
      // The global axis least aligned with a completes the frame (LS-DYNA leaves b, c of
      // AOPT 1 unspecified; the laws here only need a to be right).
      int k = 0;
      for (int j = 1; j < 3; ++j)
        if (std::fabs(r[j]) < std::fabs(r[k])) k = j;
      double d[3] = {0, 0, 0};
      d[k] = 1;
      frame_from_a_d(r, d, a, b, c, "AOPT=1");
      return;
    }
    case 2:
      frame_from_a_d(ax.a, ax.d, a, b, c, "AOPT=2: vectors a and d are parallel or zero");
      return;
    case 3: {
      if (!normal) fail("AOPT=3 needs the element normal");
      for (int k = 0; k < 3; ++k) c[k] = normal[k];
      if (!normalize(c)) fail("AOPT=3: zero element normal");
      cross(ax.v, c, a);
      if (!normalize(a, norm(ax.v))) fail("AOPT=3: vector v is parallel to the element normal");
      cross(c, a, b);
      return;
    }
    case 4: {
      double e[3] = {ax.v[0], ax.v[1], ax.v[2]}, r[3];
      if (!normalize(e)) fail("AOPT=4: zero axis vector v");
      sub(centroid, ax.p, r);
      const double along = dot(r, e);
      for (int k = 0; k < 3; ++k) r[k] -= along * e[k];
      if (!normalize(r)) fail("AOPT=4: the element centre lies on the cylinder axis");
      cross(e, r, a);  // circumferential
      for (int k = 0; k < 3; ++k) {
        b[k] = e[k];
        c[k] = r[k];
      }
      return;
    }
    default:
      fail("unsupported AOPT");
  }
}

// Rotates a, b by angle (radians) about c: a' = cos a + sin (c x a) = cos a + sin b.
void rotate_about_c(double a[3], double b[3], double angle) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  for (int k = 0; k < 3; ++k) {
    const double ak = a[k], bk = b[k];
    a[k] = cs * ak + sn * bk;
    b[k] = -sn * ak + cs * bk;
  }
}

void swap_axes(int code, double a[3], double b[3], double c[3]) {
  double* u = nullptr;
  double* w = nullptr;
  double* rest = nullptr;
  switch (code) {
    case 2:
      u = a, w = b, rest = c;
      break;
    case 3:
      u = a, w = c, rest = b;
      break;
    case 4:
      u = b, w = c, rest = a;
      break;
    default:
      return;
  }
  for (int k = 0; k < 3; ++k) {
    const double t = u[k];
    u[k] = w[k];
    w[k] = t;
    rest[k] = -rest[k];
  }
}

}  // namespace

const char* check_axes(const MaterialAxes& ax) {
  if (ax.aopt < 0 || ax.aopt > 4) return "field AOPT must be 0, 1, 2, 3 or 4";
  const int m = ax.macf;
  if (!(m == 1 || m == 2 || m == 3 || m == 4 || m == -2 || m == -3 || m == -4))
    return "field MACF must be 1, 2, 3, 4, -2, -3 or -4";
  if (ax.aopt == 2) {
    double c[3];
    cross(ax.a, ax.d, c);
    if (!(norm(ax.a) > 0) || !(norm(ax.d) > 0) || !(norm(c) > kTiny * norm(ax.a) * norm(ax.d)))
      return "AOPT=2 needs non-zero, non-parallel vectors A1-A3 and D1-D3";
  }
  if ((ax.aopt == 3 || ax.aopt == 4) && !(norm(ax.v) > 0))
    return "AOPT=3 and 4 need a non-zero vector V1-V3";
  return nullptr;
}

void solid_axes(const MaterialAxes& ax, const double (*x)[3], int nn, const double centroid[3],
                const double normal[3], const AxesOverride& ov, double Q[9]) {
  double a[3], b[3], c[3];
  base_frame(ax, x, nn, centroid, normal, ov, a, b, c);
  if (ax.macf < 0) swap_axes(-ax.macf, a, b, c);
  if (ax.aopt == 3 && !(ov.a && ov.d)) rotate_about_c(a, b, ax.beta * std::numbers::pi / 180.0);
  if (ax.macf > 1) swap_axes(ax.macf, a, b, c);
  for (int r = 0; r < 3; ++r) {
    Q[3 * r + 0] = a[r];
    Q[3 * r + 1] = b[r];
    Q[3 * r + 2] = c[r];
  }
}

void shell_axes(const MaterialAxes& ax, const double (*x)[3], int nn, const double centroid[3],
                const double e1[3], const double e3[3], const AxesOverride& ov, double cs[2]) {
  double dir[3];
  if (ax.aopt == 0 && !(ov.a && ov.d)) {
    if (nn < 2) fail("AOPT=0 needs element nodes 1 and 2");
    sub(x[1], x[0], dir);
  } else if (ax.aopt == 3 && !(ov.a && ov.d)) {
    cross(ax.v, e3, dir);
  } else {
    double a[3], b[3], c[3];
    base_frame(ax, x, nn, centroid, e3, ov, a, b, c);
    for (int k = 0; k < 3; ++k) dir[k] = a[k];
  }
  double e2[3];
  cross(e3, e1, e2);
  const double u = dot(dir, e1), w = dot(dir, e2), l = std::hypot(u, w);
  if (!(l > kTiny * norm(dir))) fail("the fibre direction is normal to the shell");
  const double beta_deg = ov.beta ? *ov.beta : (ax.aopt == 3 ? ax.beta : 0.0);
  const double th = std::atan2(w, u) + beta_deg * std::numbers::pi / 180.0;
  cs[0] = std::cos(th);
  cs[1] = std::sin(th);
}

}  // namespace valsalva::mat
