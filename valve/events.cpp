// Opening and closing events of a GOA history: the plateau, the diastolic baseline, the threshold
// crossings and the gradient check (rules in events.hpp and docs/valve.md).
#include "valve/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace valsalva::valve {
namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

/// Linear interpolation of the time at which the segment (t0, g0) -> (t1, g1) reaches `level`.
double crossing(double t0, double g0, double t1, double g1, double level) {
  if (g1 == g0) return t1;
  const double f = std::clamp((level - g0) / (g1 - g0), 0.0, 1.0);
  return t0 + f * (t1 - t0);
}

/// Centred moving mean of the samples within +-window/2 of each sample (two pointers).
std::vector<double> moving_mean(std::span<const double> t, std::span<const double> g, double window) {
  const std::size_t n = g.size();
  std::vector<double> m(n);
  std::size_t lo = 0, hi = 0;
  double sum = 0;
  const double half = 0.5 * window * (1 + 1e-9);  // samples on the window's edges count
  for (std::size_t i = 0; i < n; ++i) {
    while (hi < n && t[hi] <= t[i] + half) sum += g[hi++];
    while (t[lo] < t[i] - half) sum -= g[lo++];
    m[i] = sum / static_cast<double>(hi - lo);
  }
  return m;
}

/// Median of g over the samples with a <= t <= b (NaN if none).
double median_between(std::span<const double> t, std::span<const double> g, double a, double b) {
  std::vector<double> v;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (t[i] >= a && t[i] <= b) v.push_back(g[i]);
  if (v.empty()) return kNoValue;
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double upper = v[h];
  if (v.size() % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + h));
}

struct Events {
  double open = kNoValue, full = kNoValue, close_start = kNoValue, closed = kNoValue;
};

/// The crossings of the levels `lo` < `hi` around the peak `ipk`; the opening not before `floor`
/// (NaN: no floor). Full closure only if `closable` and the valve is not still closing at the end
/// (the smallest GOA after the peak is the last sample and the GOA fell by more than f_lo of the
/// swing over the last window: a closed valve that merely creeps has closed).
Events find_events(std::span<const double> t, std::span<const double> g, std::size_t ipk, double lo, double hi,
                   double floor, bool closable, double fall_limit, double window) {
  const std::size_t n = g.size();
  Events e;
  std::size_t io = 0;
  e.open = t[0];
  for (std::size_t i = ipk; i-- > 0;)
    if (g[i] <= lo) {
      e.open = crossing(t[i], g[i], t[i + 1], g[i + 1], lo);
      io = i;
      break;
    }
  if (floor > e.open) {
    e.open = floor;
    while (io + 1 < n && t[io + 1] <= floor) ++io;
  }
  for (std::size_t i = io; i < n; ++i)
    if (g[i] >= hi) {
      e.full = i == 0 ? t[0] : std::max(e.open, crossing(t[i - 1], g[i - 1], t[i], g[i], hi));
      break;
    }
  const std::size_t imin = static_cast<std::size_t>(std::min_element(g.begin() + ipk, g.end()) - g.begin());
  if (imin + 1 == n && g[imin] > 0) {
    std::size_t j = n - 1;
    while (j > 0 && t[j] > t[n - 1] - window) --j;
    if (g[j] - g[n - 1] > fall_limit) closable = false;
  }
  std::size_t ic = n;
  for (std::size_t i = ipk + 1; closable && i < n; ++i)
    if (g[i] <= lo) {
      e.closed = crossing(t[i - 1], g[i - 1], t[i], g[i], lo);
      ic = i;
      break;
    }
  std::size_t is = kNone;
  for (std::size_t i = ipk; i < ic; ++i)
    if (g[i] >= hi) is = i;
  if (is != kNone && is + 1 < n) e.close_start = crossing(t[is], g[is], t[is + 1], g[is + 1], hi);
  return e;
}

}  // namespace

