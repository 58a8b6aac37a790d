// JSON string literals (core/json.hpp).
#include "core/json.hpp"

#include <fmt/format.h>

namespace valsalva::core {

void append_json_string(std::string& out, std::string_view s, bool ascii_only) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20 || (ascii_only && c >= 0x80))
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += static_cast<char>(c);
    }
  }
  out += '"';
}

}  // namespace valsalva::core
