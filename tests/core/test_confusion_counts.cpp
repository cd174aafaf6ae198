// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/confusion_counts.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace reuleaux {
namespace {

// The Wilson interval is the set of proportions p that a score test at quantile z does not
// reject: (x/n - p)^2 <= z^2 p (1 - p) / n. Its bounds are the roots of that quadratic, so each
// bound must satisfy the equality (or be clamped to 0 or 1 when x = 0 or x = n).
TEST(WilsonInterval, BoundsSolveTheScoreTestEquation) {
  for (const auto& [x, n] : {std::pair<int, int>{1, 10}, {5, 10}, {37, 40}, {712, 1000}}) {
    const Interval ci =
        wilson_interval(static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(n));
    const double ph = static_cast<double>(x) / n;
    for (const double p : {ci.lower, ci.upper}) {
      EXPECT_NEAR((ph - p) * (ph - p), kZ95 * kZ95 * p * (1.0 - p) / n, 1e-12) << x << "/" << n;
    }
    EXPECT_LT(ci.lower, ph);
    EXPECT_GT(ci.upper, ph);
  }
  // Textbook value: 5 of 10 at 95 % gives 0.2366 .. 0.7634.
  const Interval half = wilson_interval(5, 10);
  EXPECT_NEAR(half.lower, 0.2366, 1e-4);
  EXPECT_NEAR(half.upper, 0.7634, 1e-4);
  // No successes: the lower bound is 0, the upper z^2 / (n + z^2).
  const Interval none = wilson_interval(0, 20);
  EXPECT_DOUBLE_EQ(none.lower, 0.0);
  EXPECT_NEAR(none.upper, kZ95 * kZ95 / (20 + kZ95 * kZ95), 1e-12);
  const Interval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
  // It narrows like 1 / sqrt(n) (up to the z^2 / n terms).
  const Interval a = wilson_interval(500, 1000);
  const Interval b = wilson_interval(50000, 100000);
  EXPECT_NEAR((a.upper - a.lower) / (b.upper - b.lower), 10.0, 0.05);
}

TEST(ConfusionCounts, RatesAndIntervalsFollowTheCounts) {
  ConfusionCounts c;
  for (int i = 0; i < 30; ++i) {
    c.add(true, true);
  }
  for (int i = 0; i < 10; ++i) {
    c.add(true, false);
  }
  for (int i = 0; i < 50; ++i) {
    c.add(false, false);
  }
  for (int i = 0; i < 10; ++i) {
    c.add(false, true);
  }
  EXPECT_EQ(c.true_positive, 30U);
  EXPECT_EQ(c.false_positive, 10U);
  EXPECT_EQ(c.true_negative, 50U);
  EXPECT_EQ(c.false_negative, 10U);
  EXPECT_EQ(c.total(), 100U);
  EXPECT_DOUBLE_EQ(c.accuracy(), 0.8);
  EXPECT_DOUBLE_EQ(c.precision(), 0.75);
  EXPECT_DOUBLE_EQ(c.recall(), 0.75);
  EXPECT_DOUBLE_EQ(c.false_positive_rate(), 10.0 / 60.0);
  EXPECT_DOUBLE_EQ(c.precision_interval().lower, wilson_interval(30, 40).lower);
  EXPECT_DOUBLE_EQ(c.recall_interval().upper, wilson_interval(30, 40).upper);
  EXPECT_DOUBLE_EQ(c.accuracy_interval().lower, wilson_interval(80, 100).lower);
  EXPECT_DOUBLE_EQ(c.false_positive_rate_interval().upper, wilson_interval(10, 60).upper);
  const ConfusionCounts none;
  EXPECT_EQ(none.precision(), 0.0);
  EXPECT_EQ(none.recall_interval().upper, 1.0);
}

}  // namespace
}  // namespace reuleaux
