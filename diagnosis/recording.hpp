// Recorded curves a diagnosis compares with the model: GOA(t) and the LV/aortic pressures, read from CSV.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "parser/diagnostics.hpp"

namespace valsalva::diagnosis {

/// `time_s,goa_cm2`: one beat at any frame rate; rows may be missing (gaps in time), values are
/// quantised and noisy. `line[i]` is the file line of sample i (for messages).
struct GoaRecording {
  std::string path;
  std::vector<double> t, goa;
  std::vector<std::uint32_t> line;
};

/// `time_s,lvp_mmhg,ap_mmhg`: the recorded ventricular and aortic pressures.
struct PressureRecording {
  std::string path;
  std::vector<double> t, lvp, ap;
  std::vector<std::uint32_t> line;
};

/// Rules for both files: a header naming exactly the expected columns (case and surrounding spaces
/// ignored), then one row per sample with a finite number in every column; blank lines are skipped;
/// time strictly increasing; GOA not negative (pressures may be: a ventricle can suck). At least two
/// samples. Each violation is one `path:line: error: ...` in `diag` (up to its error limit); the
/// result is then incomplete and must not be used (check `diag.ok()`).
GoaRecording parse_goa_csv(std::string_view text, const std::string& path, deck::Diagnostics& diag);
PressureRecording parse_pressure_csv(std::string_view text, const std::string& path, deck::Diagnostics& diag);

/// The same from a file; a file that cannot be read is one error without a line.
GoaRecording read_goa_csv(const std::string& path, deck::Diagnostics& diag);
PressureRecording read_pressure_csv(const std::string& path, deck::Diagnostics& diag);

/// The recording's times must overlap [t0, t1] (the deck's [0, ENDTIM]) over an interval of
/// positive length: an error on the recording's first (or last) line otherwise. Returns diag.ok().
bool check_overlap(const std::vector<double>& t, const std::vector<std::uint32_t>& line, const std::string& path,
                   double t0, double t1, deck::Diagnostics& diag);

}  // namespace valsalva::diagnosis
