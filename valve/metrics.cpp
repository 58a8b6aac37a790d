// GOA of a free edge, opening/closing times of a GOA history, stress invariants, and the output
// texts (JSON, CSV, SVG) of the valve measures.
#include "valve/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace valsalva::valve {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMmHg = 133.322e-6;  // MPa

double dot3(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Linear interpolation of the time at which the segment (t0, g0) -> (t1, g1) reaches `level`.
double crossing(double t0, double g0, double t1, double g1, double level) {
  if (g1 == g0) return t1;
  const double f = std::clamp((level - g0) / (g1 - g0), 0.0, 1.0);
  return t0 + f * (t1 - t0);
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.12g}", v);
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (static_cast<unsigned char>(c) < 0x20) o += fmt::format("\\u{:04x}", static_cast<int>(c));
    else o += c;
  }
  return o + "\"";
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

/// A "nice" tick step for a range (1, 2 or 5 x 10^k), about n ticks.
double tick_step(double range, int n) {
  if (!(range > 0)) return 1;
  const double raw = range / n, mag = std::pow(10.0, std::floor(std::log10(raw))), r = raw / mag;
  return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
}

}  // namespace

double polygon_area(std::span<const Point2> p) {
  const std::size_t n = p.size();
  if (n < 3) return 0;
  double a = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % n];
    a += u[0] * v[1] - v[0] * u[1];
  }
  return 0.5 * a;
}

std::vector<Point2> clip_to_wedge(std::span<const Point2> polygon, double half_angle) {
  std::vector<Point2> out(polygon.begin(), polygon.end());
  // Inward normals of the two half-planes through the origin: the edge at +half_angle keeps
  // n+ . p >= 0 with n+ = (sin, -cos); the one at -half_angle, n- = (sin, cos).
  const double s = std::sin(half_angle), c = std::cos(half_angle);
  for (const Point2 n : {Point2{s, -c}, Point2{s, c}}) {
    std::vector<Point2> in;
    in.swap(out);
    const std::size_t m = in.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Point2& a = in[i];
      const Point2& b = in[(i + 1) % m];
      const double da = n[0] * a[0] + n[1] * a[1], db = n[0] * b[0] + n[1] * b[1];
      if (da >= 0) out.push_back(a);
      if ((da >= 0) != (db >= 0)) {
        const double f = da / (da - db);
        out.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
      }
    }
  }
  return out;
}

std::vector<Point2> to_sector(std::span<const Point3> points, const Sector& sec) {
  const double an = std::sqrt(dot3(sec.axis, sec.axis));
  if (!(an > 0)) throw std::invalid_argument("valve sector: zero axis direction");
  const Point3 e = {sec.axis[0] / an, sec.axis[1] / an, sec.axis[2] / an};
  Point3 b = sec.bisector;
  const double be = dot3(b, e);
  for (int k = 0; k < 3; ++k) b[k] -= be * e[k];
  const double bn = std::sqrt(dot3(b, b));
  if (!(bn > 0)) throw std::invalid_argument("valve sector: the bisector is parallel to the axis");
  for (int k = 0; k < 3; ++k) b[k] /= bn;
  const Point3 y = {e[1] * b[2] - e[2] * b[1], e[2] * b[0] - e[0] * b[2], e[0] * b[1] - e[1] * b[0]};
  std::vector<Point2> out;
  out.reserve(points.size());
  for (const Point3& p : points) {
    const Point3 r = {p[0] - sec.point[0], p[1] - sec.point[1], p[2] - sec.point[2]};
    out.push_back({dot3(r, b), dot3(r, y)});
  }
  return out;
}

double goa_mm2(std::span<const Point3> free_edge, const Sector& sec) {
  if (free_edge.size() < 2) return 0;
  std::vector<Point2> poly = {{0, 0}};
  const auto pts = to_sector(free_edge, sec);
  poly.insert(poly.end(), pts.begin(), pts.end());
  const auto clipped = clip_to_wedge(poly, sec.half_angle_deg * kPi / 180);
  return sec.copies * std::fabs(polygon_area(clipped));
}

