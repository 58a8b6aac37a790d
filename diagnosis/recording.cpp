// CSV readers of the recorded GOA and pressures, with file:line errors (rules in recording.hpp).
#include "diagnosis/recording.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/text.hpp"

namespace valsalva::diagnosis {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view row) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = row.find(',', start);
    cells.push_back(trim(row.substr(start, comma == std::string_view::npos ? row.npos : comma - start)));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

using core::lower;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

/// Columns of a CSV with the header `names`; `non_negative[c]` marks columns that must be >= 0.
/// Column 0 is the time. Errors go to `diag`; TooManyErrors ends the reading.
struct Table {
  std::vector<std::vector<double>> col;
  std::vector<std::uint32_t> line;
};

Table parse_table(std::string_view text, const std::string& path, const std::vector<std::string>& names,
                  const std::vector<bool>& non_negative, deck::Diagnostics& diag) {
  Table tab;
  tab.col.resize(names.size());
  try {
    std::uint32_t ln = 0, last = 0;  // last: the last line with text
    bool header = false;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t eol = text.find('\n', pos);
      if (eol == std::string_view::npos) eol = text.size();
      std::string_view row = text.substr(pos, eol - pos);
      pos = eol + 1;
      ++ln;
      if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
      if (trim(row).empty()) continue;
      last = ln;
      const std::vector<std::string_view> cells = split(row);
      if (!header) {
        std::vector<std::string> got;
        for (std::string_view c : cells) got.push_back(lower(c));
        if (got != names)
          diag.error(path, ln, fmt::format("the header is '{}'; expected the columns '{}'", trim(row), join(names)));
        header = true;
        if (got != names) return tab;  // the columns mean something else: reading on gives only noise
        continue;
      }
      if (cells.size() != names.size()) {
        diag.error(path, ln, fmt::format("{} cells; expected {} ({})", cells.size(), names.size(), join(names)));
        continue;
      }
      std::vector<double> v(names.size());
      bool good = true;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string cell(cells[c]);
        char* end = nullptr;
        errno = 0;
        v[c] = std::strtod(cell.c_str(), &end);
        if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v[c])) {
          diag.error(path, ln, fmt::format("{} is '{}'; expected a finite number", names[c], cell));
          good = false;
        } else if (non_negative[c] && v[c] < 0) {
          diag.error(path, ln, fmt::format("{} is {} (negative); expected an area >= 0", names[c], cell));
          good = false;
        }
      }
      if (!good) continue;
      if (!tab.line.empty() && !(v[0] > tab.col[0].back())) {
        diag.error(path, ln,
                   fmt::format("{} {} does not increase (line {} has {}); expected strictly increasing times", names[0],
                               v[0], tab.line.back(), tab.col[0].back()));
        continue;
      }
      for (std::size_t c = 0; c < v.size(); ++c) tab.col[c].push_back(v[c]);
      tab.line.push_back(ln);
    }
    if (!header)
      diag.error(path, 0, fmt::format("the file is empty; expected the header '{}' and samples", join(names)));
    else if (tab.line.size() < 2 && diag.ok())
      diag.error(path, last, fmt::format("{} sample(s); expected at least two rows under the header", tab.line.size()));
  } catch (const deck::TooManyErrors&) {
    // The limit is in diag; what was read is incomplete and the caller sees !diag.ok().
  }
  return tab;
}

std::string read_text(const std::string& path, deck::Diagnostics& diag, bool& ok) {
  std::ifstream in(path, std::ios::binary);
  ok = static_cast<bool>(in);
  if (!ok) {
    diag.error(path, 0, "cannot open the file; expected a readable CSV file");
    return {};
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

GoaRecording parse_goa_csv(std::string_view text, const std::string& path, deck::Diagnostics& diag) {
  Table tab = parse_table(text, path, {"time_s", "goa_cm2"}, {false, true}, diag);
  return {path, std::move(tab.col[0]), std::move(tab.col[1]), std::move(tab.line)};
}

PressureRecording parse_pressure_csv(std::string_view text, const std::string& path, deck::Diagnostics& diag) {
  Table tab = parse_table(text, path, {"time_s", "lvp_mmhg", "ap_mmhg"}, {false, false, false}, diag);
  return {path, std::move(tab.col[0]), std::move(tab.col[1]), std::move(tab.col[2]), std::move(tab.line)};
}

GoaRecording read_goa_csv(const std::string& path, deck::Diagnostics& diag) {
  bool ok = false;
  const std::string text = read_text(path, diag, ok);
  return ok ? parse_goa_csv(text, path, diag) : GoaRecording{path, {}, {}, {}};
}

PressureRecording read_pressure_csv(const std::string& path, deck::Diagnostics& diag) {
  bool ok = false;
  const std::string text = read_text(path, diag, ok);
  return ok ? parse_pressure_csv(text, path, diag) : PressureRecording{path, {}, {}, {}, {}};
}

bool check_overlap(const std::vector<double>& t, const std::vector<std::uint32_t>& line, const std::string& path,
                   double t0, double t1, deck::Diagnostics& diag) {
  if (t.empty()) return diag.ok();
  const double lo = std::max(t.front(), t0), hi = std::min(t.back(), t1);
  if (hi > lo) return diag.ok();
  const std::uint32_t ln = t.front() >= t1 ? line.front() : line.back();
  try {
    diag.error(path, ln,
               fmt::format("the recording spans [{}, {}] s and does not overlap the deck's time [{}, {}] s; "
                           "expected samples within it (one beat from the deck's time 0)",
                           t.front(), t.back(), t0, t1));
  } catch (const deck::TooManyErrors&) {
  }
  return false;
}

}  // namespace valsalva::diagnosis
