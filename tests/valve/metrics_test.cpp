// Valve measures as plain functions: GOA of hand-made free edges (exact answers), clipping to the
// sector, opening/closing times of synthetic GOA histories, stress invariants of known tensors,
// and the output files parsed back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/file.hpp"
#include "tests/cdb/json.hpp"
#include "valve/metrics.hpp"
#include "valve_test_util.hpp"

using namespace valsalva::valve;

namespace {

/// Free edge along an arc of radius r from +a to -a degrees (commissure to commissure), n points.
std::vector<Point3> arc(double r, double a_deg, int n, double z = 5) {
  std::vector<Point3> p;
  for (int k = 0; k < n; ++k) {
    const double phi = (a_deg - 2 * a_deg * k / (n - 1)) * std::numbers::pi / 180;
    p.push_back({r * std::cos(phi), r * std::sin(phi), z + 0.3 * k});  // z varies: the projection drops it
  }
  return p;
}

Point3 rotate(const Point3& x, const double R[3][3]) {
  return {R[0][0] * x[0] + R[0][1] * x[1] + R[0][2] * x[2], R[1][0] * x[0] + R[1][1] * x[1] + R[1][2] * x[2],
          R[2][0] * x[0] + R[2][1] * x[1] + R[2][2] * x[2]};
}

}  // namespace

TEST(ValveMetrics, PolygonArea) {
  const std::vector<Point2> square = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_DOUBLE_EQ(polygon_area(square), 2.0);
  const std::vector<Point2> cw(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(polygon_area(cw), -2.0);
  EXPECT_EQ(polygon_area(std::vector<Point2>{{0, 0}, {1, 1}}), 0.0);
}

TEST(ValveMetrics, ClipToWedge) {
  // Square [0, 2] x [-1, 1] against |y| <= x (half-angle 45 degrees): the triangle up to x = 1
  // (area 1) plus the rectangle [1, 2] x [-1, 1] (area 2).
  const std::vector<Point2> sq = {{0, -1}, {2, -1}, {2, 1}, {0, 1}};
  EXPECT_NEAR(polygon_area(clip_to_wedge(sq, std::numbers::pi / 4)), 3.0, 1e-12);
  // Entirely inside: unchanged; entirely outside: nothing.
  const std::vector<Point2> in = {{3, -0.5}, {4, -0.5}, {4, 0.5}, {3, 0.5}};
  EXPECT_NEAR(polygon_area(clip_to_wedge(in, std::numbers::pi / 3)), 1.0, 1e-12);
  const std::vector<Point2> out = {{-3, -0.5}, {-2, -0.5}, {-2, 0.5}, {-3, 0.5}};
  EXPECT_NEAR(polygon_area(clip_to_wedge(out, std::numbers::pi / 3)), 0.0, 1e-12);
}

TEST(ValveMetrics, ClosedFreeEdgeEnclosesNothing) {
  // Commissure (r 9.1 on the +60 plane) -> axis -> commissure on the -60 plane, with z dropping to
  // the coaptation point: the free edge of the unloaded model.
  std::vector<Point3> fe;
  for (int k = 0; k <= 10; ++k) {
    const double r = 9.1 * (1 - k / 10.0);
    fe.push_back({r * std::cos(std::numbers::pi / 3), r * std::sin(std::numbers::pi / 3), 7.16 + 10.64 * (1 - k / 10.0)});
  }
  for (int k = 9; k >= 0; --k) {
    const double r = 9.1 * (1 - k / 10.0);
    fe.push_back({r * std::cos(std::numbers::pi / 3), -r * std::sin(std::numbers::pi / 3), 7.16 + 10.64 * (1 - k / 10.0)});
  }
  EXPECT_NEAR(goa_mm2(fe, Sector{}), 0.0, 1e-12);
}

TEST(ValveMetrics, ArcSpanningTheSectorGivesACircle) {
  const double r = 7.3;
  for (int n : {3, 17, 401}) {
    const auto fe = arc(r, 60, n);
    // Exact: three times the inscribed polygon of the 120 degree sector.
    const double exact = 3 * 0.5 * r * r * (n - 1) * std::sin((2 * std::numbers::pi / 3) / (n - 1));
    EXPECT_NEAR(goa_mm2(fe, Sector{}), exact, 1e-9 * exact) << n << " points";
  }
  EXPECT_NEAR(goa_mm2(arc(r, 60, 2001), Sector{}), std::numbers::pi * r * r, 1e-5 * std::numbers::pi * r * r);
  // MULT: a sixth model (half-angle 30, 6 copies) of the same circle.
  Sector sixth;
  sixth.half_angle_deg = 30;
  sixth.copies = 6;
  EXPECT_NEAR(goa_mm2(arc(r, 30, 2001), sixth), std::numbers::pi * r * r, 1e-5 * std::numbers::pi * r * r);
}

TEST(ValveMetrics, FreeEdgeBeyondThePlanesIsClipped) {
  // An arc from +80 to -80 degrees: only the 120 degree sector counts, still pi r^2.
  const double r = 5;
  EXPECT_NEAR(goa_mm2(arc(r, 80, 4001), Sector{}), std::numbers::pi * r * r, 1e-4 * std::numbers::pi * r * r);
  // Without clipping it would be larger: the check can fail.
  const auto pts = to_sector(arc(r, 80, 4001), Sector{});
  std::vector<Point2> poly = {{0, 0}};
  poly.insert(poly.end(), pts.begin(), pts.end());
  EXPECT_GT(3 * std::fabs(polygon_area(poly)), 1.2 * std::numbers::pi * r * r);
}

TEST(ValveMetrics, SectorFrameFollowsAxisAndBisector) {
  // The same arc, rotated and shifted: with the sector rotated likewise the GOA is unchanged.
  const double c = std::cos(0.7), s = std::sin(0.7), c2 = std::cos(-0.4), s2 = std::sin(-0.4);
  const double Rz[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}}, Rx[3][3] = {{1, 0, 0}, {0, c2, -s2}, {0, s2, c2}};
  double R[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[i][j] = 0;
      for (int k = 0; k < 3; ++k) R[i][j] += Rx[i][k] * Rz[k][j];
    }
  const Point3 shift = {3, -2, 11};
  std::vector<Point3> moved;
  for (const auto& p : arc(6, 60, 301)) {
    const Point3 q = rotate(p, R);
    moved.push_back({q[0] + shift[0], q[1] + shift[1], q[2] + shift[2]});
  }
  Sector sec;
  sec.point = shift;
  sec.axis = rotate({0, 0, 2}, R);
  sec.bisector = rotate({1, 0, 0.5}, R);  // only its part normal to the axis matters
  EXPECT_NEAR(goa_mm2(moved, sec), goa_mm2(arc(6, 60, 301), Sector{}), 1e-9);
}

