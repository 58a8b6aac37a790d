// Opening and closing events on synthetic GOA(t) curves with a known diastolic baseline: exact on
// clean piecewise-linear curves, within a stated bound under camera-like noise (AR(1), 2 % of the
// maximum, 1 kHz, quantised to 0.005 cm^2), and kept out of diastole by the pressure gradient.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "valve/events.hpp"

using namespace valsalva::valve;

namespace {

/// A beat of GOA (cm^2) every 1 ms over 857 ms: `base` until r0, linear to `top` at r1, held to
/// f0, linear back to `base` at f1, held (times in ms, integers: the corners are samples).
struct Beat {
  double base, top;
  int r0, r1, f0, f1;
  double at(int ms) const {
    if (ms <= r0) return base;
    if (ms <= r1) return base + (top - base) * (ms - r0) / (r1 - r0);
    if (ms <= f0) return top;
    if (ms <= f1) return top - (top - base) * (ms - f0) / (f1 - f0);
    return base;
  }
  // The exact events of the definitions (levels base + f (top - base)), in s.
  double open(double f) const { return 1e-3 * (r0 + f * (r1 - r0)); }
  double close(double f) const { return 1e-3 * (f0 + (1 - f) * (f1 - f0)); }
};

/// AR(1) noise e_k = phi e_(k-1) + sqrt(1 - phi^2) sigma w_k (stationary, standard deviation sigma;
/// w normal by Box-Muller from mt19937_64, whose sequence the standard fixes).
std::vector<double> ar1(std::size_t n, double sigma, double phi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0; };
  std::vector<double> e(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * std::numbers::pi * uniform());
    e[k] = k == 0 ? sigma * w : phi * e[k - 1] + std::sqrt(1 - phi * phi) * sigma * w;
  }
  return e;
}

struct Samples {
  std::vector<double> t, g;
};

/// The beat to `end_ms`, with camera-like noise (sigma = 0, no noise) quantised to `q` cm^2.
Samples sample(const Beat& b, int end_ms, double sigma, double phi, std::uint64_t seed, double q) {
  Samples s;
  const auto e = ar1(static_cast<std::size_t>(end_ms) + 1, sigma, phi, seed);
  for (int ms = 0; ms <= end_ms; ++ms) {
    double v = b.at(ms) + (sigma > 0 ? e[ms] : 0);
    if (q > 0) v = q * std::round(v / q);
    s.t.push_back(1e-3 * ms);
    s.g.push_back(v);
  }
  return s;
}

// A healthy valve as the camera sees it (thesis Table 4.2: GOA 6.03 cm^2, RVOT 60, RVCT 72 ms,
// a small closed orifice) and a stenotic one (patient 1: GOA 0.74, regurgitant 0.19 cm^2, slow).
const Beat kHealthy{0.3, 6.0, 100, 160, 330, 400};
const Beat kStenotic{0.19, 0.74, 100, 200, 420, 540};

}  // namespace

TEST(ValveEvents, CleanCurvesGiveTheExactEvents) {
  for (const Beat& b : {kHealthy, kStenotic}) {
    const Samples s = sample(b, 857, 0, 0, 1, 0);
    const auto r = opening_times(s.t, s.g, 0.05, 0.90);
    EXPECT_NEAR(r.baseline, b.base, 1e-12);
    EXPECT_TRUE(r.baseline_after_closure);
    EXPECT_NEAR(r.regurgitant, b.base, 1e-12);
    EXPECT_NEAR(r.goa_plateau, b.top, 1e-12);
    EXPECT_NEAR(r.t_open, b.open(0.05), 1e-9);
    EXPECT_NEAR(r.t_full_open, b.open(0.90), 1e-9);
    EXPECT_NEAR(r.t_close_start, b.close(0.90), 1e-9);
    EXPECT_NEAR(r.t_closed, b.close(0.05), 1e-9);
    EXPECT_NEAR(r.et, b.close(0.05) - b.open(0.05), 1e-9);
  }
}

