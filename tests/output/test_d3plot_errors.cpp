// Bad input to the reader: garbage, truncation, corrupted words. Always a std::runtime_error naming the
// file and the problem - never a crash, a hang or an allocation the file cannot back.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "solver/output/d3plot_reader.hpp"
#include "solver/output/d3plot_writer.hpp"
#include "test_data.hpp"
#include "test_model.hpp"

namespace valsalva::output {
namespace {

using testing::TempDir;

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string error_of(const std::string& path) {
  try {
    D3plotReader r(path);
    for (std::size_t k = 0; k < r.state_count(); ++k) r.read_state(k);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

void write_small(const std::string& base, int states) {
  const D3plotGeometry g = testing::small_mesh();
  const D3plotOptions o = testing::small_options();
  D3plotWriter w;
  w.open(base, g, o);
  for (int k = 0; k < states; ++k) w.write_state(testing::uniaxial_stretch(g, k, o).view());
}

TEST(D3plotReaderErrors, GarbageAndEmptyFilesAreNotD3plots) {
  TempDir dir("garbage");
  std::mt19937 rng(7);
  std::vector<char> noise(4096);
  for (char& c : noise) c = static_cast<char>(rng());
  put(dir / "noise", noise);
  std::string e = error_of(dir / "noise");
  EXPECT_NE(e.find("noise"), std::string::npos) << e;
  EXPECT_NE(e.find("not a d3plot"), std::string::npos) << e;
  put(dir / "empty", {});
  e = error_of(dir / "empty");
  EXPECT_NE(e.find("shorter than a control block"), std::string::npos) << e;
  EXPECT_NE(error_of(dir / "missing").find("no such file"), std::string::npos);
  std::filesystem::create_directories(dir / "folder");
  EXPECT_NE(error_of(dir / "folder").find("folder/d3plot: no such file"), std::string::npos) << error_of(dir / "folder");
}

TEST(D3plotReaderErrors, TruncatedRootFileNamesTheSection) {
  TempDir dir("truncated_root");
  write_small(dir / "d3plot", 2);
  std::vector<char> root = bytes_of(dir / "d3plot");
  root.resize((64 + 20) * 4);  // inside the node coordinates
  put(dir / "d3plot", root);
  const std::string e = error_of(dir / "d3plot");
  EXPECT_NE(e.find("d3plot"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("node coordinates"), std::string::npos) << e;
}

TEST(D3plotReaderErrors, TruncatedRealSampleIsAnErrorToo) {
  TempDir dir("truncated_sample");
  VALSALVA_DATA_FILE(src, "reference/d3plot/ansys_solid_tets/d3plot");
  std::vector<char> root = bytes_of(src);
  root.resize(20000);  // inside the solid connectivity
  put(dir / "d3plot", root);
  const std::string e = error_of(dir / "d3plot");
  EXPECT_NE(e.find("solid connectivity"), std::string::npos) << e;
}

TEST(D3plotReaderErrors, StateMemberCutInsideAStateKeepsTheWholeStates) {
  TempDir dir("truncated_state");
  write_small(dir / "d3plot", 3);
  std::vector<char> m = bytes_of(dir / "d3plot01");
  m.resize(static_cast<std::size_t>(320 * 4 * 2 + 100));  // two states and a bit of the third
  put(dir / "d3plot01", m);
  const D3plotReader r(dir / "d3plot");
  EXPECT_EQ(r.state_count(), 2u);
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("not a whole state"), std::string::npos) << r.warnings()[0];
  EXPECT_NEAR(r.read_state(1).solid_stress[0], testing::kYoung * 0.01, 1e-4);
}

TEST(D3plotReaderErrors, MemberRemovedAfterOpeningIsAnErrorOnRead) {
  TempDir dir("removed");
  write_small(dir / "d3plot", 2);
  const D3plotReader r(dir / "d3plot");
  std::filesystem::remove(dir / "d3plot01");
  EXPECT_THROW(r.read_state(1), std::runtime_error);
  EXPECT_THROW(r.read_state(2), std::out_of_range);
}

TEST(D3plotReaderErrors, ImpossibleControlWordsAreRejected) {
  TempDir dir("control");
  write_small(dir / "d3plot", 1);
  const std::vector<char> good = bytes_of(dir / "d3plot");
  auto with_word = [&](int word, std::int32_t value) {
    std::vector<char> b = good;
    std::memcpy(b.data() + 4 * word, &value, 4);
    put(dir / "d3plot", b);
    return error_of(dir / "d3plot");
  };
  EXPECT_NE(with_word(kWordNumnp, 2000000000).find("node coordinates"), std::string::npos);
  EXPECT_NE(with_word(kWordNumnp, -5).find("NUMNP"), std::string::npos);
  EXPECT_NE(with_word(kWordNv2d, 4).find("NV2D"), std::string::npos);
  EXPECT_NE(with_word(kWordExtra, 100000).find("EXTRA"), std::string::npos);
  EXPECT_NE(with_word(kWordNdim, 3).find("packed"), std::string::npos);
  EXPECT_NE(with_word(kWordIt, 7).find("IT"), std::string::npos);
  EXPECT_NE(with_word(kWordNmsph, 10).find("SPH"), std::string::npos);
}

// Random corruption of the root file: the reader either succeeds or throws std::runtime_error; it must
// not crash, hang or attempt allocations beyond the file (the test would die or time out).
TEST(D3plotReaderErrors, RandomCorruptionNeverCrashes) {
  TempDir dir("fuzz");
  write_small(dir / "d3plot", 2);
  const std::vector<char> good = bytes_of(dir / "d3plot");
  std::mt19937 rng(99);
  int errors = 0, reads = 0;
  for (int round = 0; round < 400; ++round) {
    std::vector<char> b = good;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      const std::size_t word = rng() % 300;  // control block, geometry, ids, titles
      const std::int32_t value = (rng() % 3 == 0) ? static_cast<std::int32_t>(rng()) : static_cast<std::int32_t>(rng() % 200) - 50;
      std::memcpy(b.data() + 4 * word, &value, 4);
    }
    put(dir / "d3plot", b);
    try {
      D3plotReader r(dir / "d3plot");
      for (std::size_t k = 0; k < r.state_count(); ++k) r.read_state(k);
      ++reads;
    } catch (const std::runtime_error&) {
      ++errors;
    }
  }
  EXPECT_EQ(errors + reads, 400);
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace valsalva::output
