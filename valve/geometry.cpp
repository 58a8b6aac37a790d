// Root and leaflet surfaces and the structured mesh on them: wall grid (columns through the leaflet
// attachment nodes, rows, radial layers), leaflet in three patches per half, node sets and load
// faces. The construction is explained in valve/README.md.
#include "valve/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace valsalva::valve {
namespace {

// Blend lengths of the thickness directions (Surfaces::thickness_dir): the free-edge rule takes
// over from v = kVF and within kWO t of the coaptation point; the attachment band within kWA t of
// the attachment; the band's vertical within kKC t of a commissure. Chosen so that every corner
// Jacobian stays positive for t in [0.5, 2.5] mm at 3000 to 24000 elements (tests/valve).
constexpr double kVF = 0.6, kKC = 3, kWA = 2, kWO = 4;
using V3 = std::array<double, 3>;

V3 operator+(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 operator-(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 operator*(double s, const V3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
V3 unit(const V3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : a;
}
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}
double sq(double x) { return x * x; }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("valve geometry: " + what);
}

void check_dimensions(const RootDimensions& d) {
  require(d.base_diameter > 0 && d.commissure_diameter > 0 && d.stj_diameter > 0, "diameters must be > 0");
  require(d.valve_height > 0, "valve height must be > 0");
  require(d.sinus_height > d.valve_height, "the sinus height must exceed the valve height (STJ above the commissures)");
  require(d.sinus_max_height > 0 && d.sinus_max_height < d.sinus_height,
          "the sinus maximum must lie between the base and the STJ");
  require(d.sinus_max_radius > std::max(d.base_radius(), d.stj_radius()),
          "the sinus maximum radius must exceed the base and STJ radii");
  require(0.5 * d.free_edge_length > d.commissure_radius(),
          fmt::format("the free edge ({} mm) must be longer than the commissure diameter ({} mm) to reach the axis",
                      d.free_edge_length, d.commissure_diameter));
  require(d.coaptation_height() > 0, "the free edge is so long that the coaptation point falls below the base");
  require(d.coaptation_offset < 0.5 * d.commissure_radius(),
          "the coaptation offset must be below Rc/2 (negative: from the leaflet height)");
  require(d.wall_thickness > 0, "wall thickness must be > 0");
  require(d.leaflet_thickness > 0, "leaflet thickness must be > 0");
  require(d.leaflet_thickness < d.sinus_height - d.valve_height,
          "the leaflet thickness must be smaller than the gap between the commissures and the STJ");
  require(d.lvot_length > 0 && d.aorta_length > 0, "LVOT and aorta lengths must be > 0");
  require(d.sector_half_angle > 10 && d.sector_half_angle < 90, "sector half-angle must lie in (10, 90) degrees");
}

/// The surfaces of the model, all from RootDimensions and LeafletShape.
struct Surfaces {
  RootDimensions d;
  LeafletShape sh;
  double alpha, Rc, zO;

  Surfaces(const RootDimensions& dims, const LeafletShape& shape)
      : d(dims), sh(shape), alpha(dims.sector_half_angle * std::numbers::pi / 180), Rc(dims.commissure_radius()),
        zO(dims.coaptation_height()) {}

  V3 wall(double theta, double z, double extra = 0) const {
    const double r = wall_radius(d, theta, z) + extra;
    return {r * std::cos(theta), r * std::sin(theta), z};
  }
  // Attachment line in (theta, z): a smooth crown from the base at the centre (s = 0) to the
  // commissures (s = +-1), flat at both ends so that it meets the cut planes at right angles.
  double att_theta(double s) const { return alpha * s; }
  double att_z(double s) const { return d.valve_height * (1 - std::pow(std::max(0.0, 1 - s * s), sh.crown)); }
  V3 attachment(double s) const { return wall(att_theta(s), att_z(s)); }

  /// Band row at fraction f (0 ventricular edge, 1 aortic edge) of the attachment footprint, in
  /// (theta, z): offset by f * t along the wall, normal to the attachment line.
  std::array<double, 2> band(double s, double f) const {
    // Straight up the wall: the columns keep their angle, so that thick leaflets cannot make
    // neighbouring columns cross where the attachment is steep.
    return {att_theta(s), att_z(s) + f * d.leaflet_thickness};
  }
  V3 band_point(double s, double f) const {
    const auto b = band(s, f);
    return wall(b[0], b[1]);
  }

  // Free edge (e = 0) and its rounded relatives (e > 0) used as targets of the inner iso-lines.
  V3 free_edge(double s, double e) const {
    const double a = std::fabs(s);
    const double sx = e > 0 ? std::sqrt(s * s + e * e) - std::sqrt(1 + e * e) + 1 : a;  // >= |s|: inside the sector
    const double sz = e > 0 ? (std::sqrt(s * s + e * e) - e) / (std::sqrt(1 + e * e) - e) : a;
    const double rO = d.coaptation_offset;
    return {rO * (1 - sx) + Rc * sx * std::cos(alpha), Rc * s * std::sin(alpha), zO + (d.valve_height - zO) * sz};
  }

  /// Ventricular leaflet surface X0(s, v): s in [-1, 1] commissure to commissure, v in [0, 1]
  /// attachment to free edge. Cubic Hermite in v from the attachment to the free edge, leaving
  /// the wall along the chord and arriving vertically, tangent to the cut plane.
  V3 leaflet(double s, double v) const {
    const double e = sh.rounding * (1 - v);
    const V3 U = attachment(s), F = free_edge(s, e);
    const V3 c = F - U;
    const double L = norm(c);
    const V3 T1 = {0, 0, sh.edge_tangent * L};
    const double h00 = (1 + 2 * v) * sq(1 - v), h01 = v * v * (3 - 2 * v), h10 = v * sq(1 - v), h11 = v * v * (v - 1);
    V3 X = h00 * U + h01 * F + h10 * c + h11 * T1;
    if (L > 0 && sh.belly_sag != 0) {
      const V3 ch = (1 / L) * c, z = {0, 0, 1};
      const V3 down = -1.0 * (z - dot(ch, z) * ch);  // toward the ventricle, normal to the chord
      X = X + (sh.belly_sag * 6.75 * v * sq(1 - v) * (1 - s * s)) * down;
    }
    return X;
  }

  /// Aortic-side unit normal of X0 (finite differences, one-sided at the ends).
  V3 normal(double s, double v) const {
    const double h = 1e-5;
    const double s0 = std::max(-1.0, s - h), s1 = std::min(1.0, s + h);
    const double v0 = std::max(0.0, v - h), v1 = std::min(1.0, v + h);
    const V3 xs = (1 / (s1 - s0)) * (leaflet(s1, v) - leaflet(s0, v));
    const V3 xv = (1 / (v1 - v0)) * (leaflet(s, v1) - leaflet(s, v0));
    return unit(cross(xs, xv));
  }

  /// Thickness direction (|.| ~ 1, normal thickness ~ 1): the wall band (straight up the wall) within
  /// about 2 t of the attachment, the surface normal in the belly, and next to the free edge a vector
  /// at unit distance from the cut plane, shifted along the plane so that the two halves meet at the
  /// mitre on the bisector. Within about 3 t of a commissure the free-edge vector turns into the
  /// band's, so that the corner, where the attachment and the free edge meet, is not twisted.
  /// The blends are by distance, not by (s, v), because near the commissures the v-lines are short.
  V3 thickness_dir(double s, double v) const {
    const double t = d.leaflet_thickness;
    const V3 X = leaflet(s, v), U = attachment(s);
    const V3 A = (1 / t) * (band_point(s, 1) - U);
    const double sig = s > 0 ? 1 : (s < 0 ? -1 : 0);
    V3 E;
    if (sig == 0) {
      E = {1 / std::sin(alpha), 0, 0};
    } else {
      const V3 n = {std::sin(alpha), -sig * std::cos(alpha), 0}, dir = {std::cos(alpha), sig * std::sin(alpha), 0};
      E = n + (std::cos(alpha) / std::sin(alpha) * (1 - std::fabs(s))) * dir;
    }
    const V3 C = attachment(sig >= 0 ? 1.0 : -1.0);
    const double kc = 1 - smoothstep(norm(X - C) / (kKC * t));
    E = (1 - kc) * E + kc * A;
    const double wa = 1 - smoothstep(norm(X - U) / (kWA * t));
    const V3 O = {d.coaptation_offset, 0, zO};
    const double wf = std::max(smoothstep((v - kVF) / (1 - kVF)), 1 - smoothstep(norm(X - O) / (kWO * t)));
    const V3 inner = (1 - wf) * normal(s, v) + wf * E;
    return wa * A + (1 - wa) * inner;
  }
};

/// Points of a straight segment a -> b in n equal parts.
std::vector<std::array<double, 2>> segment(std::array<double, 2> a, std::array<double, 2> b, int n) {
  std::vector<std::array<double, 2>> p(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    p[i] = {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])};
  }
  return p;
}