OpeningTimes opening_times(std::span<const double> t, std::span<const double> g, double f_lo, double f_hi,
                           double min_open, double window_s) {
  OpeningTimes r;
  const std::size_t n = std::min(t.size(), g.size());
  if (n == 0) return r;
  // Plateau: largest mean of the samples within +-window/2 of each sample (two pointers).
  {
    std::size_t lo = 0, hi = 0;
    double sum = 0, best = -1e300;
    const double half = 0.5 * window_s * (1 + 1e-9);  // samples on the window's edges count
    for (std::size_t i = 0; i < n; ++i) {
      while (hi < n && t[hi] <= t[i] + half) sum += g[hi++];
      while (t[lo] < t[i] - half) sum -= g[lo++];
      best = std::max(best, sum / static_cast<double>(hi - lo));
    }
    r.goa_plateau = best;
  }
  const std::size_t imax = static_cast<std::size_t>(std::max_element(g.begin(), g.begin() + n) - g.begin());
  r.goa_max = g[imax];
  // Its time: the first sample on the maximum's plateau (rounding makes a flat top's samples
  // differ in their last bits, and the largest of them is an arbitrary one).
  std::size_t ifirst = 0;
  while (g[ifirst] < r.goa_max * (1 - 1e-9)) ++ifirst;
  r.t_max = t[ifirst];
  // Regurgitant (minimum closing) area: smallest GOA from the maximum on.
  std::size_t imin = imax;
  for (std::size_t i = imax; i < n; ++i)
    if (g[i] < g[imin]) imin = i;
  r.regurgitant = g[imin];
  r.t_regurgitant = t[imin];
  if (!(r.goa_max > 0) || !(r.goa_max > min_open)) return r;  // never opened: no times

  const double base = *std::min_element(g.begin(), g.begin() + imax + 1);
  const double lo_open = base + f_lo * (r.goa_max - base), hi = f_hi * r.goa_max;
  // Opening starts: last sample at or below lo_open before the maximum, then its crossing.
  r.t_open = t[0];
  for (std::size_t i = imax; i-- > 0;)
    if (g[i] <= lo_open) {
      r.t_open = crossing(t[i], g[i], t[i + 1], g[i + 1], lo_open);
      break;
    }
  // Full opening: first sample at or above hi (before or at the maximum).
  for (std::size_t i = 0; i <= imax; ++i)
    if (g[i] >= hi) {
      r.t_full_open = i == 0 ? t[0] : crossing(t[i - 1], g[i - 1], t[i], g[i], hi);
      break;
    }
  // Closure starts: last sample at or above hi; NaN if the run ends still fully open.
  std::size_t ic = imax;
  for (std::size_t i = imax; i < n; ++i)
    if (g[i] >= hi) ic = i;
  if (ic + 1 < n) r.t_close_start = crossing(t[ic], g[ic], t[ic + 1], g[ic + 1], hi);
  // Full closure: first sample after that at or below the closing level. Not determined while the
  // valve is still closing at the end of the run (the smallest GOA is the last sample and the GOA
  // fell by more than FLO of the swing over the last window: a closed valve that merely creeps
  // has closed), nor when the swing is so small that the closing level lies above the opening one.
  const double lo_close = r.regurgitant + f_lo * (r.goa_max - r.regurgitant);
  bool still_closing = false;
  if (imin + 1 == n && g[imin] > 0) {
    std::size_t j = n - 1;
    while (j > 0 && t[j] > t[n - 1] - window_s) --j;
    still_closing = g[j] - g[n - 1] > f_lo * (r.goa_max - r.regurgitant);
  }
  const bool closed = lo_close < hi && !still_closing;
  for (std::size_t i = ic + 1; closed && i < n; ++i)
    if (g[i] <= lo_close) {
      r.t_closed = crossing(t[i - 1], g[i - 1], t[i], g[i], lo_close);
      break;
    }
  r.et = r.t_closed - r.t_open;
  r.rvot = r.t_full_open - r.t_open;
  r.rvct = r.t_closed - r.t_close_start;
  return r;
}

std::array<double, 3> principal_stresses(const double s[6]) {
  const double xx = s[0], yy = s[1], zz = s[2], xy = s[3], yz = s[4], zx = s[5];
  const double p1 = xy * xy + yz * yz + zx * zx;
  const double q = (xx + yy + zz) / 3;
  const double p2 = (xx - q) * (xx - q) + (yy - q) * (yy - q) + (zz - q) * (zz - q) + 2 * p1;
  std::array<double, 3> e;
  if (p2 <= 1e-30 * (q * q + 1e-300)) {
    e = {q, q, q};
  } else if (p1 == 0) {
    e = {xx, yy, zz};
    std::sort(e.begin(), e.end(), std::greater<double>());
  } else {
    // Eigenvalues of a symmetric 3x3 (Smith 1961): B = (A - q I) / p, det B = 2 cos(3 phi).
    const double p = std::sqrt(p2 / 6);
    const double b00 = (xx - q) / p, b11 = (yy - q) / p, b22 = (zz - q) / p, b01 = xy / p, b12 = yz / p,
                 b02 = zx / p;
    const double det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
    const double r = std::clamp(det / 2, -1.0, 1.0);
    const double phi = std::acos(r) / 3;
    const double e1 = q + 2 * p * std::cos(phi), e3 = q + 2 * p * std::cos(phi + 2 * kPi / 3);
    e = {e1, 3 * q - e1 - e3, e3};
  }
  return e;
}

