// Cardiac phases of a recording, the residual's z in each, and the clinical timings model vs recording.
#include "diagnosis/windows.hpp"

#include <algorithm>
#include <cmath>

namespace valsalva::diagnosis {

std::vector<Window> cardiac_phases(const valve::OpeningTimes& ev, double t_first, double t_last) {
  std::vector<Window> w;
  auto add = [&](const char* name, double a, double b) {
    if (b > a) w.push_back({name, a, b});
  };
  if (std::isnan(ev.t_open) || std::isnan(ev.t_full_open)) {
    add("closed", t_first, t_last);
    return w;
  }
  const double close_start = std::isnan(ev.t_close_start) ? t_last : ev.t_close_start;
  const double closed = std::isnan(ev.t_closed) ? t_last : ev.t_closed;
  add("before opening", t_first, ev.t_open);
  add("rapid opening", ev.t_open, ev.t_full_open);
  add("plateau", ev.t_full_open, close_start);
  add("rapid closing", close_start, closed);
  add("closed", closed, t_last);
  return w;
}

std::vector<double> model_at(std::span<const double> tm, std::span<const double> gm, std::span<const double> t) {
  std::vector<double> out(t.size(), valve::kNoValue);
  const std::size_t n = std::min(tm.size(), gm.size());
  if (n == 0) return out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < tm[0] || t[i] > tm[n - 1]) continue;
    const auto hi = static_cast<std::size_t>(
        std::upper_bound(tm.begin(), tm.begin() + static_cast<std::ptrdiff_t>(n), t[i]) - tm.begin());
    if (hi >= n) {
      out[i] = gm[n - 1];
      continue;
    }
    const std::size_t lo = hi - 1;
    const double f = (t[i] - tm[lo]) / (tm[hi] - tm[lo]);
    out[i] = gm[lo] + f * (gm[hi] - gm[lo]);
  }
  return out;
}

std::vector<Timing> compare_timings(const valve::OpeningTimes& m, const valve::OpeningTimes& r) {
  return {{"opening", m.t_open, r.t_open},
          {"full opening", m.t_full_open, r.t_full_open},
          {"closure start", m.t_close_start, r.t_close_start},
          {"closure", m.t_closed, r.t_closed},
          {"ET", m.et, r.et},
          {"RVOT", m.rvot, r.rvot},
          {"RVCT", m.rvct, r.rvct}};
}

Location locate_mismatch(std::span<const double> t_rec, std::span<const double> g_rec, std::span<const double> t_model,
                         std::span<const double> g_model, const Noise& noise, double threshold) {
  Location loc;
  loc.noise = noise;
  const std::size_t n = std::min(t_rec.size(), g_rec.size());
  if (n < 2) return loc;
  loc.recording_events = valve::opening_times(t_rec.first(n), g_rec.first(n));
  loc.model_events = valve::opening_times(t_model, g_model);
  loc.timings = compare_timings(loc.model_events, loc.recording_events);
  const std::vector<double> m = model_at(t_model, g_model, t_rec.first(n));
  loc.phases = cardiac_phases(loc.recording_events, t_rec[0], t_rec[n - 1]);
  std::vector<double> e;
  for (std::size_t p = 0; p < loc.phases.size(); ++p) {
    Window& w = loc.phases[p];
    const bool last = p + 1 == loc.phases.size();
    e.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (t_rec[i] >= w.t0 && (t_rec[i] < w.t1 || (last && t_rec[i] <= w.t1)) && !std::isnan(m[i]))
        e.push_back(g_rec[i] - m[i]);
    w.samples = e.size();
    if (e.empty()) continue;
    double sum = 0;
    for (double v : e) sum += v;
    w.mean_residual = sum / static_cast<double>(e.size());
    w.z = window_z(e, 0, e.size(), noise);
  }
  for (const Window& w : loc.phases)
    if (std::abs(w.z) > threshold) loc.flagged.push_back(w);
  std::stable_sort(loc.flagged.begin(), loc.flagged.end(),
                   [](const Window& a, const Window& b) { return std::abs(a.z) > std::abs(b.z); });
  return loc;
}

}  // namespace valsalva::diagnosis