/// Coons patch from its four sides: bottom (P0 -> P1, nu), right (P1 -> P2, nv), top (P3 -> P2),
/// left (P0 -> P3). Returns (nu + 1) x (nv + 1) points, index i + (nu + 1) j.
std::vector<std::array<double, 2>> coons(const std::vector<std::array<double, 2>>& bottom,
                                          const std::vector<std::array<double, 2>>& right,
                                          const std::vector<std::array<double, 2>>& top,
                                          const std::vector<std::array<double, 2>>& left) {
  const int nu = static_cast<int>(bottom.size()) - 1, nv = static_cast<int>(left.size()) - 1;
  std::vector<std::array<double, 2>> p((nu + 1) * (nv + 1));
  const auto& P0 = bottom.front();
  const auto& P1 = bottom.back();
  const auto& P2 = top.back();
  const auto& P3 = top.front();
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
      for (int c = 0; c < 2; ++c)
        p[i + (nu + 1) * j][c] = (1 - v) * bottom[i][c] + v * top[i][c] + (1 - u) * left[j][c] + u * right[j][c] -
                                 ((1 - u) * (1 - v) * P0[c] + u * (1 - v) * P1[c] + u * v * P2[c] +
                                  (1 - u) * v * P3[c]);
    }
  return p;
}