double von_mises(const double s[6]) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

std::string metrics_json(const ValveMetrics& m) {
  const OpeningTimes& o = m.times;
  auto ms = [](double s) { return s * 1e3; };
  auto peak = [](const StressPeak& p) {
    return fmt::format("{{\"value_mpa\": {}, \"element\": {}, \"time_s\": {}}}", json_number(p.value), p.element,
                       json_number(p.time));
  };
  auto point = [](const PointStress& p) {
    return fmt::format("{{\"time_s\": {}, \"von_mises_mpa\": {}, \"max_principal_mpa\": {}}}", json_number(p.time),
                       json_number(p.von_mises), json_number(p.max_principal));
  };
  std::string j = "{\n";
  j += fmt::format("  \"goa_max_cm2\": {},\n  \"t_goa_max_s\": {},\n", json_number(o.goa_max), json_number(o.t_max));
  j += fmt::format("  \"goa_plateau_cm2\": {},\n", json_number(o.goa_plateau));
  j += fmt::format("  \"regurgitant_area_cm2\": {},\n  \"t_regurgitant_s\": {},\n", json_number(o.regurgitant),
                   json_number(o.t_regurgitant));
  j += fmt::format("  \"et_ms\": {},\n  \"rvot_ms\": {},\n  \"rvct_ms\": {},\n", json_number(ms(o.et)),
                   json_number(ms(o.rvot)), json_number(ms(o.rvct)));
  j += fmt::format(
      "  \"events_s\": {{\"opening_starts\": {}, \"full_opening\": {}, \"closure_starts\": {}, \"full_closure\": {}}},\n",
      json_number(o.t_open), json_number(o.t_full_open), json_number(o.t_close_start), json_number(o.t_closed));
  j += fmt::format("  \"thresholds\": {{\"f_lo\": {}, \"f_hi\": {}, \"min_open_cm2\": {}}},\n", json_number(m.f_lo),
                   json_number(m.f_hi), json_number(m.min_open));
  j += "  \"stress\": {\n";
  j += fmt::format("    \"max_principal\": {},\n    \"von_mises\": {},\n", peak(m.max_principal), peak(m.von_mises));
  j += fmt::format("    \"at_max_opening\": {{\"max_principal\": {}, \"von_mises\": {}}},\n",
                   peak(m.max_principal_at_opening), peak(m.von_mises_at_opening));
  j += fmt::format("    \"at_closure\": {{\"max_principal\": {}, \"von_mises\": {}}}", peak(m.max_principal_at_closure),
                   peak(m.von_mises_at_closure));
  for (const CriticalPoint& c : m.critical)
    j += fmt::format(",\n    {}: {{\"element\": {}, \"at_max_opening\": {}, \"at_closure\": {}}}", json_string(c.name),
                     c.element, point(c.at_max_opening), point(c.at_closure));
  j += "\n  },\n";
  j += fmt::format("  \"samples\": {},\n  \"end_time_s\": {},\n  \"run_status\": {},\n  \"run_message\": {},\n",
                   m.samples, json_number(m.end_time), m.run_status, json_string(m.run_message));
  j += fmt::format("  \"complete\": {}\n}}\n", m.complete ? "true" : "false");
  return j;
}

std::string goa_csv(std::span<const double> t, std::span<const double> g) {
  std::string s = "time_s,goa_cm2\n";
  const std::size_t n = std::min(t.size(), g.size());
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("{:.9g},{:.9g}\n", t[i], g[i]);
  return s;
}