// Noise: sigma = 2 % of the maximum, AR(1) with phi = 0.8 (a correlation time of 4.5 frames) or
// white (phi = 0), quantised to 0.005 cm^2; 20 seeds each.
// Bound on an event: 2 frames + 6 sigma / slope (slope of the ramp it lies on). A crossing moves
// by the noise at it over the slope: |e| < 4 sigma at the few samples where the ramp passes the
// level (a 4-sigma excursion has probability 6e-5 per sample); the level moves with the plateau
// (the largest 20 ms mean: its noise is 0.65 sigma for phi = 0.8, and the largest of about 10
// independent windows on the plateau lies within 3 x 0.65 sigma: under 2 sigma), and the
// baseline by less (below). The frames cover the linear interpolation between samples.
// Baseline: the median of the post-closure plateau (n = 317 samples; n (1 - phi)/(1 + phi) = 35
// independent): its standard error is 1.2533 sigma / sqrt(35) = 0.21 sigma; bound 4 x that plus
// half a quantum. The smallest GOA (the old rule for the regurgitant area) lies about 3 sigma below
// the baseline, outside the bound: the check can fail.
TEST(ValveEvents, NoisyCurvesGiveTheEventsWithinTheNoiseBound) {
  for (const Beat& b : {kHealthy, kStenotic}) {
    const double sigma = 0.02 * b.top;
    const double up = (b.top - b.base) / (b.r1 - b.r0), down = (b.top - b.base) / (b.f1 - b.f0);  // cm^2/ms
    const double tol_up = 1e-3 * (2 + 6 * sigma / up), tol_down = 1e-3 * (2 + 6 * sigma / down);
    for (double phi : {0.8, 0.0}) {
      const double tol_base = 4 * 1.2533 * sigma * std::sqrt((1 + phi) / ((1 - phi) * 317)) + 0.0025;
      double worst = 0;
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Samples s = sample(b, 857, sigma, phi, seed, 0.005);
        const auto r = opening_times(s.t, s.g, 0.05, 0.90, 0.05);
        const std::string what = "top " + std::to_string(b.top) + ", phi " + std::to_string(phi) + ", seed " +
                                 std::to_string(seed);
        ASSERT_TRUE(r.baseline_after_closure) << what;
        EXPECT_NEAR(r.regurgitant, b.base, tol_base) << what;
        EXPECT_NEAR(r.t_open, b.open(0.05), tol_up) << what;
        EXPECT_NEAR(r.t_full_open, b.open(0.90), tol_up) << what;
        EXPECT_NEAR(r.t_close_start, b.close(0.90), tol_down) << what;
        EXPECT_NEAR(r.t_closed, b.close(0.05), tol_down) << what;
        EXPECT_NEAR(r.et, b.close(0.05) - b.open(0.05), tol_up + tol_down) << what;
        const double smallest = *std::min_element(s.g.begin() + 540, s.g.end());
        worst = std::max(worst, b.base - smallest);
      }
      EXPECT_GT(worst, tol_base) << "the smallest GOA is within the baseline's bound: the test cannot fail";
    }
  }
}

// A run that ends before closure (a C1 search to the maximum): the baseline is the pre-opening
// plateau's median (100 samples: standard error 1.2533 sigma sqrt(9/100) = 0.38 sigma, bound 4 x
// that plus half a quantum), there is no regurgitant area, and the opening is as above.
TEST(ValveEvents, RunEndingBeforeClosureUsesThePreOpeningPlateau) {
  for (const Beat& b : {kHealthy, kStenotic}) {
    const double sigma = 0.02 * b.top, up = (b.top - b.base) / (b.r1 - b.r0);
    const Samples s = sample(b, 320, sigma, 0.8, 7, 0.005);
    const auto r = opening_times(s.t, s.g, 0.05, 0.90, 0.05);
    EXPECT_FALSE(r.baseline_after_closure);
    EXPECT_NEAR(r.baseline, b.base, 4 * 0.38 * sigma + 0.0025);
    EXPECT_TRUE(std::isnan(r.regurgitant));
    EXPECT_TRUE(std::isnan(r.t_closed));
    EXPECT_NEAR(r.t_open, b.open(0.05), 1e-3 * (2 + 6 * sigma / up));
  }
}

