// Point-segment geometry of the contact: a quadrilateral segment is the fan of four triangles around
// its centroid (no diagonal is preferred and a warped segment stays watertight); a triangle
// (N3 = N4) is itself. Results carry the weights of the segment's nodes at the point, so that a force
// there is distributed consistently (they sum to 1).
#pragma once

#include <cmath>

namespace valsalva::solver::contact {

inline double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline void cross3(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/// Barycentric weights (of a, b, c) of the point of triangle abc closest to p (Ericson, Real-Time
/// Collision Detection 5.1.5: Voronoi regions of the vertices and edges, else the interior).
inline void closest_on_triangle(const double p[3], const double a[3], const double b[3], const double c[3],
                                double l[3]) {
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ac[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) {
    l[0] = 1, l[1] = 0, l[2] = 0;
    return;
  }
  const double bp[3] = {p[0] - b[0], p[1] - b[1], p[2] - b[2]};
  const double d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) {
    l[0] = 0, l[1] = 1, l[2] = 0;
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    l[0] = 1 - v, l[1] = v, l[2] = 0;
    return;
  }
  const double cp[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) {
    l[0] = 0, l[1] = 0, l[2] = 1;
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    l[0] = 1 - w, l[1] = 0, l[2] = w;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    l[0] = 0, l[1] = 1 - w, l[2] = w;
    return;
  }
  const double den = 1 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  l[0] = 1 - v - w, l[1] = v, l[2] = w;
}

/// Unclamped barycentric weights of the projection of p on the plane of abc, and the signed distance
/// of p along the unit normal (b - a) x (c - a). Returns false for a degenerate triangle.
inline bool project_on_triangle(const double p[3], const double a[3], const double b[3], const double c[3],
                                double l[3], double& dist, double n[3]) {
  const double e0[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e1[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double ap[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double d00 = dot3(e0, e0), d01 = dot3(e0, e1), d11 = dot3(e1, e1), d20 = dot3(ap, e0), d21 = dot3(ap, e1);
  const double den = d00 * d11 - d01 * d01;
  cross3(e0, e1, n);
  const double nn = std::sqrt(dot3(n, n));
  if (!(den > 0) || !(nn > 0)) return false;
  for (int c3 = 0; c3 < 3; ++c3) n[c3] /= nn;
  l[1] = (d11 * d20 - d01 * d21) / den;
  l[2] = (d00 * d21 - d01 * d20) / den;
  l[0] = 1 - l[1] - l[2];
  dist = dot3(ap, n);
  return true;
}

/// A point of a segment: node weights, position, the unit normal of the facet it lies on
/// (right-hand rule N1 -> N2 -> N3) and where it lies.
struct SegmentPoint {
  double w[4] = {0, 0, 0, 0};
  double x[3] = {0, 0, 0};
  double n[3] = {0, 0, 0};
  double d2 = 0;          ///< squared distance to the query point (closest_on_segment)
  double dist = 0;        ///< signed distance along n (project_on_segment)
  bool boundary = false;  ///< on the segment's outer boundary (closest) / outside it (projection)
};

/// The corners of a segment and its facets: X[4] (X[3] = X[2] for triangles), tri = N3 == N4.
struct SegmentShape {
  const double* X[4];
  double c[3];  ///< centroid (quadrilaterals)
  bool tri;
  void init() {
    if (tri) return;
    for (int k = 0; k < 3; ++k) c[k] = 0.25 * (X[0][k] + X[1][k] + X[2][k] + X[3][k]);
  }
  int facets() const { return tri ? 1 : 4; }
  /// Facet f as (a, b, c) with the weight map: facet weight j -> node weights.
  void facet(int f, const double*& a, const double*& b, const double*& cc) const {
    if (tri) {
      a = X[0], b = X[1], cc = X[2];
    } else {
      a = c, b = X[f], cc = X[(f + 1) & 3];
    }
  }
  void weights(int f, const double l[3], double w[4]) const {
    if (tri) {
      w[0] = l[0], w[1] = l[1], w[2] = l[2], w[3] = 0;
      return;
    }
    const double q = 0.25 * l[0];
    w[0] = w[1] = w[2] = w[3] = q;
    w[f] += l[1];
    w[(f + 1) & 3] += l[2];
  }
};

/// The point of the segment closest to p (exact, over its facets). Boundary: on the outer edges.
inline void closest_on_segment(const SegmentShape& s, const double p[3], SegmentPoint& out) {
  out.d2 = 1e300;
  for (int f = 0; f < s.facets(); ++f) {
    const double *a, *b, *c;
    s.facet(f, a, b, c);
    double l[3];
    closest_on_triangle(p, a, b, c, l);
    const double x[3] = {l[0] * a[0] + l[1] * b[0] + l[2] * c[0], l[0] * a[1] + l[1] * b[1] + l[2] * c[1],
                         l[0] * a[2] + l[1] * b[2] + l[2] * c[2]};
    const double d[3] = {p[0] - x[0], p[1] - x[1], p[2] - x[2]};
    const double d2 = dot3(d, d);
    if (d2 < out.d2) {
      out.d2 = d2;
      for (int k = 0; k < 3; ++k) out.x[k] = x[k];
      s.weights(f, l, out.w);
      const double e0[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e1[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      cross3(e0, e1, out.n);
      const double nn = std::sqrt(dot3(out.n, out.n));
      for (int k = 0; k < 3; ++k) out.n[k] = nn > 0 ? out.n[k] / nn : 0;
      // Outer edges: the centroid weight vanishes (quadrilateral facets), any weight (triangle).
      constexpr double eps = 1e-12;
      out.boundary = s.tri ? (l[0] <= eps || l[1] <= eps || l[2] <= eps) : l[0] <= eps;
    }
  }
}

/// Projection of p along the facet normals: the facet whose wedge contains p (largest smallest
/// spoke weight), its signed distance, and whether p projects outside the segment by more than
/// `tol` (in barycentric units of the facet, ~ tol/2 of the segment size for quadrilaterals).
inline bool project_on_segment(const SegmentShape& s, const double p[3], double tol, SegmentPoint& out) {
  double best = -1e300;
  bool any = false;
  for (int f = 0; f < s.facets(); ++f) {
    const double *a, *b, *c;
    s.facet(f, a, b, c);
    double l[3], dist, n[3];
    if (!project_on_triangle(p, a, b, c, l, dist, n)) continue;
    // Wedge membership for fan facets (spoke weights l1, l2); all three for a triangle.
    const double m = s.tri ? std::fmin(l[0], std::fmin(l[1], l[2])) : std::fmin(l[1], l[2]);
    if (m > best) {
      best = m;
      any = true;
      out.dist = dist;
      for (int k = 0; k < 3; ++k) {
        out.n[k] = n[k];
        out.x[k] = p[k] - dist * n[k];
      }
      s.weights(f, l, out.w);
      out.boundary = s.tri ? m < -tol : (l[0] < -tol || m < -tol);
    }
  }
  return any;
}

}  // namespace valsalva::solver::contact
