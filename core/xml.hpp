// XML text (SVG titles, labels, attribute values), escaped by one rule.
#pragma once

#include <string>
#include <string_view>

namespace valsalva::core {

/// `s` with < > & " ' as entities and the control bytes XML forbids dropped (tab kept); other
/// bytes, UTF-8 included, unchanged. Safe in element text and in "..." or '...' attributes.
std::string xml_text(std::string_view s);

}  // namespace valsalva::core
