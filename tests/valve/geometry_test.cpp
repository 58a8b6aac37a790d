// The valve mesh generator: Table 4.1 recovered from the mesh, element counts, corner Jacobians,
// the closed free edge on the cut planes, load-segment normals, boundary-condition sets, and the
// written deck reading back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>

#include "parser/reader.hpp"
#include "parser/writer.hpp"
#include "valve/deck_builder.hpp"
#include "valve/geometry.hpp"
#include "valve/metrics.hpp"
#include "valve_test_util.hpp"

using namespace valsalva;
using valve::ValveMesh;
using V3 = std::array<double, 3>;

namespace {

const double kAlpha = std::numbers::pi / 3;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const V3& a) { return std::sqrt(dot(a, a)); }
double radius(const V3& x) { return std::hypot(x[0], x[1]); }
/// Signed distance from the cut plane on the node's side (> 0 inside the sector).
double plane_distance(const V3& x) {
  const double s = x[1] >= 0 ? 1 : -1;
  return x[0] * std::sin(kAlpha) - s * x[1] * std::cos(kAlpha);
}
V3 face_normal(const ValveMesh& m, const std::array<std::int32_t, 4>& f) {
  return cross(sub(m.nodes[f[2]], m.nodes[f[0]]), sub(m.nodes[f[3]], m.nodes[f[1]]));
}
V3 centroid(const ValveMesh& m, const std::array<std::int32_t, 4>& f) {
  V3 c{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) c[i] += 0.25 * m.nodes[f[k]][i];
  return c;
}
std::array<std::array<double, 3>, 8> corners(const ValveMesh& m, std::size_t e) {
  std::array<std::array<double, 3>, 8> x;
  for (int k = 0; k < 8; ++k) x[k] = m.nodes[m.elements[e][k]];
  return x;
}
/// Hexahedron volume from the 6 tetrahedra around the diagonal 0-6 (exact for planar faces).
double hex_volume(const std::array<std::array<double, 3>, 8>& x) {
  static const int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
  double v = 0;
  for (const auto& q : tets) v += dot(sub(x[q[0]], x[0]), cross(sub(x[q[1]], x[0]), sub(x[6], x[0]))) / 6;
  return v;
}

const ValveMesh& default_mesh() {
  static const ValveMesh m = [] {
    valve::GeometryOptions o;
    o.mesh = valve::resolution_for(6000, false);
    return valve::build_valve_mesh(o);
  }();
  return m;
}

}  // namespace

TEST(ValveGeometry, ElementCountsNearTheThesisMesh) {
  const ValveMesh& m = default_mesh();
  // Thesis §4.3: 5934 elements, about 8000 nodes for the third; we aim at the same size.
  EXPECT_NEAR(static_cast<double>(m.elements.size()), 6000.0, 600.0);
  EXPECT_NEAR(static_cast<double>(m.nodes.size()), 8000.0, 2000.0);
  std::map<int, int> parts;
  for (int p : m.part) ++parts[p];
  EXPECT_EQ(parts.size(), 4u);
  for (int p = valve::kLvot; p <= valve::kLeaflet; ++p) EXPECT_GT(parts[p], 100) << "part " << p;
  // Shells for the FSI model: about the thesis's 1286.
  valve::GeometryOptions so;
  so.shells = true;
  so.mesh = valve::resolution_for(1300, true);
  const ValveMesh sh = valve::build_valve_mesh(so);
  EXPECT_NEAR(static_cast<double>(sh.elements.size()), 1300.0, 130.0);
  // A denser request gives a denser mesh.
  valve::GeometryOptions fo;
  fo.mesh = valve::resolution_for(12000, false);
  EXPECT_NEAR(static_cast<double>(valve::build_valve_mesh(fo).elements.size()), 12000.0, 1200.0);
}

