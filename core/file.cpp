// Atomic whole-file writes (core/file.hpp).
#include "core/file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace valsalva::core {

void write_file_atomic(const std::string& path, std::string_view text) {
  const std::string tmp = fmt::format("{}.tmp{}", path, ::getpid());
  std::error_code ec;
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write", path));
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) {
      f.close();
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(fmt::format("{}: write failed", path));
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot replace: {}", path, why));
  }
}

}  // namespace valsalva::core
