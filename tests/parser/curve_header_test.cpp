// *DEFINE_CURVE card 1: the one layout table (deck::kCurveHeader) agrees with the keyword
// declaration the reader reads by position, and set_header applies LS-DYNA's blank rules.
#include <gtest/gtest.h>

#include <string_view>

#include "parser/deck.hpp"
#include "parser/keyword_spec.hpp"

using namespace valsalva::deck;

TEST(CurveHeader, TableMatchesTheDeclaredCardOne) {
  const auto* spec = valsalva::deck::KeywordRegistry::standard().find("*DEFINE_CURVE");
  ASSERT_NE(spec, nullptr);
  ASSERT_FALSE(spec->cards.empty());
  const auto& f = spec->cards[0].fields;
  ASSERT_EQ(f.size(), kCurveHeader.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    EXPECT_EQ(f[k].name, std::string_view(kCurveHeader[k].name)) << k;
    EXPECT_EQ(f[k].type == FieldType::Int, kCurveHeader[k].integer) << k;
    EXPECT_EQ(f[k].def, kCurveHeader[k].blank) << k;
  }
}

TEST(CurveHeader, SetHeaderAppliesBlankScaleFactorsAndReadsBack) {
  Curve c;
  for (int k = 0; k < 8; ++k) c.set_header(k, 0);
  EXPECT_EQ(c.sfa, 1);  // SFA, SFO: 0 means 1
  EXPECT_EQ(c.sfo, 1);
  EXPECT_EQ(c.offa, 0);
  const double v[8] = {12, 1, 0.5, 2, -0.25, 3, 6, 100};
  for (int k = 0; k < 8; ++k) c.set_header(k, v[k]);
  EXPECT_EQ(c.id, 12);
  EXPECT_EQ(c.dattyp, 6);
  EXPECT_EQ(c.lcint, 100);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(c.header(k), v[k]) << k;
}