TEST(ValveGeometry, AtLeastTwoElementsThroughTheLeaflet) {
  const ValveMesh& m = default_mesh();
  long long leaflet = 0;
  for (int p : m.part) leaflet += p == valve::kLeaflet;
  // Every ventricular face carries a stack of leaflet_layers elements.
  EXPECT_EQ(leaflet, static_cast<long long>(m.leaflet_faces.size()) * 2);
  // Through-thickness check on the mesh itself: walking from a ventricular face across the
  // thickness meets two elements (shared top/bottom faces).
  std::map<std::array<std::int32_t, 4>, int> faces;
  auto key = [](std::array<std::int32_t, 4> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (m.part[e] == valve::kLeaflet) {
      const auto& n = m.elements[e];
      ++faces[key({n[0], n[1], n[2], n[3]})];
      ++faces[key({n[4], n[5], n[6], n[7]})];
    }
  int interior = 0;
  for (const auto& [f, c] : faces) interior += c == 2;
  EXPECT_EQ(interior, static_cast<int>(m.leaflet_faces.size()));  // one inner face per stack: 2 layers
}

TEST(ValveGeometry, EveryCornerJacobianIsPositive) {
  for (long long target : {3000LL, 6000LL, 12000LL})
    for (double t : {0.5, 1.0, 1.5, 2.0, 2.5}) {
      valve::GeometryOptions o;
      o.dims.leaflet_thickness = t;
      o.mesh = valve::resolution_for(target, false);
      const ValveMesh m = valve::build_valve_mesh(o);
      double jmin = 1e300;
      std::size_t worst = 0;
      for (std::size_t e = 0; e < m.elements.size(); ++e) {
        const double j = valve::min_corner_jacobian(corners(m, e));
        if (j < jmin) jmin = j, worst = e;
      }
      EXPECT_GT(jmin, 0) << "t " << t << " mm, " << target << " elements: element " << worst + 1;
    }
}

TEST(ValveGeometry, JacobianCheckCanFail) {
  // The checker itself: a unit cube is positive at every corner, a mirrored one negative.
  std::array<std::array<double, 3>, 8> cube = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                 {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  EXPECT_NEAR(valve::min_corner_jacobian(cube), 1.0, 1e-12);
  std::swap(cube[1], cube[3]);
  std::swap(cube[5], cube[7]);
  EXPECT_LT(valve::min_corner_jacobian(cube), 0);
  // A folded element: one corner pushed through the opposite face.
  std::array<std::array<double, 3>, 8> fold = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                 {0, 0, 1}, {1, 0, 1}, {1, 1, -0.5}, {0, 1, 1}}};
  EXPECT_LT(valve::min_corner_jacobian(fold), 0);
}

namespace {

// Table 4.1 of the thesis ("Specific dimensions of the model", after Labrosse et al. 2010), as
// printed, in mm: the mesh is checked against these, not against RootDimensions' defaults.
namespace table41 {
constexpr double kBaseInnerDiameter = 23.0;
constexpr double kCommissureInnerDiameter = 18.2;
constexpr double kValveHeight = 17.8;         // H
constexpr double kSinusHeight = 21.0;         // h_s
constexpr double kLeafletHeight = 13.1;       // L_h
constexpr double kFreeEdgeLength = 28.0;      // L_f
constexpr double kSinusMaxInnerRadius = 17.2;
constexpr double kSinusMaxRadiusHeight = 4.0;
constexpr double kAorticThickness = 3.4;
constexpr double kLeafletThicknessHealthy = 0.5;  // the range is 0.5 - 2.5 mm
}  // namespace table41

/// Wall nodes come first, in stacks of (wall layers + 1) from the inner surface outward; the last
/// one is the outer corner of the top row. Returns how many there are.
std::size_t wall_node_count(const ValveMesh& m) {
  return static_cast<std::size_t>(*std::max_element(m.top_nodes.begin(), m.top_nodes.end())) + 1;
}

/// (z, r) of the inner wall nodes in the column through the sinus middle, from the bottom up.
std::vector<std::pair<double, double>> sinus_column(const ValveMesh& m, int nlay) {
  std::vector<std::pair<double, double>> column;
  for (std::size_t n = 0; n < wall_node_count(m); n += nlay) {
    const V3& x = m.nodes[n];
    if (std::fabs(x[1]) <= 1e-9 && x[0] > 0) column.push_back({x[2], radius(x)});
  }
  std::sort(column.begin(), column.end());
  return column;
}

}  // namespace