/// GOA: 0 until 0.1 s, up to 4 cm^2 at 0.15, held to 0.40, down to 0.5 at 0.46, held; every 1 ms.
static void trapezoid(std::vector<double>& t, std::vector<double>& g) {
  for (int i = 0; i <= 857; ++i) {  // i in ms: branch on integers, so the corners are exact
    double v = 0;
    if (i <= 100) v = 0;
    else if (i <= 150) v = 4 * (i - 100) / 50.0;
    else if (i <= 400) v = 4;
    else if (i <= 460) v = 4 - 3.5 * (i - 400) / 60.0;
    else v = 0.5;
    t.push_back(i * 1e-3);
    g.push_back(v);
  }
}

TEST(ValveMetrics, OpeningTimesOfATrapezoid) {
  // GOA: 0 until 0.1 s, up to 4 cm^2 at 0.15, held to 0.40, down to 0.5 at 0.46, held. Samples at
  // the corners and every 1 ms: the crossings are exact.
  std::vector<double> t, g;
  trapezoid(t, g);
  const auto r = opening_times(t, g, 0.05, 0.90);
  EXPECT_NEAR(r.goa_max, 4.0, 1e-12);
  EXPECT_NEAR(r.t_max, 0.15, 1e-9);
  // One baseline for both sides, the post-closure plateau (0.5): levels 0.675 and 3.65 cm^2.
  EXPECT_TRUE(r.baseline_after_closure);
  EXPECT_NEAR(r.baseline, 0.5, 1e-12);
  const double lo = 0.5 + 0.05 * 3.5, hi = 0.5 + 0.9 * 3.5;
  EXPECT_NEAR(r.t_open, 0.1 + lo / 4 * 0.05, 1e-9);
  EXPECT_NEAR(r.t_full_open, 0.1 + hi / 4 * 0.05, 1e-9);
  EXPECT_NEAR(r.t_close_start, 0.40 + (4 - hi) / 3.5 * 0.06, 1e-9);
  EXPECT_NEAR(r.t_closed, 0.40 + (4 - lo) / 3.5 * 0.06, 1e-9);
  EXPECT_NEAR(r.regurgitant, 0.5, 1e-12);
  EXPECT_NEAR(r.t_regurgitant, 0.46, 1e-9);
  EXPECT_NEAR(r.et, r.t_closed - r.t_open, 1e-12);
  EXPECT_NEAR(r.rvot, (hi - lo) / 4 * 0.05, 1e-9);
  EXPECT_NEAR(r.rvct, r.t_closed - r.t_close_start, 1e-12);
  EXPECT_TRUE(std::isnan(r.t_gradient_positive));  // no gradient given
  EXPECT_EQ(r.t_goa_rise, r.t_open);
}

