// The bundled-data lookup (app/data_dir.hpp): environment, install prefix, build tree, in that order.
#include "app/data_dir.hpp"

#include <cstdio>
#include <cstdlib>

namespace valsalva::app {

namespace fs = std::filesystem;

// Baked in by app/CMakeLists.txt: the bin -> share/valsalva step of an install, and the build and
// source trees (the fallback for a binary run where it was built).
#ifndef VALSALVA_INSTALL_DATA_REL
#define VALSALVA_INSTALL_DATA_REL "../share/valsalva"
#endif

fs::path self_exe() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

namespace {

bool is_data_dir(const fs::path& p) {
  std::error_code ec;
  return !p.empty() && (fs::is_directory(p / "decks", ec) || fs::is_directory(p / "scripts", ec));
}

#if defined(VALSALVA_BUILD_TREE) && defined(VALSALVA_SOURCE_TREE)
bool inside(const fs::path& file, const fs::path& dir) {
  const fs::path rel = file.lexically_normal().lexically_relative(dir.lexically_normal());
  return !rel.empty() && *rel.begin() != "..";
}
#endif

}  // namespace

fs::path data_dir(const fs::path& exe) {
  if (const char* env = std::getenv("VALSALVA_DATA_DIR"); env && *env) return fs::path(env);
  if (exe.empty()) return {};  // where the program lies is unknown: no guess from the current folder
  std::error_code ec;
  const fs::path abs_exe = fs::weakly_canonical(fs::absolute(exe, ec), ec);
  // A binary in the build tree it was built in reads the source tree, even if an install sits nearby.
#if defined(VALSALVA_BUILD_TREE) && defined(VALSALVA_SOURCE_TREE)
  if (inside(abs_exe, fs::weakly_canonical(VALSALVA_BUILD_TREE, ec)) && is_data_dir(VALSALVA_SOURCE_TREE))
    return fs::path(VALSALVA_SOURCE_TREE);
#endif
  const fs::path installed = (abs_exe.parent_path() / VALSALVA_INSTALL_DATA_REL).lexically_normal();
  if (is_data_dir(installed)) return installed;
  return {};
}

std::string bundled_input(const std::string& path, std::string_view subdir) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || fs::exists(p, ec)) return path;
  const fs::path root = data_dir();
  if (root.empty()) return path;
  for (const fs::path& c : {root / p, root / subdir / p})
    if (fs::is_regular_file(c, ec)) {
      std::fprintf(stderr, "valsalva: %s is not in the current folder; using the bundled %s\n", path.c_str(),
                   c.string().c_str());
      return c.string();
    }
  return path;
}

}  // namespace valsalva::app
