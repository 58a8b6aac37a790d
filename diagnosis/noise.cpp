// AR(1) noise estimates (from a residual, or model-free from the recording's third differences) and z.
#include "diagnosis/noise.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace valsalva::diagnosis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The samples on the frame grid of the median time step (NaN where a row is missing).
std::vector<double> on_frame_grid(std::span<const double> t, std::span<const double> v) {
  const std::size_t n = std::min(t.size(), v.size());
  if (n < 2) return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)};
  std::vector<double> dt(n - 1);
  for (std::size_t i = 1; i < n; ++i) dt[i - 1] = t[i] - t[i - 1];
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const double frame = dt[dt.size() / 2];
  const auto frames = static_cast<std::size_t>(std::llround((t[n - 1] - t[0]) / frame));
  std::vector<double> grid(frames + 1, kNaN);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(std::llround((t[i] - t[0]) / frame));
    if (k < grid.size()) grid[k] = v[i];
  }
  return grid;
}

/// The third difference's weights and E[d_k²]/σ² for AR(1) noise: Σ_i Σ_j a_i a_j ρ^(k|i-j|).
constexpr double kA[4] = {1, -3, 3, -1};
double third_difference_variance(int k, double rho) {
  double v = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) v += kA[i] * kA[j] * std::pow(rho, k * std::abs(i - j));
  return v;
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

Noise noise_of_residual(std::span<const double> t, std::span<const double> e) {
  const std::vector<double> g = on_frame_grid(t, e);
  double sum = 0;
  std::size_t n = 0;
  for (double v : g)
    if (!std::isnan(v)) sum += v, ++n;
  Noise out;
  out.samples = n;
  if (n < 3) return out;
  const double mean = sum / static_cast<double>(n);
  double var = 0, cov = 0;
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (std::isnan(g[i])) continue;
    var += (g[i] - mean) * (g[i] - mean);
    if (i > 0 && !std::isnan(g[i - 1])) cov += (g[i] - mean) * (g[i - 1] - mean), ++pairs;
  }
  out.sigma = std::sqrt(var / static_cast<double>(n - 1));
  // Lag-1 autocorrelation: the mean lagged product over the mean square (pairs and samples differ
  // in number where rows are missing).
  if (pairs > 0 && var > 0) out.rho = (cov / static_cast<double>(pairs)) / (var / static_cast<double>(n));
  return out;
}

Noise noise_of_recording(std::span<const double> t, std::span<const double> g) {
  constexpr int kLags = 6;
  constexpr double kMedianChi2 = 0.454936423119572;  // median of χ² with one degree of freedom
  const std::vector<double> x = on_frame_grid(t, g);
  Noise out;
  out.model_free = true;
  double logv[kLags];
  for (int k = 1; k <= kLags; ++k) {
    std::vector<double> d2;
    const auto ku = static_cast<std::size_t>(k);
    for (std::size_t i = 0; i + 3 * ku < x.size(); ++i) {
      const double s = x[i] - 3 * x[i + ku] + 3 * x[i + 2 * ku] - x[i + 3 * ku];
      if (!std::isnan(s)) d2.push_back(s * s);
    }
    if (d2.size() < 10) return out;
    if (k == 1) out.samples = d2.size();
    const double v = median(std::move(d2)) / kMedianChi2;
    if (!(v > 0)) return out;  // a constant (or coarsely quantised) recording: no noise to measure
    logv[k - 1] = std::log(v);
  }
  // log E[d_k²] = log σ² + log c_k(ρ): for each ρ the best log σ² is the mean difference.
  double best = std::numeric_limits<double>::infinity();
  for (int i = -990; i <= 995; ++i) {
    const double rho = i * 1e-3;
    double lc[kLags], shift = 0;
    for (int k = 1; k <= kLags; ++k) shift += logv[k - 1] - (lc[k - 1] = std::log(third_difference_variance(k, rho)));
    shift /= kLags;
    double r = 0;
    for (int k = 0; k < kLags; ++k) r += (logv[k] - lc[k] - shift) * (logv[k] - lc[k] - shift);
    if (r < best) best = r, out.rho = rho, out.sigma = std::exp(0.5 * shift);
  }
  return out;
}

double effective_samples(std::size_t n, double rho) {
  if (n == 0) return 0;
  const double nd = static_cast<double>(n);
  if (rho == 0) return nd;
  // Σ_{k=1}^{n-1} (n-k) ρ^k = ρ (n (1-ρ) - (1-ρ^n)) / (1-ρ)²
  const double r = std::clamp(rho, -0.999999, 0.999999);
  const double s = r * (nd * (1 - r) - (1 - std::pow(r, nd))) / ((1 - r) * (1 - r));
  return nd * nd / (nd + 2 * s);
}

double window_z(std::span<const double> e, std::size_t i0, std::size_t i1, const Noise& noise) {
  i1 = std::min(i1, e.size());
  if (i1 <= i0) return kNaN;
  double sum = 0;
  for (std::size_t i = i0; i < i1; ++i) sum += e[i];
  const std::size_t n = i1 - i0;
  return sum / static_cast<double>(n) / (noise.sigma / std::sqrt(effective_samples(n, noise.rho)));
}

}  // namespace valsalva::diagnosis
