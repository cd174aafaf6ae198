// SPDX-License-Identifier: BSD-3-Clause
#include "format.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace reuleaux::cli {
namespace {

TEST(FormatNumber, RoundingNoiseIsZero) {
  EXPECT_EQ(format_number(6.04785e-17), "0");
  EXPECT_EQ(format_number(-3e-13), "0");
  EXPECT_EQ(format_number(0.0), "0");
}

TEST(FormatNumber, SignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.333333");
  EXPECT_EQ(format_number(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(format_number(-12.25), "-12.25");
  EXPECT_EQ(format_number(1234567.0), "1.23457e+06");
  EXPECT_EQ(format_number(1e-9), "1e-09");  // small but not noise: kept
}

TEST(FormatNumber, NonFinite) {
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(FormatFixed, NegativeZeroPrintsUnsigned) {
  EXPECT_EQ(format_fixed(-0.00001, 3), "0.000");
  EXPECT_EQ(format_fixed(-0.0, 1), "0.0");
  EXPECT_EQ(format_fixed(-0.25, 1), "-0.2");  // printf rounds half to even: still negative
  EXPECT_EQ(format_fixed(2.346, 2), "2.35");
}

TEST(Count, Plurals) {
  EXPECT_EQ(count(0, "solution"), "0 solutions");
  EXPECT_EQ(count(1, "solution"), "1 solution");
  EXPECT_EQ(count(2, "solution"), "2 solutions");
  EXPECT_EQ(count(1, "axis", "axes"), "1 axis");
  EXPECT_EQ(count(3, "axis", "axes"), "3 axes");
}

}  // namespace
}  // namespace reuleaux::cli
