// Where tests find reference files: the copy vendored in tests/data, else the shared folder; a test
// whose files are in neither skips, naming the folder and how to provide it (tests/test_data.py is
// the same rule for the script tests).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace valsalva::test_data {

/// The files whose licence lets them travel with the project (tests/data/SOURCES.md), laid out as
/// in the shared folder.
inline std::string vendored_dir() { return VALSALVA_SOURCE_DIR "/tests/data"; }
inline std::string shared_dir() { return VALSALVA_SHARED_DIR; }

/// Every place that has `rel` (a path inside the shared folder, e.g. "corpus/ansys"), vendored first.
inline std::vector<std::string> all(const std::string& rel) {
  std::vector<std::string> out;
  for (const std::string& dir : {vendored_dir(), shared_dir()}) {
    const std::filesystem::path p = std::filesystem::path(dir) / rel;
    if (std::filesystem::exists(p)) out.push_back(p.string());
  }
  return out;
}

/// `rel` in tests/data, else in the shared folder; empty when neither has it.
inline std::string find(const std::string& rel) {
  const std::vector<std::string> found = all(rel);
  return found.empty() ? std::string() : found.front();
}

/// VALSALVA_REQUIRE_SHARED=1 (.ci/run sets it where the shared folder exists): a missing file fails
/// the test instead of skipping it.
inline bool required() {
  const char* v = std::getenv("VALSALVA_REQUIRE_SHARED");
  return v != nullptr && std::string(v) == "1";
}

/// Why `what` is missing and how to provide it.
inline std::string how_to_provide(const std::string& what) {
  const bool there = std::filesystem::is_directory(shared_dir());
  return what + ": not vendored in tests/data (see tests/data/SOURCES.md) and not in the shared folder " +
         shared_dir() + (there ? "" : " (no such folder)") +
         "; put the shared reference folder beside the clone as ../shared or configure with "
         "cmake -DVALSALVA_SHARED_DIR=/path/to/shared";
}

/// The files of a test over many: the path of each one found, and the others named for the skip.
class Files {
 public:
  /// The path of `rel`, or empty (and `rel` remembered) when neither place has it.
  std::string operator()(const std::string& rel) {
    std::string p = find(rel);
    (p.empty() ? missing_ : found_).push_back(rel);
    return p;
  }
  bool complete() const { return missing_.empty(); }
  std::string message() const {
    std::string names;
    for (const std::string& m : missing_) names += (names.empty() ? "" : ", ") + m;
    return "checked " + std::to_string(found_.size()) + " of " + std::to_string(found_.size() + missing_.size()) +
           " files; " + how_to_provide(names);
  }

 private:
  std::vector<std::string> found_, missing_;
};

}  // namespace valsalva::test_data

/// Skips the test with `msg`, or fails it when VALSALVA_REQUIRE_SHARED=1.
#define VALSALVA_SKIP_OR_FAIL_(msg)                           \
  do {                                                        \
    if (::valsalva::test_data::required()) GTEST_FAIL() << (msg); \
    GTEST_SKIP() << (msg);                                    \
  } while (0)

/// Declares `var`, the path of reference file `rel`; skips the test when no place has it.
#define VALSALVA_DATA_FILE(var, rel)                    \
  const std::string var = ::valsalva::test_data::find(rel); \
  if (var.empty()) VALSALVA_SKIP_OR_FAIL_(::valsalva::test_data::how_to_provide(rel))

/// Ends a test over many files: skips it, naming the missing ones, after checking those found.
#define VALSALVA_SKIP_UNLESS_COMPLETE(files) \
  if (!(files).complete()) VALSALVA_SKIP_OR_FAIL_((files).message())