OpeningTimes opening_times(std::span<const double> t, std::span<const double> goa, double f_lo, double f_hi,
                           double min_open, double window_s, std::span<const double> gradient) {
  OpeningTimes r;
  const std::size_t n = std::min(t.size(), goa.size());
  if (n == 0) return r;
  t = t.first(n);
  const std::span<const double> g = goa.first(n);
  const std::vector<double> mean = moving_mean(t, g, window_s);
  const std::size_t ipk = static_cast<std::size_t>(std::max_element(mean.begin(), mean.end()) - mean.begin());
  const double top = mean[ipk];
  r.goa_plateau = top;
  r.goa_max = *std::max_element(g.begin(), g.end());
  // Its time: the first sample on the maximum's plateau (rounding makes a flat top's samples
  // differ in their last bits, and the largest of them is an arbitrary one).
  std::size_t ifirst = 0;
  while (ifirst + 1 < n && g[ifirst] < r.goa_max * (1 - 1e-9)) ++ifirst;  // bounded: all-negative or NaN input
  r.t_max = t[ifirst];
  if (!(r.goa_max > 0) || !(r.goa_max > min_open)) return r;  // never opened: no times
  r.t_regurgitant = t[static_cast<std::size_t>(std::min_element(g.begin() + ipk, g.end()) - g.begin())];

  // The gradient's last upward zero crossing before the peak (t[0] if positive from the start).
  if (gradient.size() >= n) {
    for (std::size_t i = ipk; i > 0 && !std::isfinite(r.t_gradient_positive); --i)
      if (gradient[i - 1] <= 0 && gradient[i] > 0)
        r.t_gradient_positive = crossing(t[i - 1], gradient[i - 1], t[i], gradient[i], 0);
    if (!std::isfinite(r.t_gradient_positive) && gradient[0] > 0) r.t_gradient_positive = t[0];
  }
  auto level = [&](double base, double f) { return base + f * (top - base); };
  // First pass: the lowest window means before and after the peak as the two baselines, to find
  // the plateaus. The closing level must lie below the full-opening one, else the valve has not
  // closed (a run that ends just after the closure began, a little below FHI).
  const double b_open = *std::min_element(mean.begin(), mean.begin() + ipk + 1);
  const double b_close = *std::min_element(mean.begin() + ipk, mean.end());
  const bool can_close = level(b_close, f_lo) < level(b_open, f_hi);
  const Events e1 = find_events(t, g, ipk, level(b_open, f_lo), level(b_open, f_hi), kNoValue, can_close,
                                f_lo * (top - b_close), window_s);
  const Events e1c = find_events(t, g, ipk, level(b_close, f_lo), level(b_close, f_hi), kNoValue, can_close,
                                 f_lo * (top - b_close), window_s);
  // The baseline: the post-closure plateau if it is long enough, else the pre-opening one.
  if (std::isfinite(e1c.closed) && t[n - 1] - e1c.closed >= window_s) {
    r.baseline = median_between(t, g, e1c.closed, t[n - 1]);
    r.baseline_after_closure = true;
    r.regurgitant = r.baseline;
  } else {
    r.baseline = median_between(t, g, t[0], e1.open);
  }
  if (!(top > r.baseline)) return r;  // no swing above the closed level: no times
  const double lo = level(r.baseline, f_lo), hi = level(r.baseline, f_hi);
  const Events goa_only = find_events(t, g, ipk, lo, hi, kNoValue, true, f_lo * (top - r.baseline), window_s);
  const Events e = find_events(t, g, ipk, lo, hi, r.t_gradient_positive, true, f_lo * (top - r.baseline), window_s);
  r.t_goa_rise = goa_only.open;
  r.t_open = e.open;
  r.t_full_open = e.full;
  r.t_close_start = e.close_start;
  r.t_closed = e.closed;
  r.et = r.t_closed - r.t_open;
  r.rvot = r.t_full_open - r.t_open;
  r.rvct = r.t_closed - r.t_close_start;
  return r;
}

}  // namespace valsalva::valve
