// XML text escaping (core/xml.hpp).
#include "core/xml.hpp"

namespace valsalva::core {

std::string xml_text(std::string_view s) {
  std::string r;
  for (char c : s) {
    switch (c) {
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '&': r += "&amp;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') r += c;  // XML forbids other controls
    }
  }
  return r;
}

}  // namespace valsalva::core