// The plateau is the largest 20 ms moving average: on the trapezoid above (flat top 4 from 150 to
// 400 ms) it is 4 to rounding; with +-1 % flutter on the top (alternate samples, 1 ms apart) the
// largest sample is 4.04 but the plateau stays within 0.06 % of 4 (21 samples per window, one
// unpaired); a 21-sample bump of +0.4 on the top counts for 21/51 of it in a 50 ms window.
TEST(ValveMetrics, PlateauIgnoresFlutter) {
  std::vector<double> t, g;
  trapezoid(t, g);
  std::vector<double> gn = g;
  for (int i = 151; i < 400; ++i) gn[i] *= 1 + (i % 2 ? 0.01 : -0.01);
  EXPECT_NEAR(opening_times(t, g).goa_plateau, 4.0, 1e-12);
  const auto noisy = opening_times(t, gn);
  EXPECT_NEAR(noisy.goa_max, 4.04, 1e-12);
  EXPECT_NEAR(noisy.goa_plateau, 4.0, 4.0 * 6e-4);
  std::vector<double> gs = g;
  for (int i = 200; i <= 220; ++i) gs[i] += 0.4;
  EXPECT_NEAR(opening_times(t, gs, 0.05, 0.9, 0, 0.05).goa_plateau, 4.0 + 0.4 * 21.0 / 51.0, 1e-9);
}

TEST(ValveMetrics, OpeningTimesWhenNotOpenedOrNotClosed) {
  const std::vector<double> t = {0, 0.1, 0.2, 0.3};
  const auto closed = opening_times(t, std::vector<double>{0, 0, 0, 0});
  EXPECT_EQ(closed.goa_max, 0.0);
  EXPECT_TRUE(std::isnan(closed.t_open));
  EXPECT_TRUE(std::isnan(closed.et));
  // Still opening at the end of the run: opening start known, no closure.
  const auto opening = opening_times(t, std::vector<double>{0, 1, 2, 3});
  EXPECT_NEAR(opening.t_open, 0.05 * 3 / 10 * 1.0, 1e-12);  // 0.15 cm^2 reached at 0.015 s
  EXPECT_TRUE(std::isnan(opening.t_close_start));
  EXPECT_TRUE(std::isnan(opening.t_closed));
  EXPECT_TRUE(std::isnan(opening.et));
  EXPECT_TRUE(std::isnan(opening_times({}, {}).goa_max));
  // Still closing at the end (the smallest GOA is the last sample): no full closure, although the
  // closure has started; a valve that reaches 0 at the last sample has closed.
  // A closed valve whose small GOA still creeps down (a healthy leaflet pressed on the planes) has
  // closed, although its last sample is the smallest.
  std::vector<double> tc, gc;
  trapezoid(tc, gc);
  for (std::size_t i = 461; i < gc.size(); ++i) gc[i] = 0.0007 - 1e-8 * static_cast<double>(i);
  const auto creeping = opening_times(tc, gc);
  EXPECT_FALSE(std::isnan(creeping.t_closed));
  const std::vector<double> t5 = {0, 0.1, 0.2, 0.3, 0.4};
  const auto closing = opening_times(t5, std::vector<double>{0, 4, 4, 3.5, 3.4});
  EXPECT_NEAR(closing.t_close_start, 0.2 + 0.1 * 0.4 / 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(closing.t_closed));
  EXPECT_TRUE(std::isnan(closing.rvct));
  const auto shut = opening_times(t5, std::vector<double>{0, 4, 4, 2, 0});
  EXPECT_NEAR(shut.t_closed, 0.3 + 0.1 * (2 - 0.2) / 2, 1e-12);
  EXPECT_GT(shut.t_closed, shut.t_close_start);
  // A run that ends just after the closure started, a little below 90 % of the maximum (the case
  // that once reported a full closure before the closure began): not closed.
  const auto barely = opening_times(t5, std::vector<double>{0, 1, 0.9002, 0.8995, 0.8972});
  EXPECT_FALSE(std::isnan(barely.t_close_start));
  EXPECT_TRUE(std::isnan(barely.t_closed));
  // A flicker below the opening floor is no opening.
  const auto flicker = opening_times(t, std::vector<double>{0, 0.01, 0.002, 0.004}, 0.05, 0.9, 0.05);
  EXPECT_NEAR(flicker.goa_max, 0.01, 1e-15);
  EXPECT_TRUE(std::isnan(flicker.t_open));
  EXPECT_TRUE(std::isnan(flicker.et));
  EXPECT_FALSE(std::isnan(opening_times(t, std::vector<double>{0, 0.01, 0.002, 0.004}).t_open));
}

