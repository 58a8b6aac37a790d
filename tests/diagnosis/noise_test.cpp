// The AR(1) noise estimates recover σ and ρ of synthetic camera noise; n_eff and z are calibrated.
#include "diagnosis/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/diagnosis/synthetic.hpp"

namespace valsalva::diagnosis {
namespace {

using test::beat;
using test::camera;

constexpr double kSigma = 0.05;  // 2 % of the beat's 2.5 cm² maximum
constexpr double kRho = 0.6;
constexpr int kSeeds = 100;

struct Spread {
  double mean = 0, sd = 0, worst = 0;  // worst: largest |x - truth|
};
Spread spread(const std::vector<double>& x, double truth) {
  Spread s;
  for (double v : x) s.mean += v / static_cast<double>(x.size());
  for (double v : x) {
    s.sd += (v - s.mean) * (v - s.mean) / static_cast<double>(x.size() - 1);
    s.worst = std::fmax(s.worst, std::fabs(v - truth));
  }
  s.sd = std::sqrt(s.sd);
  return s;
}

// The residual against the true curve is the noise itself (with its quantisation, variance q²/12,
// 0.04 % of σ²: negligible). About 780 samples: the sampling error of ρ̂ is sqrt((1-ρ²)/n) ≈ 0.03
// and of σ̂/σ about sqrt((1+ρ²)/(2n(1-ρ²))) ≈ 0.037; the tolerances are 4 of those per seed and the
// mean over 100 seeds (bias) within 0.02 / 2 %.
TEST(DiagnosisNoise, ResidualEstimateRecoversSigmaAndRho) {
  std::vector<double> sig, rho;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const test::Recording r = camera(beat, seed, kSigma, kRho);
    std::vector<double> e(r.t.size());
    for (std::size_t i = 0; i < e.size(); ++i) e[i] = r.goa[i] - beat(r.t[i]);
    const Noise n = noise_of_residual(r.t, e);
    EXPECT_FALSE(n.model_free);
    sig.push_back(n.sigma / kSigma);
    rho.push_back(n.rho);
  }
  const Spread s = spread(sig, 1), p = spread(rho, kRho);
  std::printf("residual: sigma/true mean %.4f sd %.4f worst %.4f; rho mean %.4f sd %.4f worst %.4f\n", s.mean, s.sd,
              s.worst, p.mean, p.sd, p.worst);
  EXPECT_NEAR(s.mean, 1, 0.02);
  EXPECT_NEAR(p.mean, kRho, 0.02);
  EXPECT_LT(s.worst, 0.15);
  EXPECT_LT(p.worst, 0.12);
}

// From the recording alone the estimate is noisier (robust medians of six differenced series): over
// 100 seeds the per-beat spread measured is sd 0.089 in σ̂/σ and 0.069 in ρ̂, the bias +2.8 % and
// +0.009 (the beat's jerk at its corners). Tolerances: per seed 4.5 sd (0.4, 0.3); the mean within
// 0.05 / 0.03, about 3 standard errors of the mean (0.009, 0.007) beyond the measured bias.
TEST(DiagnosisNoise, ModelFreeEstimateRecoversSigmaAndRho) {
  std::vector<double> sig, rho;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const test::Recording r = camera(beat, seed, kSigma, kRho);
    const Noise n = noise_of_recording(r.t, r.goa);
    EXPECT_TRUE(n.model_free);
    sig.push_back(n.sigma / kSigma);
    rho.push_back(n.rho);
  }
  const Spread s = spread(sig, 1), p = spread(rho, kRho);
  std::printf("model-free: sigma/true mean %.4f sd %.4f worst %.4f; rho mean %.4f sd %.4f worst %.4f\n", s.mean, s.sd,
              s.worst, p.mean, p.sd, p.worst);
  EXPECT_NEAR(s.mean, 1, 0.05);
  EXPECT_NEAR(p.mean, kRho, 0.03);
  EXPECT_LT(s.worst, 0.4);
  EXPECT_LT(p.worst, 0.3);
}

// The exact n_eff against the double sum it closes, and its large-n limit n (1-ρ)/(1+ρ).
TEST(DiagnosisNoise, EffectiveSamples) {
  for (double rho : {-0.3, 0.0, 0.6, 0.9}) {
    for (std::size_t n : {1u, 2u, 7u, 40u}) {
      double var = 0;  // n² Var(mean)/σ² = Σ_i Σ_j ρ^|i-j|
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) var += std::pow(rho, std::fabs(static_cast<double>(i) - j));
      EXPECT_NEAR(effective_samples(n, rho), static_cast<double>(n * n) / var, 1e-9 * n) << rho << " " << n;
    }
    const double n = 1e6;
    EXPECT_NEAR(effective_samples(1000000, rho) / (n * (1 - rho) / (1 + rho)), 1, 1e-4) << rho;
  }
}

// z over a 60-frame window of pure noise, with σ and ρ known, is standard normal: over 1800
// windows the sample sd is 1 within 0.05 (its sampling error is 1/sqrt(2·1800) = 0.017, plus the
// missing rows, which window_z treats as consecutive frames).
TEST(DiagnosisNoise, WindowZIsStandardNormalOnNoise) {
  Noise known;
  known.sigma = kSigma;
  known.rho = kRho;
  double sum2 = 0;
  int windows = 0;
  for (int seed = 1; seed <= 200; ++seed) {
    const test::Recording r = camera([](double) { return 1.0; }, seed, kSigma, kRho, 1000, 0.6);
    std::vector<double> e(r.goa.size());
    for (std::size_t i = 0; i < e.size(); ++i) e[i] = r.goa[i] - 1.0;
    for (std::size_t i0 = 0; i0 + 60 <= e.size() && windows < 2000; i0 += 60, ++windows) {
      const double z = window_z(e, i0, i0 + 60, known);
      sum2 += z * z;
    }
  }
  const double sd = std::sqrt(sum2 / windows);
  std::printf("z sd over %d noise windows: %.4f\n", windows, sd);
  EXPECT_NEAR(sd, 1, 0.05);
  EXPECT_TRUE(std::isnan(window_z(std::vector<double>{}, 0, 0, known)));
}

}  // namespace
}  // namespace valsalva::diagnosis
