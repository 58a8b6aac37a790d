// ASCII case conversion of keyword and option text (locale-independent byte by byte).
#pragma once

#include <string>
#include <string_view>

namespace valsalva::core {

/// `s` with a-z turned to A-Z (std::toupper on each byte as unsigned char; other bytes unchanged).
std::string upper(std::string_view s);
/// `s` with A-Z turned to a-z.
std::string lower(std::string_view s);

}  // namespace valsalva::core