template <class T>
std::vector<T> reversed(std::vector<T> v) {
  std::reverse(v.begin(), v.end());
  return v;
}

/// The leaflet surface grid in (s, v): nodes (deduplicated) and quads, both halves.
struct SurfaceGrid {
  std::vector<std::array<double, 2>> sv;          // per surface node
  std::vector<std::array<int, 4>> quads;          // surface node indices
};

SurfaceGrid leaflet_grid(const MeshResolution& r) {
  const int m1 = r.corner, m2 = r.attach, m3 = r.centre;
  // One half in triangle coordinates (p, q): commissure C = (0, 0), base point N = (1, 0), axis point
  // O = (0, 1); s = sigma (1 - p - q), v = q / (p + q). The triangle is split into three quads at
  // the side points a (free edge), b (attachment), c (centre line) and the inner point P.
  const std::array<double, 2> C = {0, 0}, N = {1, 0}, O = {0, 1};
  const std::array<double, 2> a = {0, static_cast<double>(m1) / (m1 + m3)};
  const std::array<double, 2> b = {static_cast<double>(m2) / (m2 + m3), 0};
  const double g = static_cast<double>(m1) / (m1 + m2);
  const std::array<double, 2> c = {1 - g, g};
  const std::array<double, 2> P = {(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3};
  struct Patch {
    std::vector<std::array<double, 2>> pts;
    int nu, nv;
  };
  const std::vector<Patch> patches = {
      {coons(segment(C, b, m2), segment(b, P, m1), segment(a, P, m2), segment(C, a, m1)), m2, m1},
      {coons(segment(N, c, m1), segment(c, P, m3), segment(b, P, m1), segment(N, b, m3)), m1, m3},
      {coons(segment(O, a, m3), segment(a, P, m2), segment(c, P, m3), segment(O, c, m2)), m3, m2},
  };
  SurfaceGrid g2;
  std::map<std::pair<long long, long long>, int> index;
  auto node = [&](double s, double v) {
    s += 0.0;  // no negative zero in the key
    const auto key = std::make_pair(std::llround(s * 1e9), std::llround(v * 1e9));
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(g2.sv.size());
    g2.sv.push_back({s, v});
    index.emplace(key, id);
    return id;
  };
  for (int sigma : {1, -1})
    for (const Patch& pa : patches) {
      std::vector<int> ids(pa.pts.size());
      for (std::size_t k = 0; k < pa.pts.size(); ++k) {
        const double p = pa.pts[k][0], q = pa.pts[k][1];
        const double sum = p + q;
        const double s = sum > 1e-12 ? sigma * (1 - sum) : sigma;
        const double v = sum > 1e-12 ? q / sum : 0.0;  // the commissure is an attachment node
        ids[k] = node(std::fabs(s) < 1e-12 ? 0.0 : s, std::clamp(v, 0.0, 1.0));
      }
      for (int j = 0; j < pa.nv; ++j)
        for (int i = 0; i < pa.nu; ++i) {
          const int w = pa.nu + 1;
          g2.quads.push_back({ids[i + w * j], ids[i + 1 + w * j], ids[i + 1 + w * (j + 1)], ids[i + w * (j + 1)]});
        }
    }
  return g2;
}

double triple(const V3& a, const V3& b, const V3& c) { return dot(a, cross(b, c)); }

/// Signed volume-ish orientation of a hexahedron: triple product at the centre.
double centre_jacobian(const std::array<std::array<double, 3>, 8>& x) {
  V3 e1{}, e2{}, e3{};
  for (int c = 0; c < 3; ++c) {
    e1[c] = (x[1][c] + x[2][c] + x[5][c] + x[6][c]) - (x[0][c] + x[3][c] + x[4][c] + x[7][c]);
    e2[c] = (x[2][c] + x[3][c] + x[6][c] + x[7][c]) - (x[0][c] + x[1][c] + x[4][c] + x[5][c]);
    e3[c] = (x[4][c] + x[5][c] + x[6][c] + x[7][c]) - (x[0][c] + x[1][c] + x[2][c] + x[3][c]);
  }
  return triple(e1, e2, e3);
}

/// Length of the leaflet's centre line (s = 0) on the ventricular surface, base to free edge.
double centre_line_length(const RootDimensions& d, const LeafletShape& shape) {
  const Surfaces S(d, shape);
  constexpr int kSteps = 400;
  double len = 0;
  V3 prev = S.leaflet(0, 0);
  for (int k = 1; k <= kSteps; ++k) {
    const V3 x = S.leaflet(0, static_cast<double>(k) / kSteps);
    len += norm(x - prev);
    prev = x;
  }
  return len;
}

}  // namespace

