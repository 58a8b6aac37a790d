// Helpers of the valve tests: temporary folders, reading files, a minimal XML well-formedness check,
// a quiet one-thread run.
#pragma once

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_support.hpp"

namespace valvetest {

namespace fs = std::filesystem;

/// A fresh folder under the system temp folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    path = fs::temp_directory_path() / ("valsalva_valve_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string read_text(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::string waveforms_dir() { return std::string(VALSALVA_SOURCE_DIR) + "/decks/valve/waveforms"; }

/// True if `xml` is well formed as far as a plotting consumer cares: one root element, every start
/// tag closed in order, attributes quoted, no stray '<' or '&'. `why` says what failed.
inline bool well_formed_xml(const std::string& xml, std::string* why) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  int roots = 0;
  auto fail = [&](const std::string& w) {
    if (why) *why = w + " at offset " + std::to_string(i);
    return false;
  };
  while (i < xml.size()) {
    if (xml[i] == '&') {
      const std::size_t semi = xml.find(';', i);
      if (semi == std::string::npos || semi - i > 10) return fail("bare '&'");
      i = semi + 1;
      continue;
    }
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 5, "<?xml") == 0) {
      const std::size_t e = xml.find("?>", i);
      if (e == std::string::npos) return fail("unterminated declaration");
      i = e + 2;
      continue;
    }
    const std::size_t e = xml.find('>', i);
    if (e == std::string::npos) return fail("unterminated tag");
    std::string tag = xml.substr(i + 1, e - i - 1);
    if (tag.find('<') != std::string::npos) return fail("'<' inside a tag");
    // Quotes must balance.
    std::size_t q = 0;
    for (char c : tag) q += c == '"';
    if (q % 2) return fail("unbalanced quotes in <" + tag + ">");
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return fail("closing </" + name + "> does not match");
      stack.pop_back();
    } else {
      const bool self = !tag.empty() && tag.back() == '/';
      const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
      if (name.empty()) return fail("empty tag name");
      if (stack.empty()) ++roots;
      if (!self) stack.push_back(name);
    }
    i = e + 1;
  }
  if (!stack.empty()) return fail("unclosed <" + stack.back() + ">");
  if (roots != 1) return fail("expected one root element, got " + std::to_string(roots));
  return true;
}

/// Runs `deck` quietly on one thread into `out_dir`, with the observers it asks for (the valve
/// monitor).
inline valsalva::solver::RunResult run_quietly(const valsalva::deck::Deck& deck, const std::string& out_dir) {
  valsalva::solver::RunOptions opt;
  opt.out_dir = out_dir;
  opt.quiet = true;
  opt.ncpu = 1;
  return valsalva::app::run_with_observers(deck, opt);
}

}  // namespace valvetest
