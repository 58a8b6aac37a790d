// Opening and closing events of a GOA history (thesis §4.4.1, Table 4.2), measured from the GOA's
// diastolic baseline, with the transvalvular pressure gradient as a check on the opening.
#pragma once

#include <limits>
#include <span>

namespace valsalva::valve {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

/// Events of one opening (docs/valve.md, "The measures", states the rules with the thesis's words).
/// Levels are fractions of the swing from the diastolic baseline B to the plateau P:
/// L(f) = B + f (P - B). Threshold crossings are interpolated linearly between samples.
///  - peak: the sample at the centre of the largest `window_s` mean (the plateau P);
///  - baseline B: the median GOA from full closure to the end when that spans at least `window_s`
///    (the valve held shut by the diastolic pressure: also the regurgitant area), else the median
///    from the start to the opening start (regurgitant area then not known). The closure and
///    opening that delimit these plateaus come from a first pass with the smallest `window_s` mean
///    after (before) the peak as the baseline;
///  - opening starts: the last upward crossing of L(f_lo) before the peak (the start of the rise
///    that reaches the peak: noise excursions before it do not count) and, when the gradient
///    LVP - AP is given, not before its last upward zero crossing before the peak: a dry leaflet's
///    GOA also grows while the ventricle's pressure rises below the aorta's, and that is not an
///    opening. `t_goa_rise` and `t_gradient_positive` keep both;
///  - full opening: the first upward crossing of L(f_hi) from the opening start on (no earlier);
///  - full closure: the first downward crossing of L(f_lo) after the peak; not determined while
///    the valve is still closing at the end of the run;
///  - closure starts: the last downward crossing of L(f_hi) before full closure (after the peak);
///  - ET = full closure - opening starts, RVOT = full opening - opening starts,
///    RVCT = full closure - closure starts.
/// The valve counts as opened only if the largest GOA exceeds `min_open` (same unit as GOA): the
/// closed leaflet's free edge flickers on the planes, and that is not an opening.
/// Quantities that cannot be determined (never opened, not yet closed) are NaN.
struct OpeningTimes {
  double goa_max = kNoValue, t_max = kNoValue;  ///< the largest sample, first time reached
  /// The largest centred moving average of GOA over `window_s` (default 20 ms): the opening's
  /// plateau without the leaflet's flutter (or a camera's noise). An undamped dry leaflet rings on
  /// its plateau by about +-1 %, and the largest single sample rides on that ringing; searches that
  /// invert GOA (C1) use this value, which changes smoothly with the parameters.
  double goa_plateau = kNoValue;
  double baseline = kNoValue;           ///< B, the diastolic (closed) level
  bool baseline_after_closure = false;  ///< B from the post-closure plateau (else the pre-opening one)
  double t_open = kNoValue, t_full_open = kNoValue, t_close_start = kNoValue, t_closed = kNoValue;
  double t_goa_rise = kNoValue;           ///< the GOA's own opening start (before the gradient check)
  double t_gradient_positive = kNoValue;  ///< LVP - AP turns positive before the peak (NaN: no gradient)
  /// Regurgitant (minimum closing) area: B when it comes from the post-closure plateau, else NaN;
  /// t_regurgitant: the smallest GOA after the peak (the instant the closure stresses are taken).
  double regurgitant = kNoValue, t_regurgitant = kNoValue;
  double et = kNoValue, rvot = kNoValue, rvct = kNoValue;
};

/// `gradient` (optional): LVP - AP at the times `t` (any unit; only its sign is used).
OpeningTimes opening_times(std::span<const double> t, std::span<const double> goa, double f_lo = 0.05,
                           double f_hi = 0.90, double min_open = 0, double window_s = 0.02,
                           std::span<const double> gradient = {});

}  // namespace valsalva::valve
