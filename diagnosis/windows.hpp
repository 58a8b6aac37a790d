// The mismatch of a model with a recording by cardiac phase: phases, their z, the clinical timings.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "diagnosis/noise.hpp"
#include "valve/events.hpp"

namespace valsalva::diagnosis {

/// One phase of the beat, [t0, t1) (the last one includes its end), over the recording's samples.
struct Window {
  std::string name;  ///< "before opening", "rapid opening", "plateau", "rapid closing", "closed"
  double t0 = 0, t1 = 0;
  std::size_t samples = 0;     ///< recording samples in the window (with a model value)
  double mean_residual = 0;    ///< recording - model, GOA unit
  double z = valve::kNoValue;  ///< window_z of the residual (NaN without samples)
};

/// The phases from the recording's own events (valve::opening_times with its default levels, 5 %
/// and 90 % of the swing from the diastolic baseline): before opening [start, opening start),
/// rapid opening [opening start, full opening), plateau [full opening, closure starts), rapid
/// closing [closure starts, full closure), closed [full closure, end]. A recording still closing
/// at its end has no "closed" phase; one that never opens is one phase, "closed". Empty phases are
/// left out.
std::vector<Window> cardiac_phases(const valve::OpeningTimes& events, double t_first, double t_last);

/// The model at the recording's times, linearly interpolated; NaN outside the model's time span
/// (such samples take no part). Model times strictly increasing (a valve run's goa.csv).
std::vector<double> model_at(std::span<const double> t_model, std::span<const double> g_model,
                             std::span<const double> t);

/// The clinical timings of model and recording, each measured by valve::opening_times.
struct Timing {
  std::string name;  ///< "opening", "full opening", "closure start", "closure", "ET", "RVOT", "RVCT"
  double model = valve::kNoValue, recording = valve::kNoValue;  ///< s
  double difference() const { return recording - model; }
};
std::vector<Timing> compare_timings(const valve::OpeningTimes& model, const valve::OpeningTimes& recording);

/// The located mismatch: every phase with its z, the flagged ones (|z| > threshold) strongest first.
struct Location {
  valve::OpeningTimes recording_events, model_events;
  std::vector<Window> phases;   ///< in time order
  std::vector<Window> flagged;  ///< |z| > threshold, by decreasing |z|
  std::vector<Timing> timings;
  Noise noise;  ///< the noise the z are scaled by
};

/// The residual recording - model by phase, scaled by `noise` (normally noise_of_recording, which a
/// mismatch does not inflate). Rows missing inside a phase count as if its samples were consecutive
/// frames (n_eff a little smaller than the truth: conservative). With five phases and |z| standard
/// normal under no mismatch, the default threshold 3.5 gives a false alarm in about 5 × 4.7e-4 =
/// 0.2 % of beats when σ and ρ are known; their estimation error raises that (tests/diagnosis
/// measures it: 0.6 %).
Location locate_mismatch(std::span<const double> t_rec, std::span<const double> g_rec, std::span<const double> t_model,
                         std::span<const double> g_model, const Noise& noise, double threshold = 3.5);

}  // namespace valsalva::diagnosis
