// SPDX-License-Identifier: BSD-3-Clause
// The one number reader of the text formats: decimal and YAML spellings, nothing else.

#include "io/number_text.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace reuleaux {
namespace {

TEST(NumberText, ReadsDecimalsWithOrWithoutALeadingDigitAndSign) {
  EXPECT_EQ(io::parse_double(".4"), 0.4);
  EXPECT_EQ(io::parse_double("-.5"), -0.5);
  EXPECT_EQ(io::parse_double("+2"), 2.0);
  EXPECT_EQ(io::parse_double("1e-3"), 1e-3);
  EXPECT_EQ(io::parse_double("-0"), 0.0);
  EXPECT_EQ(io::parse_double("3."), 3.0);
}

TEST(NumberText, ReadsYamlInfinityAndNanInEveryCasing) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* s : {".inf", ".Inf", ".INF", "+.inf", "inf"}) {
    EXPECT_EQ(io::parse_double(s), inf) << s;
  }
  EXPECT_EQ(io::parse_double("-.Inf"), -inf);
  for (const char* s : {".nan", ".NaN", ".NAN", "nan"}) {
    const auto v = io::parse_double(s);
    ASSERT_TRUE(v.has_value()) << s;
    EXPECT_TRUE(std::isnan(*v)) << s;
  }
}

TEST(NumberText, OutOfRangeDecimalsBecomeWhatTheyRoundTo) {
  EXPECT_EQ(io::parse_double("1e999"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(io::parse_double("-1e999"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(io::parse_double("1e-999"), 0.0);
}

TEST(NumberText, RefusesEverythingElse) {
  for (const char* s :
       {"", "-", "+-1", "--1", "1 ", " 1", "0x10", "1e", "1,5", ".", "pi", ".infx", "1.2.3"}) {
    EXPECT_FALSE(io::parse_double(s).has_value()) << "'" << s << "'";
  }
}

TEST(NumberText, SplitsWhitespaceSeparatedLists) {
  EXPECT_EQ(io::parse_doubles(" 0  .5\t-1e2\n"), (std::vector<double>{0.0, 0.5, -100.0}));
  EXPECT_EQ(io::parse_doubles(""), std::vector<double>{});
  EXPECT_FALSE(io::parse_doubles("1 two 3").has_value());
}

}  // namespace
}  // namespace reuleaux
