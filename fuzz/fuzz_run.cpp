// libFuzzer target for the whole run path: any deck text must read, build and take a few cycles
// (or stop with an error) without a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/run_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1u << 16)) return 0;  // small decks: thousands of inputs a minute
  valsalva::fuzz::run_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