// Patient 1 as the dry model gives it (shells, docs/valve.md): the GOA rises from its diastolic
// level while LVP < AP (the back-pressure on the leaflet falls as the ventricle's pressure
// rises), reaching 45 % of its swing when the gradient turns positive. The GOA alone puts the opening in diastole;
// with the gradient the opening starts where LVP - AP turns positive.
TEST(ValveEvents, GradientKeepsTheOpeningOutOfDiastole) {
  // GOA (cm^2): 0.05 to 40 ms, 0.20 at 106 ms, 0.39 at 270 ms, held to 300, 0.05 at 570, held.
  auto goa = [](double ms) {
    if (ms <= 40) return 0.05;
    if (ms <= 106) return 0.05 + 0.15 * (ms - 40) / 66;
    if (ms <= 270) return 0.20 + 0.19 * (ms - 106) / 164;
    if (ms <= 300) return 0.39;
    if (ms <= 570) return 0.39 - 0.34 * (ms - 300) / 270;
    return 0.05;
  };
  std::vector<double> t, g, grad, late, early;
  for (int ms = 0; ms <= 857; ++ms) {
    t.push_back(1e-3 * ms);
    g.push_back(goa(ms));
    grad.push_back((ms - 106.3) * (505 - ms));  // LVP - AP > 0 from 106.3 to 505 ms (a parabola)
    late.push_back(-1.0);                        // never positive: no check
    early.push_back(1.0);                        // positive from the start: no constraint
  }
  const double lo = 0.05 + 0.05 * 0.34, hi = 0.05 + 0.9 * 0.34;
  const double t_rise = 1e-3 * (40 + (lo - 0.05) / 0.15 * 66), t_full = 1e-3 * (106 + (hi - 0.20) / 0.19 * 164);
  const auto alone = opening_times(t, g);
  EXPECT_NEAR(alone.t_open, t_rise, 1e-9);  // 47.5 ms: diastole
  EXPECT_TRUE(std::isnan(alone.t_gradient_positive));
  const auto r = opening_times(t, g, 0.05, 0.90, 0, 0.02, grad);
  // The parabola's root from the linear interpolation between samples 106 and 107 ms: off by
  // 0.3 x 0.7 ms^2 |f''| / (2 f') = 5.3e-4 ms.
  EXPECT_NEAR(r.t_gradient_positive, 0.1063, 1e-6);
  EXPECT_NEAR(r.t_open, r.t_gradient_positive, 1e-15);
  EXPECT_NEAR(r.t_goa_rise, t_rise, 1e-9);
  EXPECT_NEAR(r.t_full_open, t_full, 1e-9);
  EXPECT_NEAR(r.rvot, t_full - 0.1063, 1e-6);
  EXPECT_NEAR(r.et, alone.t_closed - 0.1063, 1e-6);
  EXPECT_NEAR(r.t_closed, alone.t_closed, 1e-15);  // the closing side does not use the gradient
  EXPECT_NEAR(opening_times(t, g, 0.05, 0.90, 0, 0.02, late).t_open, t_rise, 1e-9);
  EXPECT_TRUE(std::isnan(opening_times(t, g, 0.05, 0.90, 0, 0.02, late).t_gradient_positive));
  EXPECT_EQ(opening_times(t, g, 0.05, 0.90, 0, 0.02, early).t_gradient_positive, 0.0);
  EXPECT_NEAR(opening_times(t, g, 0.05, 0.90, 0, 0.02, early).t_open, t_rise, 1e-9);
  // A gradient that turns positive after the GOA reached full opening: full opening = opening start.
  std::vector<double> very_late(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) very_late[i] = t[i] > 0.2605 ? 1 : -1;
  const auto v = opening_times(t, g, 0.05, 0.90, 0, 0.02, very_late);
  ASSERT_GT(0.2605, t_full);
  EXPECT_NEAR(v.t_open, 0.2605, 1e-9);
  EXPECT_EQ(v.t_full_open, v.t_open);
  EXPECT_EQ(v.rvot, 0.0);
}