RootDimensions resolved_dimensions(const RootDimensions& dims, const LeafletShape& shape) {
  RootDimensions d = dims;
  if (d.coaptation_offset >= 0) return d;
  d.coaptation_offset = 0;
  if (!(centre_line_length(d, shape) > d.leaflet_height)) return d;
  // The centre line shortens as the coaptation point moves out (about 1 mm per mm): bisect.
  double lo = 0, hi = 0.5 * d.commissure_radius();
  for (int k = 0; k < 60; ++k) {
    d.coaptation_offset = 0.5 * (lo + hi);
    (centre_line_length(d, shape) > d.leaflet_height ? lo : hi) = d.coaptation_offset;
  }
  d.coaptation_offset = 0.5 * (lo + hi);
  return d;
}

double RootDimensions::coaptation_height() const {
  const double half = 0.5 * free_edge_length, rc = commissure_radius();
  const double a = sector_half_angle * std::numbers::pi / 180;
  const double dx = rc * std::cos(a) - std::max(0.0, coaptation_offset), dy = rc * std::sin(a);
  return valve_height - std::sqrt(std::max(0.0, half * half - dx * dx - dy * dy));
}

long long MeshResolution::element_count(bool shells) const {
  const long long leaflet = 2LL * (corner * attach + corner * centre + centre * attach);
  const long long columns = 2LL * (attach + centre);
  if (shells) return leaflet + columns * (lvot_rows + upper_rows);
  return leaflet * leaflet_layers + columns * (lvot_rows + leaflet_layers + upper_rows) * wall_layers;
}

MeshResolution resolution_for(long long target, bool shells) {
  MeshResolution r;
  if (target <= 0) return r;
  const double f = std::sqrt(static_cast<double>(target) / static_cast<double>(r.element_count(shells)));
  auto sc = [f](int n) { return std::max(2, static_cast<int>(std::lround(n * f))); };
  r.corner = sc(r.corner);
  r.attach = sc(r.attach);
  r.centre = sc(r.centre);
  r.lvot_rows = sc(r.lvot_rows);
  r.upper_rows = sc(r.upper_rows);
  return r;
}

