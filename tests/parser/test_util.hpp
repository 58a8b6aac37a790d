// Helpers shared by the parser tests: temporary folders, deck files, the CLI.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>  // getpid

#include "parser/reader.hpp"

namespace vt {

/// The whole content of a file, byte for byte (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

/// A fresh folder under the system temp dir, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("valsalva_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter()++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name, const std::string& text) const {
    auto p = path / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  static int& counter() {
    static int c = 0;
    return c;
  }
};

struct Run {
  int status;
  std::string out, err;
};

/// Runs the valsalva binary with `args` (a shell fragment); captures stdout and stderr.
inline Run run_cli(const std::string& args) {
  TempDir t("cli");
  const std::string out = (t.path / "out").string(), err = (t.path / "err").string();
  const std::string cmd = std::string(VALSALVA_BINARY) + " " + args + " >" + out + " 2>" + err;
  int st = std::system(cmd.c_str());
  Run r;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

inline valsalva::deck::Deck read_text(const std::string& text, valsalva::deck::Diagnostics& diag,
                                      const std::string& name = "test.k") {
  return valsalva::deck::read_deck_text(text, name, diag);
}

/// All diagnostics, one per line, for failure messages.
inline std::string messages(const valsalva::deck::Diagnostics& d) {
  std::string s;
  for (const auto& m : d.all()) s += m.format() + "\n";
  return s;
}

}  // namespace vt
