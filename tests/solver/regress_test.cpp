// Replays every deck in tests/solver/regress/ (crashes, hangs and check/run disagreements found by
// hand, by fuzz/mutate_decks.py and by the libFuzzer target fuzz/fuzz_run.cpp): in process through
// the fuzzer's own path (read, build, a few cycles), and through the CLI, where the deck's trailing
// "$ expect-check:", "$ expect-run:" and "$ expect-stderr:" comments give the exit statuses and a
// message both commands must print.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../parser/test_util.hpp"
#include "fuzz/run_input.hpp"

namespace {

struct Expect {
  int check = -1, run = -1;
  std::string stderr_text;
};

Expect expectations(const std::string& text) {
  Expect e;
  std::istringstream in(text);
  std::string line;
  auto value = [&](const char* key, std::string& out) {
    if (line.rfind(key, 0) != 0) return false;
    out = line.substr(std::string(key).size());
    while (!out.empty() && out.front() == ' ') out.erase(out.begin());
    return true;
  };
  std::string v;
  while (std::getline(in, line)) {
    if (value("$ expect-check:", v)) e.check = std::stoi(v);
    if (value("$ expect-run:", v)) e.run = std::stoi(v);
    if (value("$ expect-stderr:", v)) e.stderr_text = v;
  }
  return e;
}

std::vector<std::filesystem::path> decks() {
  std::vector<std::filesystem::path> out;
  const auto dir = std::filesystem::path(VALSALVA_SOURCE_DIR) / "tests/solver/regress";
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    if (f.is_regular_file()) out.push_back(f.path());
  std::sort(out.begin(), out.end());
  return out;
}

using vt::slurp;

}  // namespace

// Every finding, in process: no crash, no hang, no sanitizer report (CI runs this under ASan+UBSan).
TEST(Regress, EveryFindingReplaysCleanlyInProcess) {
  const auto all = decks();
  ASSERT_GE(all.size(), 7u);
  for (const auto& p : all) {
    SCOPED_TRACE(p.string());
    valsalva::fuzz::run_input(slurp(p));
  }
}

// The CLI: check and run give the expected statuses and say the same thing, at the same line.
TEST(Regress, CheckAndRunAgreeOnEveryDeck) {
  int with_expectations = 0;
  for (const auto& p : decks()) {
    const Expect e = expectations(slurp(p));
    if (e.check < 0) continue;  // a raw fuzzer input: in-process replay only
    ++with_expectations;
    SCOPED_TRACE(p.string());
    vt::TempDir t("regress");
    const auto c = vt::run_cli("check " + p.string());
    EXPECT_EQ(c.status, e.check) << c.err;
    EXPECT_NE(c.err.find(e.stderr_text), std::string::npos) << c.err;
    const auto r = vt::run_cli("run " + p.string() + " --tend 1e-5 --ncpu 1 --quiet --out " + t.path.string());
    EXPECT_EQ(r.status, e.run) << r.err;
    EXPECT_NE(r.err.find(e.stderr_text), std::string::npos) << r.err;
  }
  EXPECT_GE(with_expectations, 7);
}