double wall_radius(const RootDimensions& d, double theta, double z) {
  const double Rb = d.base_radius(), Rc = d.commissure_radius(), Rs = d.sinus_max_radius, Rt = d.stj_radius();
  const double H = d.valve_height, hs = d.sinus_height, zm = d.sinus_max_height;
  if (z <= 0) return Rb;
  if (z >= hs) return Rt;
  // Commissural profile (on the cut planes, no sinus bulge): base -> commissure -> STJ.
  const double rc = z <= H ? Rb + (Rc - Rb) * smoothstep(z / H) : Rc + (Rt - Rc) * smoothstep((z - H) / (hs - H));
  // Mid-sinus profile: up to the maximum at zm, down to the STJ; zero slope at 0, zm and hs.
  const double rs = z <= zm ? Rb + (Rs - Rb) * sq(std::sin(0.5 * std::numbers::pi * z / zm))
                            : Rt + (Rs - Rt) * sq(std::cos(0.5 * std::numbers::pi * (z - zm) / (hs - zm)));
  const double alpha = d.sector_half_angle * std::numbers::pi / 180;
  const double w = sq(std::cos(0.5 * std::numbers::pi * std::clamp(theta / alpha, -1.0, 1.0)));  // 0 on the planes, flat there
  return rc + w * (rs - rc);
}

