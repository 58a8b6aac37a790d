// Camera noise of a recording as AR(1) (σ, ρ), its effective sample count, and the window statistic z.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

namespace valsalva::diagnosis {

/// Noise model e_t = ρ e_{t-1} + sqrt(1 - ρ²) σ w_t (w white, unit variance): stationary standard
/// deviation σ, lag-1 (one frame) correlation ρ. Samples are placed on the frame grid of the median
/// time step; missing rows are holes in that grid, and a statistic only uses pairs of samples both
/// present (a gap is never taken for one frame).
struct Noise {
  double sigma = std::numeric_limits<double>::quiet_NaN();
  double rho = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;  ///< samples used
  bool model_free = false;  ///< from the recording alone (noise_of_recording), else from a residual
};

/// From the residual e (recording - model) at times t: σ the standard deviation about the mean, ρ
/// the lag-1 autocorrelation over pairs one frame apart. A mismatch in e inflates both: use this
/// after a fit, to compare the residual with the noise.
Noise noise_of_residual(std::span<const double> t, std::span<const double> e);

/// From the recording g alone, without a model: the variogram of the lag-k third differences
/// d_k(t) = g(t) - 3 g(t+k) + 3 g(t+2k) - g(t+3k), k = 1..6 frames, which cancel the curve's
/// slope and curvature (second differences leave k² g'', which biased σ by +6 % on a beat's
/// opening and closing). For AR(1) noise E[d_k²] = σ² Σ_i Σ_j a_i a_j ρ^(k|i-j|), a = (1,-3,3,-1).
/// Each E[d_k²] is estimated robustly, median(d_k²) / 0.4549 (the median of χ²₁), so that the
/// frames at the corners of the opening and closing (where the curve's jerk is not small) do not
/// count; ρ is the grid value (step 0.001) that fits the six log-variances best, σ² then in closed
/// form. A mismatch of the model does not enter: this is the noise to locate one with.
Noise noise_of_recording(std::span<const double> t, std::span<const double> g);

/// Number of independent samples with the same variance of the mean as n consecutive AR(1) samples:
/// Var(mean) = σ²/n_eff, n_eff = n² / (n + 2 Σ_{k=1}^{n-1} (n-k) ρ^k) (exact for finite n); it
/// tends to n (1 - ρ)/(1 + ρ) for n ≫ 1/(1 - ρ).
double effective_samples(std::size_t n, double rho);

/// The window statistic: z = mean(e[i0..i1)) / (σ / sqrt(n_eff)), n_eff of the i1 - i0 samples.
/// Standard normal when e is the noise alone; its sign says whether the recording lies above (> 0)
/// or below the model. NaN for an empty window.
double window_z(std::span<const double> e, std::size_t i0, std::size_t i1, const Noise& noise);

}  // namespace valsalva::diagnosis
