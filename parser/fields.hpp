// Splitting a card into fields (fixed columns, comma-separated, long format) and reading numbers the
// way LS-DYNA does (Fortran forms such as 1.5D+01 and 2.5-1 included).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace valsalva::deck {

enum class CardFormat : std::uint8_t { Fixed, Long, I10 };

/// One field of a card: its text (untrimmed) and its 1-based column range (free format: the comma
/// position range).
struct FieldText {
  std::string_view text;
  int col_begin = 0, col_end = 0;
};

/// Splits `line` into `widths.size()` fields. A line containing a comma is free format (split on
/// commas); otherwise fields are consecutive columns of the given widths. Returns the number of
/// values present in a free-format line (may exceed widths.size()), or widths.size() for fixed.
/// `beyond` receives the text after the last fixed field (characters past the card width).
int split_card(std::string_view line, const std::vector<std::uint8_t>& widths, std::vector<FieldText>& out,
               std::string_view* beyond);

std::string_view trim(std::string_view s);
bool is_blank(std::string_view s);

/// Parses a real: [+-]digits[.digits][exponent], exponent = [EeDd][+-]digits or [+-]digits
/// (Fortran "2.5-1" = 0.25). Leading/trailing blanks allowed. Returns false if not a number.
bool parse_real(std::string_view s, double& out, bool* out_of_range = nullptr);  ///< *out_of_range: a number no double holds
/// Parses an integer field; reals with an integral value (1.0, 4.000E+00) are accepted. Returns
/// false if not a number or not integral or out of the int64 range.
bool parse_int(std::string_view s, std::int64_t& out);

/// Shortest text that reads back to exactly `v` and fits `width` characters, or empty if none.
/// Integers are written without a decimal point when `integer` is true.
std::string format_number(double v, int width, bool integer);

}  // namespace valsalva::deck