double min_corner_jacobian(const std::array<std::array<double, 3>, 8>& x) {
  // Corner k: edges to its three neighbours, in the right-handed order of the reference cube.
  static const int nb[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                               {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double m = 1e300;
  for (int k = 0; k < 8; ++k) {
    const V3 a = x[nb[k][0]] - x[k], b = x[nb[k][1]] - x[k], c = x[nb[k][2]] - x[k];
    m = std::min(m, triple(a, b, c));
  }
  return m;
}

ValveMesh build_valve_mesh(const GeometryOptions& opt) {
  check_dimensions(opt.dims);
  const RootDimensions d = resolved_dimensions(opt.dims, opt.shape);
  const MeshResolution& r = opt.mesh;
  require(r.corner >= 1 && r.attach >= 1 && r.centre >= 1, "leaflet patch counts must be >= 1");
  require(r.lvot_rows >= 1 && r.upper_rows >= 1 && r.wall_layers >= 1, "wall counts must be >= 1");
  require(opt.shells || r.leaflet_layers >= 2, "at least 2 elements through the leaflet thickness");
  const Surfaces S(d, opt.shape);
  ValveMesh m;
  m.shells = opt.shells;
  m.dims = d;
  const int nt = opt.shells ? 0 : r.leaflet_layers;
  const int nw = opt.shells ? 0 : r.wall_layers;

  // ----- leaflet surface grid and the wall columns through its attachment nodes -----
  const SurfaceGrid grid = leaflet_grid(r);
  std::vector<double> col_s;
  for (const auto& sv : grid.sv)
    if (sv[1] == 0.0) col_s.push_back(sv[0]);
  std::sort(col_s.begin(), col_s.end());
  const int ncol = static_cast<int>(col_s.size()) - 1;  // segments
  m.columns = ncol + 1;
  auto column_of = [&](double s) {
    const auto it = std::lower_bound(col_s.begin(), col_s.end(), s - 1e-9);
    return static_cast<int>(it - col_s.begin());
  };

  // ----- wall nodes: (column i, row j, layer l) -----
  const int jL = r.lvot_rows, jA = jL + nt, nrow = jA + r.upper_rows;
  const double zb = d.z_bottom(), zt = d.z_top();
  std::vector<std::array<double, 2>> tz((ncol + 1) * (nrow + 1));  // (theta, z) of the inner surface
  auto TZ = [&](int i, int j) -> std::array<double, 2>& { return tz[i + (ncol + 1) * j]; };
  for (int i = 0; i <= ncol; ++i) {
    const double s = col_s[i], th = S.att_theta(s), zu = S.att_z(s);
    for (int j = 0; j <= jL; ++j) TZ(i, j) = {th, zb + (zu - zb) * j / jL};
    for (int k = 1; k <= nt; ++k) TZ(i, jL + k) = S.band(s, static_cast<double>(k) / nt);
    const auto base = TZ(i, jA);
    for (int j = jA + 1; j <= nrow; ++j) {
      const double f = static_cast<double>(j - jA) / (nrow - jA);
      TZ(i, j) = {base[0] + f * (th - base[0]), base[1] + f * (zt - base[1])};
    }
  }
  const int nlay = nw + 1;
  auto wall_id = [&](int i, int j, int l) { return (i + (ncol + 1) * j) * nlay + l; };
  m.nodes.resize(static_cast<std::size_t>((ncol + 1) * (nrow + 1) * nlay));
  for (int j = 0; j <= nrow; ++j)
    for (int i = 0; i <= ncol; ++i)
      for (int l = 0; l < nlay; ++l) {
        const auto& p = TZ(i, j);
        V3 x = S.wall(p[0], p[1], nw > 0 ? d.wall_thickness * l / nw : 0.0);
        if (i == 0 || i == ncol) {  // exactly on the cut plane
          const double th = i == 0 ? -S.alpha : S.alpha, rr = std::hypot(x[0], x[1]);
          x[0] = rr * std::cos(th);
          x[1] = rr * std::sin(th);
        }
        m.nodes[wall_id(i, j, l)] = x;
      }
  m.leaflet_sv.assign(m.nodes.size(), {std::nan(""), std::nan("")});

  // ----- leaflet nodes: surface node x layer; attachment nodes are the wall band nodes -----
  // Thickness directions: the blended field of Surfaces::thickness_dir, then smoothed over the
  // surface mesh (Jacobi, attachment and free edge held) over a length of about 2 t, so that it
  // turns slowly compared with the thickness wherever the surface or the blend turns fast (the
  // centre line below the coaptation point, the commissure corners). Without this, thick leaflets
  // on fine meshes fold (negative corner Jacobians).
  const std::size_t nsurf = grid.sv.size();
  std::vector<V3> X0(nsurf), D(nsurf, V3{0, 0, 0});
  std::vector<char> held(nsurf, 0);
  for (std::size_t q = 0; q < nsurf; ++q) {
    const double s = grid.sv[q][0], v = grid.sv[q][1];
    if (v == 0.0) {
      const int i = column_of(s);
      X0[q] = m.nodes[wall_id(i, jL, 0)];
      if (nt > 0) D[q] = (1 / d.leaflet_thickness) * (m.nodes[wall_id(i, jA, 0)] - X0[q]);
      held[q] = 1;
      continue;
    }
    X0[q] = S.leaflet(s, v);
    if (nt > 0) D[q] = S.thickness_dir(s, v);
    held[q] = v == 1.0;
  }
  if (nt > 0) {
    std::vector<std::vector<int>> nbr(nsurf);
    for (const auto& qd : grid.quads)
      for (int k = 0; k < 4; ++k) {
        nbr[qd[k]].push_back(qd[(k + 1) % 4]);
        nbr[qd[k]].push_back(qd[(k + 3) % 4]);
      }
    double h = 0;
    int ne = 0;
    for (const auto& qd : grid.quads)
      for (int k = 0; k < 4; ++k, ++ne) h += norm(X0[qd[k]] - X0[qd[(k + 1) % 4]]);
    h /= ne;
    // Jacobi steps of relaxation 1/2 spread a disturbance over ~h sqrt(steps / 2).
    const int steps = static_cast<int>(std::ceil(2 * sq(2 * d.leaflet_thickness / h)));
    std::vector<V3> next = D;
    for (int it = 0; it < steps; ++it) {
      for (std::size_t q = 0; q < nsurf; ++q) {
        if (held[q] || nbr[q].empty()) continue;
        V3 avg{0, 0, 0};
        for (int o : nbr[q]) avg = avg + D[o];
        next[q] = 0.5 * D[q] + (0.5 / nbr[q].size()) * avg;
      }
      D.swap(next);
    }
    // Averaging turns and shortens the vectors: restore the thickness measured along the surface
    // normal (D . N = 1), within limits where the normal turns fast (the centre line, corners).
    for (std::size_t q = 0; q < nsurf; ++q) {
      if (held[q]) continue;
      const double dn = dot(D[q], S.normal(grid.sv[q][0], grid.sv[q][1]));
      D[q] = std::clamp(1 / std::max(dn, 1e-6), 1.0, 1.6) * D[q];
    }
  }
  const int nls = opt.shells ? 1 : nt + 1;
  std::vector<std::vector<std::int32_t>> lid(nsurf, std::vector<std::int32_t>(nls, -1));
  for (std::size_t q = 0; q < nsurf; ++q) {
    const double s = grid.sv[q][0], v = grid.sv[q][1];
    if (v == 0.0) {
      const int i = column_of(s);
      for (int k = 0; k < nls; ++k) lid[q][k] = wall_id(i, jL + k, 0);
      m.leaflet_sv[lid[q][0]] = {s, v};
      continue;
    }
    // Next to the attachment the inner layers follow the band's curve on the wall (the sinus
    // bulges fast just above the base), fading out over 2 t.
    const V3 U = S.attachment(s), B = S.band_point(s, 1);
    const double fade = nt > 0 ? 1 - smoothstep(norm(X0[q] - U) / (2 * d.leaflet_thickness)) : 0.0;
    for (int k = 0; k < nls; ++k) {
      lid[q][k] = static_cast<std::int32_t>(m.nodes.size());
      V3 x = X0[q];
      if (nt > 0) {
        const double f = static_cast<double>(k) / nt;
        const V3 dev = S.band_point(s, f) - (U + f * (B - U));
        x = x + (d.leaflet_thickness * f) * D[q] + fade * dev;
      }
      m.nodes.push_back(x);
      m.leaflet_sv.push_back({s, v});
    }
  }

  // ----- elements -----
  auto add_hex = [&](std::array<std::int32_t, 8> n, int part, const char* what) {
    std::array<std::array<double, 3>, 8> x;
    for (int k = 0; k < 8; ++k) x[k] = m.nodes[n[k]];
    if (centre_jacobian(x) < 0) {
      std::swap(n[1], n[3]);
      std::swap(n[5], n[7]);
      for (int k = 0; k < 8; ++k) x[k] = m.nodes[n[k]];
    }
    const double jmin = min_corner_jacobian(x);
    if (!(jmin > 0))
      throw std::runtime_error(fmt::format("valve mesh: {} element {} has a corner Jacobian {:.3g} <= 0 (change the "
                                           "resolution or the leaflet shape)",
                                           what, m.elements.size() + 1, jmin));
    m.elements.push_back(n);
    m.part.push_back(part);
  };
  auto wall_part = [&](int j, double zc) {
    if (j < jL) return kLvot;
    if (j < jA) return kSinus;
    return zc <= d.sinus_height ? kSinus : kAorta;
  };
  // Face with its right-hand normal along `want`.
  auto oriented = [&](std::array<std::int32_t, 4> f, const V3& want) {
    const V3 n = cross(m.nodes[f[2]] - m.nodes[f[0]], m.nodes[f[3]] - m.nodes[f[1]]);
    if (dot(n, want) < 0) std::swap(f[1], f[3]);
    return f;
  };
  auto inward = [&](const std::array<std::int32_t, 4>& f) {
    V3 c{};
    for (int k = 0; k < 4; ++k) c = c + 0.25 * m.nodes[f[k]];
    return V3{-c[0], -c[1], 0};
  };
  for (int j = 0; j < nrow; ++j)
    for (int i = 0; i < ncol; ++i) {
      const std::array<std::int32_t, 4> f = {wall_id(i, j, 0), wall_id(i + 1, j, 0), wall_id(i + 1, j + 1, 0),
                                             wall_id(i, j + 1, 0)};
      double zc = 0;
      for (int k = 0; k < 4; ++k) zc += 0.25 * m.nodes[f[k]][2];
      const int part = wall_part(j, zc);
      const auto face = oriented(f, inward(f));
      if (j < jL) m.lvot_faces.push_back(face);
      else if (j >= jA) m.aortic_faces.push_back(face);
      if (opt.shells) {
        m.elements.push_back({face[0], face[1], face[2], face[3], face[3], face[3], face[3], face[3]});
        m.part.push_back(part);
        continue;
      }
      for (int l = 0; l < nw; ++l)
        add_hex({wall_id(i, j, l), wall_id(i + 1, j, l), wall_id(i + 1, j + 1, l), wall_id(i, j + 1, l),
                 wall_id(i, j, l + 1), wall_id(i + 1, j, l + 1), wall_id(i + 1, j + 1, l + 1), wall_id(i, j + 1, l + 1)},
                part, "wall");
    }
  const std::size_t first_leaflet = m.elements.size();
  std::vector<std::array<double, 2>> quad_sv;  // (s, v) centroid of each leaflet surface quad
  for (const auto& qd : grid.quads) {
    std::array<double, 2> c{0, 0};
    for (int k = 0; k < 4; ++k)
      for (int t = 0; t < 2; ++t) c[t] += 0.25 * grid.sv[qd[k]][t];
    // Direction toward the ventricle: from the aortic side to the ventricular side of the quad.
    V3 toward{};
    if (opt.shells) {
      toward = -1.0 * S.normal(c[0], c[1]);
    } else {
      for (int k = 0; k < 4; ++k) toward = toward + 0.25 * (m.nodes[lid[qd[k]][0]] - m.nodes[lid[qd[k]][nt]]);
    }
    const auto face = oriented({lid[qd[0]][0], lid[qd[1]][0], lid[qd[2]][0], lid[qd[3]][0]}, toward);
    m.leaflet_faces.push_back(face);
    if (opt.shells) {
      m.elements.push_back({face[0], face[1], face[2], face[3], face[3], face[3], face[3], face[3]});
      m.part.push_back(kLeaflet);
      quad_sv.push_back(c);
      continue;
    }
    for (int k = 0; k < nt; ++k) {
      add_hex({lid[qd[0]][k], lid[qd[1]][k], lid[qd[2]][k], lid[qd[3]][k], lid[qd[0]][k + 1], lid[qd[1]][k + 1],
               lid[qd[2]][k + 1], lid[qd[3]][k + 1]},
              kLeaflet, "leaflet");
      quad_sv.push_back(c);
    }
  }

  // ----- local fibre axes of the leaflet elements -----
  m.fibre_axes.assign(m.elements.size(), {0, 0, 0, 0, 0, 0});
  for (std::size_t e = first_leaflet; e < m.elements.size(); ++e) {
    const auto& c = quad_sv[e - first_leaflet];
    const double h = 1e-4, s0 = std::max(-1.0, c[0] - h), s1 = std::min(1.0, c[0] + h);
    V3 a = unit(S.leaflet(s1, c[1]) - S.leaflet(s0, c[1]));
    V3 dn{};
    const auto& n = m.elements[e];
    if (opt.shells) {
      dn = unit(cross(m.nodes[n[2]] - m.nodes[n[0]], m.nodes[n[3]] - m.nodes[n[1]]));
    } else {
      for (int k = 0; k < 4; ++k) dn = dn + 0.25 * (m.nodes[n[k + 4]] - m.nodes[n[k]]);
      dn = unit(dn);
    }
    a = unit(a - dot(a, dn) * dn);
    m.fibre_axes[e] = {a[0], a[1], a[2], dn[0], dn[1], dn[2]};
  }

  // ----- critical elements (ventricular layer): belly middle; attachment near the STJ -----
  const int per_quad = opt.shells ? 1 : nt;
  double best_b = 1e300, best_a = 1e300;
  for (std::size_t q = 0; q < grid.quads.size(); ++q) {
    const auto& c = quad_sv[q * per_quad];
    const std::int32_t e = static_cast<std::int32_t>(first_leaflet + q * per_quad);
    const double db = sq(c[0] - 0.05) + sq(c[1] - 0.5);
    if (c[0] > 0 && db < best_b) best_b = db, m.belly_element = e;
    bool attached = false;
    for (int k = 0; k < 4; ++k) attached = attached || grid.sv[grid.quads[q][k]][1] == 0.0;
    const double da = std::fabs(c[0] - 0.85);
    if (attached && c[0] > 0 && da < best_a) best_a = da, m.attachment_element = e;
  }

  // ----- node sets -----
  for (int i = 0; i <= ncol; ++i)
    for (int l = 0; l < nlay; ++l) {
      m.bottom_nodes.push_back(wall_id(i, 0, l));
      m.top_nodes.push_back(wall_id(i, nrow, l));
    }
  for (int j = 0; j <= nrow; ++j)
    for (int i : {0, ncol})
      for (int l = 0; l < nlay; ++l) m.plane_nodes.push_back(wall_id(i, j, l));
  std::vector<char> in_leaflet(m.nodes.size(), 0);
  for (std::size_t e = first_leaflet; e < m.elements.size(); ++e)
    for (int k = 0; k < (opt.shells ? 4 : 8); ++k) in_leaflet[m.elements[e][k]] = 1;
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (in_leaflet[n]) m.leaflet_nodes.push_back(static_cast<std::int32_t>(n));
  // Free edge: commissure (+), surface nodes with v = 1 by decreasing s, commissure (-).
  std::vector<std::pair<double, std::int32_t>> fe;
  for (std::size_t q = 0; q < grid.sv.size(); ++q)
    if (grid.sv[q][1] == 1.0) fe.push_back({grid.sv[q][0], lid[q][0]});
  std::sort(fe.begin(), fe.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  m.free_edge.push_back(wall_id(ncol, jL, 0));
  for (const auto& [s, id] : fe) m.free_edge.push_back(id);
  m.free_edge.push_back(wall_id(0, jL, 0));
  return m;
}

}  // namespace valsalva::valve