std::string goa_svg(std::span<const double> t, std::span<const double> g, const std::vector<Trace>& pressures,
                    const std::string& title, const OpeningTimes& times) {
  const double W = 760, H = 420, L = 70, R = 70, T = 40, B = 50;
  const double pw = W - L - R, ph = H - T - B;
  const std::size_t n = std::min(t.size(), g.size());
  // The time axis spans the samples (a short run is not squeezed into the whole beat).
  double t0 = n ? t[0] : 0, t1 = n ? t[n - 1] : 0;
  if (!n)
    for (const auto& p : pressures)
      if (!p.t.empty()) t0 = std::min(t0, p.t.front()), t1 = std::max(t1, p.t.back());
  if (!(t1 > t0)) t1 = t0 + 1;
  double gmax = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(g[i])) gmax = std::max(gmax, g[i]);
  if (!(gmax > 0)) gmax = 1;
  const double gstep = tick_step(gmax, 5);
  gmax = std::ceil(gmax / gstep) * gstep;
  double pmax = 0;
  for (const auto& p : pressures)
    for (std::size_t i = 0; i < p.t.size(); ++i)
      if (p.t[i] >= t0 && p.t[i] <= t1) pmax = std::max(pmax, p.value[i] / kMmHg);
  if (!(pmax > 0)) pmax = 1;
  const double pstep = tick_step(pmax, 5);
  pmax = std::ceil(pmax / pstep) * pstep;
  auto X = [&](double tt) { return L + pw * (tt - t0) / (t1 - t0); };
  auto YG = [&](double v) { return T + ph * (1 - v / gmax); };
  auto YP = [&](double v) { return T + ph * (1 - v / pmax); };

  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n",
      W, H);
  s += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"white\"/>\n", W, H);
  s += fmt::format("<text x=\"{}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n", W / 2,
                   xml_escape(title));
  s += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", L, T, pw, ph);
  // Axes and ticks.
  const double tstep = tick_step(t1 - t0, 8);
  for (double tt = std::ceil(t0 / tstep) * tstep; tt <= t1 + 1e-12; tt += tstep)
    s += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"black\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
        X(tt), T + ph, T + ph + 5, T + ph + 18, std::round(tt / tstep) * tstep);
  for (double v = 0; v <= gmax + 1e-12; v += gstep)
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#2060c0\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\" fill=\"#2060c0\">{5:g}</text>\n",
        L - 5, YG(v), L, L - 8, YG(v) + 4, v);
  for (double v = 0; v <= pmax + 1e-12; v += pstep)
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"black\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"start\">{5:g}</text>\n",
        L + pw, YP(v), L + pw + 5, L + pw + 8, YP(v) + 4, v);
  s += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">time (s)</text>\n", L + pw / 2, H - 12);
  s += fmt::format(
      "<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" fill=\"#2060c0\" transform=\"rotate(-90 18 {0})\">GOA "
      "(cm&#178;)</text>\n",
      T + ph / 2);
  s += fmt::format(
      "<text x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" transform=\"rotate(90 {0} {1})\">pressure (mmHg)</text>\n",
      W - 18, T + ph / 2);
  // Pressures (thin, grey and black), then GOA (thick, blue) on top.
  const char* colours[] = {"#a0a0a0", "#303030", "#808080"};
  for (std::size_t k = 0; k < pressures.size(); ++k) {
    const Trace& p = pressures[k];
    std::string pts;
    for (std::size_t i = 0; i < p.t.size(); ++i)
      if (p.t[i] >= t0 && p.t[i] <= t1) pts += fmt::format("{:.1f},{:.1f} ", X(p.t[i]), YP(p.value[i] / kMmHg));
    s += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\" points=\"{}\"/>\n", colours[k % 3], pts);
    s += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"1.2\"/>"
        "<text x=\"{4}\" y=\"{5}\">{6}</text>\n",
        L + 10, T + 14 + 16 * (k + 1), L + 34, colours[k % 3], L + 40, T + 18 + 16 * (k + 1), xml_escape(p.label));
  }
  std::string pts;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(g[i])) pts += fmt::format("{:.1f},{:.1f} ", X(t[i]), YG(g[i]));
  s += fmt::format("<polyline fill=\"none\" stroke=\"#2060c0\" stroke-width=\"2.5\" points=\"{}\"/>\n", pts);
  s += fmt::format(
      "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"#2060c0\" stroke-width=\"2.5\"/>"
      "<text x=\"{3}\" y=\"{4}\">GOA</text>\n",
      L + 10, T + 14, L + 34, L + 40, T + 18);
  if (std::isfinite(times.t_max) && std::isfinite(times.goa_max))
    s += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"#2060c0\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"#2060c0\">max {:.3g} cm&#178; at {:.3g} s</text>\n",
        X(times.t_max), YG(times.goa_max), X(times.t_max) + 8, YG(times.goa_max) - 6, times.goa_max, times.t_max);
  s += "</svg>\n";
  return s;
}

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write", tmp));
    f << text;
    f.flush();
    if (!f) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot replace: {}", path, ec.message()));
  }
}

}  // namespace valsalva::valve