TEST(ValveGeometry, Table41DimensionsFromTheMesh) {
  namespace t41 = table41;
  const ValveMesh& m = default_mesh();
  const int nlay = 3;  // wall layers + 1
  const std::size_t nwall = wall_node_count(m);
  ASSERT_EQ(nwall % nlay, 0u);
  // Base (LVOT, z <= 0): inner diameter 23 mm exactly; wall 3.4 mm radially everywhere.
  for (std::size_t n = 0; n < nwall; n += nlay) {
    const V3& x = m.nodes[n];
    if (x[2] <= 0) {
      EXPECT_NEAR(2 * radius(x), t41::kBaseInnerDiameter, 1e-9) << "node " << n + 1;
    }
    EXPECT_NEAR(radius(m.nodes[n + 2]) - radius(x), t41::kAorticThickness, 1e-9) << "node " << n + 1;
    EXPECT_NEAR(std::atan2(m.nodes[n + 2][1], m.nodes[n + 2][0]), std::atan2(x[1], x[0]), 1e-12);
  }
  // Commissures: the ends of the free edge, at the valve height, inner diameter 18.2 mm (nodes
  // placed there: exact to rounding).
  for (auto c : {m.free_edge.front(), m.free_edge.back()}) {
    EXPECT_NEAR(2 * radius(m.nodes[c]), t41::kCommissureInnerDiameter, 1e-9);
    EXPECT_NEAR(m.nodes[c][2], t41::kValveHeight, 1e-9);
  }
  // Sinus, on the inner surface of the column through the sinus middle, in the default mesh (rows
  // 1.1 mm apart) and one with 4 times the rows above the attachment (0.27 mm). A mesh honours the
  // table to a row: the widest row is one of the two around 4 mm, no node lies outside 17.2 mm
  // (they sit on the profile; measured 17.162 and 17.197), and the STJ radius (the ascending
  // aorta's) is first reached by the first row at or above 21 mm, the row below being still wider.
  valve::GeometryOptions fine;
  fine.mesh = valve::resolution_for(6000, false);
  fine.mesh.upper_rows *= 4;
  const ValveMesh fine_mesh = valve::build_valve_mesh(fine);
  for (const ValveMesh* mesh : std::array{&m, &fine_mesh}) {
    const bool is_default = mesh == &m;
    const auto column = sinus_column(*mesh, nlay);
    SCOPED_TRACE(is_default ? "default mesh" : "4 x the rows");
    ASSERT_GT(column.size(), 10u);
    const auto widest = std::max_element(column.begin(), column.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
    ASSERT_TRUE(widest != column.begin() && widest + 1 != column.end());
    const double zw = widest->first, z_below = (widest - 1)->first, z_above = (widest + 1)->first;
    const double h = t41::kSinusMaxRadiusHeight;
    EXPECT_TRUE((zw <= h && z_above > h) || (zw >= h && z_below < h))
        << "widest row at z = " << zw << ", its neighbours at " << z_below << " and " << z_above;
    EXPECT_LE(widest->second, t41::kSinusMaxInnerRadius + 1e-9);
    EXPECT_GT(widest->second, t41::kSinusMaxInnerRadius - (is_default ? 0.05 : 0.005));
    const double r_stj = column.back().second;  // the top row: the ascending aorta
    const auto stj = std::find_if(column.begin(), column.end(), [&](const auto& c) {
      return c.first > zw && std::fabs(c.second - r_stj) < 1e-6;
    });
    ASSERT_TRUE(stj != column.end() && stj != column.begin());
    EXPECT_GE(stj->first, t41::kSinusHeight - 1e-9);
    EXPECT_LT((stj - 1)->first, t41::kSinusHeight);
    EXPECT_GT((stj - 1)->second, r_stj + 1e-6);
    std::printf("%s: widest row r %.4f at z %.3f (rows %.3f, %.3f); STJ row %.3f\n",
                is_default ? "default mesh" : "4 x the rows", widest->second, zw, z_below, z_above, stj->first);
  }
  // Free edge length 28 mm (polyline of its nodes; straight from each commissure to the
  // coaptation point, so exact to rounding).
  double lf = 0;
  for (std::size_t k = 1; k < m.free_edge.size(); ++k) lf += norm(sub(m.nodes[m.free_edge[k]], m.nodes[m.free_edge[k - 1]]));
  EXPECT_NEAR(lf, t41::kFreeEdgeLength, 1e-9);
  // Leaflet height: the centre line (s = 0) of the ventricular surface from the base to the
  // coaptation point, 13.1 mm: the coaptation point is placed off the axis for it. The polyline of
  // the mesh nodes is a chord of the curve, shorter than it (measured by 0.005 %): 0.1 % allowed.
  std::vector<char> ventricular(m.nodes.size(), 0);
  for (const auto& f : m.leaflet_faces)
    for (auto n : f) ventricular[n] = 1;
  std::vector<std::pair<double, V3>> centre;
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    if (ventricular[n] && m.leaflet_sv[n][0] == 0.0) centre.push_back({m.leaflet_sv[n][1], m.nodes[n]});
  std::sort(centre.begin(), centre.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  ASSERT_GT(centre.size(), 5u);
  double lh = 0;
  for (std::size_t k = 1; k < centre.size(); ++k) lh += norm(sub(centre[k].second, centre[k - 1].second));
  EXPECT_NEAR(centre.front().second[2], 0.0, 1e-9);            // starts at the base
  EXPECT_NEAR(centre.back().second[0], m.dims.coaptation_offset, 1e-9);  // ends on the bisector
  EXPECT_NEAR(centre.back().second[1], 0.0, 1e-9);
  EXPECT_NEAR(m.dims.coaptation_offset, 0.471, 0.005);
  EXPECT_LE(lh, t41::kLeafletHeight + 1e-9);
  EXPECT_GT(lh, (1 - 0.001) * t41::kLeafletHeight);
  // Leaflet thickness, the healthy end of the table's range (UnloadedFreeEdgeOnOrOffTheSymmetry-
  // Planes checks 2.5 mm): mean over the leaflet = volume / ventricular area, within 10 % of 0.5 mm
  // (measured 0.468: the thickness direction leans off the normal near the attachment and the
  // commissures).
  double vol = 0, area = 0;
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    if (m.part[e] == valve::kLeaflet) vol += hex_volume(corners(m, e));
  for (const auto& f : m.leaflet_faces) area += 0.5 * norm(face_normal(m, f));
  EXPECT_NEAR(vol / area, t41::kLeafletThicknessHealthy, 0.10 * t41::kLeafletThicknessHealthy);
  // Total height 52 mm (thesis §5.3.1: LVOT, root and ascending aorta), from the mesh's extent.
  double zlo = 1e9, zhi = -1e9;
  for (const V3& x : m.nodes) zlo = std::min(zlo, x[2]), zhi = std::max(zhi, x[2]);
  EXPECT_NEAR(zhi - zlo, 52.0, 1e-9);
}

// Built closed (coaptation_offset 0) the free edge lies on the planes; built open (the default,
// L_h = 13.1 mm) it runs straight from each commissure to a point r_O off the axis, and the
// unloaded orifice is the two triangles (axis, commissure, that point): 3 Rc sin(60°) r_O.
TEST(ValveGeometry, UnloadedFreeEdgeOnOrOffTheSymmetryPlanes) {
  for (double offset : {0.0, -1.0})
  for (double t : {0.5, 2.5}) {
    valve::GeometryOptions o;
    o.dims.leaflet_thickness = t;
    o.dims.coaptation_offset = offset;
    const ValveMesh m = valve::build_valve_mesh(o);
    const double rO = m.dims.coaptation_offset;
    ASSERT_GE(m.free_edge.size(), 5u);
    if (offset == 0) EXPECT_EQ(rO, 0.0);
    else EXPECT_GT(rO, 0.4);
    const double alpha = o.dims.sector_half_angle * M_PI / 180, Rc = o.dims.commissure_radius();
    std::vector<valve::Point3> edge;
    for (auto n : m.free_edge) {
      const V3& x = m.nodes[n];
      edge.push_back({x[0], x[1], x[2]});
      // On the straight line from its commissure to (r_O, 0, z_O): plane distance (1 - |s|) r_O sin(alpha).
      const double frac = std::fabs(x[1]) / (Rc * std::sin(alpha));
      EXPECT_NEAR(plane_distance(x), (1 - frac) * rO * std::sin(alpha), 1e-9) << "node " << n + 1;
    }
    EXPECT_NEAR(valve::goa_mm2(edge, valve::Sector{}), 3 * Rc * std::sin(alpha) * rO, 1e-6);
    // The middle node is the coaptation point.
    const auto& o2 = m.nodes[m.free_edge[m.free_edge.size() / 2]];
    EXPECT_NEAR(o2[0], rO, 1e-9);
    EXPECT_NEAR(o2[1], 0.0, 1e-9);
    EXPECT_NEAR(o2[2], m.dims.coaptation_height(), 1e-9);
    // The rest of the leaflet lies inside the sector (the neighbours' side is never entered) and
    // inside the lumen.
    for (auto n : m.leaflet_nodes) {
      EXPECT_GE(plane_distance(m.nodes[n]), -1e-9) << "node " << n + 1;
      const double th = std::atan2(m.nodes[n][1], m.nodes[n][0]);
      EXPECT_LE(radius(m.nodes[n]), valve::wall_radius(o.dims, th, m.nodes[n][2]) + 1e-6) << "node " << n + 1;
    }
    // Aortic free edge (the layer-t nodes behind the free edge, away from the commissures): at t
    // from the plane, the leaflet lying flat against its neighbour.
    int checked = 0;
    // (Within 3 t of a commissure the thickness turns to the attachment band's vertical.)
    const V3 cp = m.nodes[m.free_edge.front()], cm = m.nodes[m.free_edge.back()];
    for (std::size_t k = 1; k + 1 < m.free_edge.size(); ++k) {
      const auto n = m.free_edge[k];
      if (std::min(norm(sub(m.nodes[n], cp)), norm(sub(m.nodes[n], cm))) < 3 * t) continue;
      EXPECT_NEAR(plane_distance(m.nodes[n + 2]) - plane_distance(m.nodes[n]), t, 1e-6 * t) << "node " << n + 3;
      ++checked;
    }
    EXPECT_GT(checked, 4);
    // Mean thickness (volume / ventricular area) within 20 % of t: the thickness leans off the
    // normal at the attachment band and near the commissures (0.94 t at 0.5 mm, 0.85 t at 2.5 mm).
    double vol = 0, area = 0;
    for (std::size_t e = 0; e < m.elements.size(); ++e)
      if (m.part[e] == valve::kLeaflet) vol += hex_volume(corners(m, e));
    for (const auto& f : m.leaflet_faces) area += 0.5 * norm(face_normal(m, f));
    EXPECT_NEAR(vol / area, t, 0.20 * t);
    EXPECT_LT(vol / area, t * 1.001);
  }
}

TEST(ValveGeometry, PressureSegmentsPushTheRightWay) {
  const ValveMesh& m = default_mesh();
  ASSERT_FALSE(m.lvot_faces.empty());
  ASSERT_FALSE(m.aortic_faces.empty());
  ASSERT_FALSE(m.leaflet_faces.empty());
  // Positive pressure pushes against the segment normal. Wall: normals point to the axis, so
  // the pressure force points away from it (the wall is pushed out).
  for (const auto* set : {&m.lvot_faces, &m.aortic_faces})
    for (const auto& f : *set) {
      const V3 c = centroid(m, f), n = face_normal(m, f);
      EXPECT_GT(-n[0] * c[0] - n[1] * c[1], 0.0) << "force along -n must point outward";
    }
  // LVOT faces below the attachment line, aortic faces above it.
  for (const auto& f : m.lvot_faces) EXPECT_LE(centroid(m, f)[2], 17.8 + 1e-9);
  double zmin = 1e9;
  for (const auto& f : m.aortic_faces) zmin = std::min(zmin, centroid(m, f)[2]);
  EXPECT_GT(zmin, 0.0);
  // Leaflet: the force -n of a positive LVP - AP points from the ventricular to the aortic side,
  // i.e. the leaflet opens toward the sinus. At the belly middle that is outward (+x) and up.
  int belly = 0;
  for (std::size_t q = 0; q < m.leaflet_faces.size(); ++q) {
    const auto& f = m.leaflet_faces[q];
    const V3 n = face_normal(m, f), c = centroid(m, f);
    // The aortic side: the same (s, v) one thickness up, from the element stack above the face.
    const std::size_t e = m.elements.size() - m.leaflet_faces.size() * 2 + 2 * q;
    V3 top{0, 0, 0};
    for (int k = 4; k < 8; ++k)
      for (int i = 0; i < 3; ++i) top[i] += 0.25 * m.nodes[m.elements[e + 1][k]][i];
    EXPECT_GT(dot(V3{-n[0], -n[1], -n[2]}, sub(top, c)), 0.0) << "leaflet face " << q;
    const auto sv = m.leaflet_sv[f[0]];
    if (std::fabs(sv[0]) < 0.2 && sv[1] > 0.3 && sv[1] < 0.7) {
      EXPECT_GT(-n[0], 0.0);
      EXPECT_GT(-n[2], 0.0);
      ++belly;
    }
  }
  EXPECT_GT(belly, 0);
}

TEST(ValveGeometry, BoundaryConditionSets) {
  const ValveMesh& m = default_mesh();
  const valve::RootDimensions d;
  ASSERT_FALSE(m.bottom_nodes.empty());
  ASSERT_FALSE(m.top_nodes.empty());
  ASSERT_FALSE(m.plane_nodes.empty());
  for (auto n : m.bottom_nodes) EXPECT_NEAR(m.nodes[n][2], d.z_bottom(), 1e-9);
  for (auto n : m.top_nodes) EXPECT_NEAR(m.nodes[n][2], d.z_top(), 1e-9);
  // Bottom and top rows cover the whole wall cross-section: columns x layers.
  EXPECT_EQ(m.bottom_nodes.size(), static_cast<std::size_t>(m.columns) * 3);
  EXPECT_EQ(m.top_nodes.size(), m.bottom_nodes.size());
  int plus = 0, minus = 0;
  for (auto n : m.plane_nodes) {
    EXPECT_NEAR(plane_distance(m.nodes[n]), 0.0, 1e-9);
    (m.nodes[n][1] > 0 ? plus : minus)++;
  }
  EXPECT_EQ(plus, minus);
  // No other wall node touches the planes; every leaflet node is in the leaflet set.
  std::vector<char> leaf(m.nodes.size(), 0), on(m.nodes.size(), 0);
  for (auto n : m.leaflet_nodes) leaf[n] = 1;
  for (auto n : m.plane_nodes) on[n] = 1;
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    for (int k = 0; k < 8; ++k) {
      const auto n = m.elements[e][k];
      if (m.part[e] == valve::kLeaflet) EXPECT_TRUE(leaf[n]);
      else if (!on[n]) EXPECT_GT(plane_distance(m.nodes[n]), 1e-3);
    }
  // The critical elements are leaflet elements.
  EXPECT_EQ(m.part[m.belly_element], valve::kLeaflet);
  EXPECT_EQ(m.part[m.attachment_element], valve::kLeaflet);
}

TEST(ValveGeometry, InconsistentDimensionsAreRefused) {
  valve::GeometryOptions o;
  o.dims.free_edge_length = 15;  // shorter than the commissure diameter: cannot reach the axis
  EXPECT_THROW(valve::build_valve_mesh(o), std::invalid_argument);
  o = {};
  o.dims.sinus_height = 17;  // STJ below the commissures
  EXPECT_THROW(valve::build_valve_mesh(o), std::invalid_argument);
  o = {};
  o.mesh.leaflet_layers = 1;
  EXPECT_THROW(valve::build_valve_mesh(o), std::invalid_argument);
}

TEST(ValveDeck, WrittenDeckReadsBackWithoutErrors) {
  valvetest::TempDir dir("deck");
  for (bool shells : {false, true}) {
    valve::DeckOptions o = valve::case_options(valve::valve_case("invivo_patient1"), shells);
    o.geometry.mesh = valve::resolution_for(shells ? 1300 : 6000, shells);
    o.waveform_include = valvetest::waveforms_dir() + "/invivo_patient1_curves.k";
    const ValveMesh m = valve::build_valve_mesh(o.geometry);
    const deck::Deck d = valve::build_valve_deck(o, m);
    const std::string path = dir.file(shells ? "shells.k" : "solids.k");
    deck::WriteOptions wo;
    wo.header_comment = valve::deck_header(o, m);
    deck::write_deck_file(d, path, wo);
    deck::Diagnostics diag;
    const deck::Deck back = deck::read_deck(path, diag);
    for (const auto& x : diag.all()) ADD_FAILURE() << x.format();
    ASSERT_TRUE(diag.ok());
    EXPECT_EQ(back.nodes.size(), m.nodes.size());
    EXPECT_EQ(back.solids.size() + back.shells.size(), m.elements.size());
    EXPECT_NE(back.curve(valve::kLcidLv), nullptr);
    EXPECT_NE(back.curve(valve::kLcidAorta), nullptr);
    EXPECT_NE(back.curve(valve::kLcidGradient), nullptr);
    ASSERT_NE(back.first("*VALSALVA_VALVE"), nullptr);
    EXPECT_EQ(back.first("*VALSALVA_VALVE")->integer("NSID"), valve::kSetFreeEdge);
    for (const char* p : {"C1", "THICK", "RHO", "PLEAF"}) EXPECT_NE(back.parameter(p), nullptr) << p;
    EXPECT_DOUBLE_EQ(back.parameter("C1")->num, 1.35);
    EXPECT_DOUBLE_EQ(back.parameter("PLEAF")->num, 135);
    // The leaflet material refers to the parameters; changing C1 moves C and P.
    const deck::Record* leaf = back.material(valve::kLeaflet);
    ASSERT_NE(leaf, nullptr);
    EXPECT_DOUBLE_EQ(leaf->num("C"), 1.35);
    EXPECT_DOUBLE_EQ(leaf->num("RO"), 1.25e-9);
    EXPECT_DOUBLE_EQ(leaf->num("AOPT"), 4);
    deck::Deck changed = back;
    ASSERT_TRUE(changed.set_parameter("C1", 2.0));
    EXPECT_DOUBLE_EQ(changed.material(valve::kLeaflet)->num("C"), 2.0);
    EXPECT_DOUBLE_EQ(changed.material(valve::kLeaflet)->num("P"), 200.0);
    // Solids: the leaflet's own fibre axes; shells: the leaflet thickness is THICK.
    if (!shells) EXPECT_EQ(back.solids.ortho.size(), static_cast<std::size_t>(std::count(m.part.begin(), m.part.end(), valve::kLeaflet)));
    // Symmetry by default: the cut-plane wall nodes are held by DOF 4 motion, the leaflet meets
    // the rigid walls.
    int dof4 = 0;
    for (const deck::Record* r : back.all("*BOUNDARY_PRESCRIBED_MOTION_SET")) dof4 += r->integer("DOF") == 4;
    EXPECT_EQ(dof4, 2);
    EXPECT_EQ(back.all("*RIGIDWALL_PLANAR").size(), 2u);
  }
}

TEST(ValveDeck, UnknownCaseListsTheCases) {
  try {
    valve::valve_case("patient4");
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("invivo_patient3"), std::string::npos);
  }
  EXPECT_EQ(valve::valve_cases().size(), 6u);
  EXPECT_DOUBLE_EQ(valve::valve_case("invitro_pericardial").c1, 0.048);
  EXPECT_DOUBLE_EQ(valve::valve_case("invivo_patient3").c1, 7.38);
}
