// JSON string literals, escaped by one rule for every JSON the program writes.
#pragma once

#include <string>
#include <string_view>

namespace valsalva::core {

/// Appends `s` to `out` as a JSON string literal: \" \\ \n \r \t \b \f, other control bytes as
/// \u00XX. Bytes from 0x80 pass through (UTF-8) unless `ascii_only`, which writes each as \u00XX so
/// that text of unknown encoding (a Latin-1 deck title) still makes valid JSON.
void append_json_string(std::string& out, std::string_view s, bool ascii_only = false);

}  // namespace valsalva::core