TEST(ValveMetrics, PrincipalAndVonMisesStresses) {
  const double diag[6] = {1, 3, -2, 0, 0, 0};
  auto p = principal_stresses(diag);
  EXPECT_DOUBLE_EQ(p[0], 3);
  EXPECT_DOUBLE_EQ(p[1], 1);
  EXPECT_DOUBLE_EQ(p[2], -2);
  const double shear[6] = {0, 0, 0, 2.5, 0, 0};
  p = principal_stresses(shear);
  EXPECT_NEAR(p[0], 2.5, 1e-12);
  EXPECT_NEAR(p[1], 0, 1e-12);
  EXPECT_NEAR(p[2], -2.5, 1e-12);
  EXPECT_NEAR(von_mises(shear), std::sqrt(3.0) * 2.5, 1e-12);
  const double uni[6] = {0.8, 0, 0, 0, 0, 0};
  EXPECT_NEAR(von_mises(uni), 0.8, 1e-12);
  const double hydro[6] = {-5, -5, -5, 0, 0, 0};
  EXPECT_NEAR(von_mises(hydro), 0, 1e-12);
  EXPECT_NEAR(principal_stresses(hydro)[0], -5, 1e-12);
  // A rotated diag(4, 1, -1.5): R D R^T must give the same principal values and von Mises.
  const double a = 0.3, b = 1.1, c = -0.6;
  const double Rz[3][3] = {{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}};
  const double Ry[3][3] = {{std::cos(b), 0, std::sin(b)}, {0, 1, 0}, {-std::sin(b), 0, std::cos(b)}};
  const double Rx[3][3] = {{1, 0, 0}, {0, std::cos(c), -std::sin(c)}, {0, std::sin(c), std::cos(c)}};
  double R[3][3], T[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      T[i][j] = 0;
      for (int k = 0; k < 3; ++k) T[i][j] += Rz[i][k] * Ry[k][j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[i][j] = 0;
      for (int k = 0; k < 3; ++k) R[i][j] += T[i][k] * Rx[k][j];
    }
  const double D[3] = {4, 1, -1.5};
  double S[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      S[i][j] = 0;
      for (int k = 0; k < 3; ++k) S[i][j] += R[i][k] * D[k] * R[j][k];
    }
  const double s6[6] = {S[0][0], S[1][1], S[2][2], S[0][1], S[1][2], S[2][0]};
  p = principal_stresses(s6);
  EXPECT_NEAR(p[0], 4, 1e-12);
  EXPECT_NEAR(p[1], 1, 1e-12);
  EXPECT_NEAR(p[2], -1.5, 1e-12);
  const double d6[6] = {4, 1, -1.5, 0, 0, 0};
  EXPECT_NEAR(von_mises(s6), von_mises(d6), 1e-12);
}

TEST(ValveMetrics, FilesParseBack) {
  valvetest::TempDir dir("files");
  // Closed at 0.3 s and still closed at the last sample (0.4 s).
  const std::vector<double> t = {0, 0.1, 0.2, 0.3, 0.4}, g = {0, 1.5, 2.25, 0.125, 0.125};
  ValveMetrics m;
  m.times = opening_times(t, g);
  m.max_principal = {1.06, 2743, 0.167};
  m.von_mises = {1.01, 2680, 0.167};
  m.critical.push_back({"belly", 12, {0.2, 0.9, 1.0}, {0.3, kNoValue, kNoValue}});
  m.samples = 5;
  m.end_time = 0.4;
  m.run_message = "quote \" and backslash \\";
  m.complete = true;
  valsalva::core::write_file_atomic(dir.file("valve_metrics.json"), metrics_json(m));
  const auto j = valsalva::testjson::Parser(valvetest::read_text(dir.file("valve_metrics.json"))).parse();
  EXPECT_NEAR(j["goa_max_cm2"].number, 2.25, 1e-9);
  EXPECT_NEAR(j["t_goa_max_s"].number, 0.2, 1e-9);
  EXPECT_NEAR(j["regurgitant_area_cm2"].number, 0.125, 1e-9);
  // Baseline 0.125 (the post-closure plateau): opening starts at 0.125 + 5 % of 2.125 on the first
  // ramp (0.0154167 s), closure ends at 0.295 s.
  EXPECT_NEAR(j["baseline_cm2"].number, 0.125, 1e-12);
  EXPECT_EQ(j["baseline_plateau"].string, "post-closure");
  EXPECT_NEAR(j["et_ms"].number, 295 - 100 * (0.125 + 0.05 * 2.125) / 1.5, 1e-6);
  EXPECT_TRUE(j["events_s"]["gradient_positive"].is_null());
  EXPECT_NEAR(j["events_s"]["goa_rise"].number, j["events_s"]["opening_starts"].number, 1e-15);
  EXPECT_FALSE(j["rvot_ms"].is_null());
  EXPECT_TRUE(j["events_s"]["full_closure"].number > 0.29);
  EXPECT_TRUE(j.has("rvct_ms"));
  EXPECT_NEAR(j["stress"]["max_principal"]["value_mpa"].number, 1.06, 1e-12);
  EXPECT_EQ(j["stress"]["von_mises"]["element"].number, 2680);
  EXPECT_NEAR(j["stress"]["belly"]["at_max_opening"]["von_mises_mpa"].number, 0.9, 1e-12);
  EXPECT_TRUE(j["stress"]["belly"]["at_closure"]["von_mises_mpa"].is_null());
  EXPECT_EQ(j["run_message"].string, "quote \" and backslash \\");
  EXPECT_TRUE(j["complete"].boolean);

  valsalva::core::write_file_atomic(dir.file("goa.csv"), goa_csv(t, g));
  const std::string csv = valvetest::read_text(dir.file("goa.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,goa_cm2");
  EXPECT_NE(csv.find("0.2,2.25\n"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);

  Trace lv{"LV pressure", {0, 0.1, 0.2, 0.3}, {0.001, 0.02, 0.016, 0.001}};
  const std::string svg = goa_svg(t, g, {lv}, "case <A & B>", m.times);
  std::string why;
  EXPECT_TRUE(valvetest::well_formed_xml(svg, &why)) << why;
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("case &lt;A &amp; B&gt;"), std::string::npos);
  EXPECT_FALSE(valvetest::well_formed_xml("<svg><g></svg>", nullptr));  // the checker can fail
  const std::string sys = goa_systole_svg(t, g, "case <A & B>", m.times);
  EXPECT_TRUE(valvetest::well_formed_xml(sys, &why)) << why;
  EXPECT_NE(sys.find("<polyline"), std::string::npos);
  EXPECT_NE(goa_systole_svg(t, g, "x", OpeningTimes{}).find("systole not complete"), std::string::npos);
  // Atomic replacement of an existing file.
  valsalva::core::write_file_atomic(dir.file("goa.csv"), "time_s,goa_cm2\n");
  EXPECT_EQ(valvetest::read_text(dir.file("goa.csv")), "time_s,goa_cm2\n");
  EXPECT_THROW(valsalva::core::write_file_atomic(dir.file("no/such/folder/x.csv"), "x"), std::runtime_error);
}
