// Locating a mismatch by cardiac phase: a concealed closing bump is found in "rapid closing", a
// control with nothing concealed raises (almost) no window, and the timings compare model and recording.
#include "diagnosis/windows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/diagnosis/synthetic.hpp"

namespace valsalva::diagnosis {
namespace {

using test::beat;
using test::camera;

constexpr double kSigma = 0.05, kRho = 0.6;  // σ 2 % of the 2.5 cm² maximum, as a camera's

double with_bump(double t) { return beat(t) + test::bump(t, 0.29, 0.33, 0.25); }

Location locate(const test::Recording& r, const test::Recording& m) {
  return locate_mismatch(r.t, r.goa, m.t, m.goa, noise_of_recording(r.t, r.goa));
}

TEST(DiagnosisWindows, PhasesOfTheBeatInTimeOrder) {
  const test::Recording m = test::model_curve();
  const valve::OpeningTimes ev = valve::opening_times(m.t, m.goa);
  const std::vector<Window> w = cardiac_phases(ev, m.t.front(), m.t.back());
  const std::vector<std::string> names = {"before opening", "rapid opening", "plateau", "rapid closing", "closed"};
  ASSERT_EQ(w.size(), names.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(w[i].name, names[i]);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(w[i].t0, w[i - 1].t1);
    }
  }
  // The beat's smoothstep reaches 5 % of its swing at x = 0.1354 of the rise (3x² - 2x³ = 0.05):
  // 0.05 + 0.04·0.1354 = 0.0554 s; the 5 % level of the fall (to the closed 0.25) at x = 0.8646 of
  // the fall: 0.28 + 0.06·0.8646 = 0.3319 s. 0.5 ms: the curve's sampling.
  EXPECT_NEAR(w[1].t0, 0.0554, 5e-4);
  EXPECT_NEAR(w[4].t0, 0.3319, 5e-4);
  // Never opened: one phase.
  const std::vector<Window> shut = cardiac_phases(valve::OpeningTimes{}, 0, 0.8);
  ASSERT_EQ(shut.size(), 1u);
  EXPECT_EQ(shut[0].name, "closed");
}

TEST(DiagnosisWindows, ModelAtInterpolatesLinearlyAndIsNaNOutside) {
  const std::vector<double> tm = {0, 0.1, 0.3}, gm = {1, 2, 0};
  const std::vector<double> t = {-0.01, 0, 0.05, 0.2, 0.3, 0.31};
  const std::vector<double> g = model_at(tm, gm, t);
  EXPECT_TRUE(std::isnan(g[0]));
  EXPECT_DOUBLE_EQ(g[1], 1);
  EXPECT_DOUBLE_EQ(g[2], 1.5);
  EXPECT_DOUBLE_EQ(g[3], 1);
  EXPECT_DOUBLE_EQ(g[4], 0);
  EXPECT_TRUE(std::isnan(g[5]));
}

// A bump of 10 % of the maximum over 40 ms of the closing (the recording closes later than the
// model) under camera noise: the strongest window is "rapid closing" in every seed. Its expected
// z: mean bump ≈ 0.25·0.04/2 over the ≈ 0.055 s phase = 0.09 cm², σ/sqrt(n_eff) with n_eff ≈
// 53·0.25 ≈ 13: 0.014, z ≈ 6.5. Required: flagged (|z| > 3.5) in every seed, positive (the
// recording above the model), and a mean over the seeds above 6 (measured 7.1, minimum 4.3: the
// per-beat estimate of σ and ρ scales z by 10-15 %).
TEST(DiagnosisWindows, ConcealedClosingBumpIsLocatedInRapidClosing) {
  const test::Recording m = test::model_curve();
  double zmin = 1e9, zsum = 0;
  constexpr int kSeeds = 50;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Location loc = locate(camera(with_bump, seed, kSigma, kRho), m);
    ASSERT_FALSE(loc.flagged.empty()) << "seed " << seed;
    EXPECT_EQ(loc.flagged[0].name, "rapid closing") << "seed " << seed;
    EXPECT_GT(loc.flagged[0].z, 0) << "seed " << seed;
    zmin = std::fmin(zmin, loc.flagged[0].z);
    zsum += loc.flagged[0].z / kSeeds;
  }
  std::printf("closing bump: z of the rapid closing window mean %.2f min %.2f over %d seeds\n", zsum, zmin, kSeeds);
  EXPECT_GT(zsum, 6);
}

// Nothing concealed: the false-alarm rate (any of the five phases above |z| = 3.5) over 500 seeds
// must stay under 5 %. With σ, ρ known it would be 0.2 %; their per-beat estimation error raises it.
TEST(DiagnosisWindows, ControlWithNothingConcealedRaisesNoWindow) {
  const test::Recording m = test::model_curve();
  constexpr int kSeeds = 500;
  int alarms = 0;
  double zmax = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const Location loc = locate(camera(beat, 1000 + seed, kSigma, kRho), m);
    EXPECT_EQ(loc.phases.size(), 5u) << "seed " << seed;
    if (!loc.flagged.empty()) ++alarms;
    for (const Window& w : loc.phases) zmax = std::fmax(zmax, std::fabs(w.z));
  }
  const double rate = static_cast<double>(alarms) / kSeeds;
  std::printf("control: false alarms %d of %d beats (%.1f %%), largest |z| %.2f\n", alarms, kSeeds, 100 * rate, zmax);
  EXPECT_LE(rate, 0.05);
}

// Without noise at 1 kHz, the model against itself and against itself 5 ms later: the instants
// differ by 0 and 5 ms, the durations (ET, RVOT, RVCT) by 0, within 0.2 ms (the events
// interpolate linearly between samples of a curve that is smooth on that scale).
TEST(DiagnosisWindows, TimingsOfModelAndRecording) {
  const test::Recording m = test::model_curve();
  for (double delay : {0.0, 0.005}) {
    const test::Recording r = camera([delay](double t) { return beat(t - delay); }, 7, 0, 0, 1000, 0.8, 1e-9, 0);
    const Location loc = locate_mismatch(r.t, r.goa, m.t, m.goa, Noise{kSigma, kRho});
    ASSERT_EQ(loc.timings.size(), 7u);
    for (const Timing& t : loc.timings) {
      const bool duration = t.name == "ET" || t.name == "RVOT" || t.name == "RVCT";
      EXPECT_NEAR(t.difference(), duration ? 0 : delay, 2e-4) << t.name << " delay " << delay;
    }
    if (delay == 0) {
      EXPECT_TRUE(loc.flagged.empty());
    }
  }
}

}  // namespace
}  // namespace valsalva::diagnosis
