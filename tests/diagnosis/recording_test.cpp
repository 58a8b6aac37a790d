// The recording readers: good files read, every kind of bad input a file:line error, the overlap check.
#include "diagnosis/recording.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace valsalva::diagnosis {
namespace {

/// The first diagnostic's text, or "" when there is none.
std::string first_error(const deck::Diagnostics& d) { return d.all().empty() ? "" : d.all()[0].format(); }

std::string goa_error(const std::string& text) {
  deck::Diagnostics d;
  parse_goa_csv(text, "rec.csv", d);
  EXPECT_FALSE(d.ok()) << text;
  return first_error(d);
}

TEST(DiagnosisRecording, ReadsGoaWithGapsSpacesAndCRLF) {
  deck::Diagnostics d;
  const GoaRecording r =
      parse_goa_csv(" Time_s , GOA_cm2\r\n0,0.25\r\n0.001,0.255\r\n\r\n0.004, 1.5e0\r\n", "rec.csv", d);
  ASSERT_TRUE(d.ok()) << first_error(d);
  ASSERT_EQ(r.t.size(), 3u);
  EXPECT_DOUBLE_EQ(r.t[2], 0.004);
  EXPECT_DOUBLE_EQ(r.goa[2], 1.5);
  EXPECT_EQ(r.line[2], 5u);
  EXPECT_EQ(r.path, "rec.csv");
}

TEST(DiagnosisRecording, ReadsPressuresNegativeAllowed) {
  deck::Diagnostics d;
  const PressureRecording p = parse_pressure_csv("time_s,lvp_mmhg,ap_mmhg\n0,-2.5,80\n0.01,10,79.5\n", "p.csv", d);
  ASSERT_TRUE(d.ok()) << first_error(d);
  ASSERT_EQ(p.t.size(), 2u);
  EXPECT_DOUBLE_EQ(p.lvp[0], -2.5);
  EXPECT_DOUBLE_EQ(p.ap[1], 79.5);
}

TEST(DiagnosisRecording, BadInputIsFileLineError) {
  EXPECT_EQ(goa_error("t,goa\n0,1\n"),
            "rec.csv:1: error: the header is 't,goa'; expected the columns 'time_s,goa_cm2'");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.001,abc\n0.002,1\n"),
            "rec.csv:3: error: goa_cm2 is 'abc'; expected a finite number");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.001,nan\n0.002,1\n"),
            "rec.csv:3: error: goa_cm2 is 'nan'; expected a finite number");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.001,\n0.002,1\n"),
            "rec.csv:3: error: goa_cm2 is ''; expected a finite number");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.001,-0.005\n0.002,1\n"),
            "rec.csv:3: error: goa_cm2 is -0.005 (negative); expected an area >= 0");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.002,1\n0.002,1\n"),
            "rec.csv:4: error: time_s 0.002 does not increase (line 3 has 0.002); expected strictly increasing times");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n0.001,1,2\n0.002,1\n"),
            "rec.csv:3: error: 3 cells; expected 2 (time_s,goa_cm2)");
  EXPECT_EQ(goa_error("time_s,goa_cm2\n0,1\n"),
            "rec.csv:2: error: 1 sample(s); expected at least two rows under the header");
  EXPECT_EQ(goa_error(""), "rec.csv: error: the file is empty; expected the header 'time_s,goa_cm2' and samples");
  deck::Diagnostics d;
  parse_pressure_csv("time_s,lvp_mmhg\n0,1\n", "p.csv", d);
  EXPECT_EQ(first_error(d),
            "p.csv:1: error: the header is 'time_s,lvp_mmhg'; expected the columns 'time_s,lvp_mmhg,ap_mmhg'");
  parse_pressure_csv("time_s,lvp_mmhg,ap_mmhg\n0,1,inf\n0.1,1,2\n", "p2.csv", d);
  EXPECT_EQ(d.all().back().format(), "p2.csv:2: error: ap_mmhg is 'inf'; expected a finite number");
}

// Many bad rows: the reader stops at the Diagnostics' limit instead of throwing.
TEST(DiagnosisRecording, ManyErrorsStopAtTheLimit) {
  std::string text = "time_s,goa_cm2\n";
  for (int i = 0; i < 100; ++i) text += std::to_string(i) + ",x\n";
  deck::Diagnostics d(20);
  EXPECT_NO_THROW(parse_goa_csv(text, "rec.csv", d));
  EXPECT_EQ(d.error_count(), 20);
}

TEST(DiagnosisRecording, FileAndOverlap) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "valsalva_diagnosis_rec.csv";
  std::ofstream(path) << "time_s,goa_cm2\n1.0,0.3\n1.001,0.3\n1.002,0.31\n";
  deck::Diagnostics d;
  const GoaRecording r = read_goa_csv(path.string(), d);
  ASSERT_TRUE(d.ok()) << first_error(d);
  ASSERT_EQ(r.t.size(), 3u);
  EXPECT_TRUE(check_overlap(r.t, r.line, r.path, 0, 1.0015, d));
  EXPECT_FALSE(check_overlap(r.t, r.line, r.path, 0, 0.8, d));
  EXPECT_EQ(first_error(d), path.string() +
                                ":2: error: the recording spans [1, 1.002] s and does not overlap the "
                                "deck's time [0, 0.8] s; expected samples within it (one beat from the "
                                "deck's time 0)");
  deck::Diagnostics d2;
  EXPECT_FALSE(check_overlap(r.t, r.line, r.path, 1.5, 2, d2));
  EXPECT_EQ(d2.all().at(0).line, 4u);  // the recording ends before the interval: its last line
  std::filesystem::remove(path);
  deck::Diagnostics d3;
  read_goa_csv(path.string(), d3);
  EXPECT_EQ(first_error(d3), path.string() + ": error: cannot open the file; expected a readable CSV file");
}

}  // namespace
}  // namespace valsalva::diagnosis
