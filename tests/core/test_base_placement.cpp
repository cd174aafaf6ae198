// SPDX-License-Identifier: BSD-3-Clause
// Orientation averaging, solution scores, greedy set cover and task paths.

#include "reuleaux/core/base_placement.hpp"
#include "reuleaux/core/error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(AverageOrientation, RotationsAboutACommonAxisAverageToTheMeanAngle) {
  const Vector3 axis = Vector3(1.0, -2.0, 0.5).normalized();
  std::mt19937_64 rng(11);
  std::bernoulli_distribution flip(0.5);
  std::vector<Eigen::Quaterniond> q;
  const double mean = 0.7;
  for (const double d : {-0.3, -0.1, 0.0, 0.1, 0.3}) {
    Eigen::Quaterniond r(Eigen::AngleAxisd(mean + d, axis));
    if (flip(rng)) {
      r.coeffs() = -r.coeffs();  // same rotation, other sign
    }
    q.push_back(r);
  }
  const Eigen::Quaterniond avg = average_orientation(q);
  EXPECT_LT(angle_between(avg, Eigen::Quaterniond(Eigen::AngleAxisd(mean, axis))), 1e-9);
  EXPECT_GE(avg.w(), 0.0);
  // Not the original tool's constant answer.
  EXPECT_GT(angle_between(avg, Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)), 0.1);
}

TEST(AverageOrientation, IsInvariantToSignsAndHonoursWeights) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    Eigen::Quaterniond neg = r;
    neg.coeffs() = -neg.coeffs();
    const std::vector<Eigen::Quaterniond> same{r, neg, r};
    EXPECT_LT(angle_between(average_orientation(same), r), 1e-9);
  }
  // Two rotations about z: weights 3 : 1 give the weighted mean angle for close rotations
  // (the chordal mean is exactly that angle's direction only for equal weights; check the
  // ordering and the equal-weight midpoint).
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.0, Vector3::UnitZ()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(0.4, Vector3::UnitZ()));
  const std::vector<Eigen::Quaterniond> ab{a, b};
  const std::vector<double> equal{1.0, 1.0};
  const std::vector<double> skew{3.0, 1.0};
  EXPECT_LT(angle_between(average_orientation(ab, equal),
                          Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vector3::UnitZ()))),
            1e-9);
  const Eigen::Quaterniond w = average_orientation(ab, skew);
  EXPECT_LT(angle_between(w, a), angle_between(w, b));
  EXPECT_TRUE(average_orientation({}).isApprox(Eigen::Quaterniond::Identity()));
}

TEST(JointLimitDistance, IsOneAtMidRangeAndZeroAtALimit) {
  const Eigen::Vector2d lo(-1.0, 0.0);
  const Eigen::Vector2d hi(1.0, 4.0);
  EXPECT_DOUBLE_EQ(joint_limit_distance(Eigen::Vector2d(0.0, 2.0), lo, hi), 1.0);
  EXPECT_DOUBLE_EQ(joint_limit_distance(Eigen::Vector2d(1.0, 0.0), lo, hi), 0.0);
  // 4 (q - lo)(hi - q) / (hi - lo)^2 = 4 * 0.5 * 1.5 / 4 = 0.75 for q = -0.5; 4*1*3/16 = 0.75.
  EXPECT_DOUBLE_EQ(joint_limit_distance(Eigen::Vector2d(-0.5, 1.0), lo, hi), 0.75);
}

TEST(CombineScores, ProductAndWeightedSum) {
  ScoreOptions o;
  EXPECT_DOUBLE_EQ(combine_scores({}, o), 1.0);
  o.terms = {{SolutionMetric::Manipulability, 1.0}, {SolutionMetric::JointLimitDistance, 2.0}};
  const std::vector<double> v{0.5, 0.4};
  EXPECT_DOUBLE_EQ(combine_scores(v, o), 0.5 * 0.4 * 0.4);
  o.combination = ScoreCombination::WeightedSum;
  EXPECT_DOUBLE_EQ(combine_scores(v, o), (0.5 + 2.0 * 0.4) / 3.0);
}

TEST(GreedySetCover, PicksTheLargestGainFirstAndReportsTheUncovered) {
  // Elements 0..5; element 5 is in no set.
  const std::vector<std::vector<std::size_t>> sets{{0, 1}, {0, 1, 2, 3}, {3, 4}, {2}, {4}};
  const SetCover c = greedy_set_cover(sets, 6);
  EXPECT_EQ(c.chosen, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(c.uncovered, (std::vector<std::size_t>{5}));
  // Ties go to the higher priority.
  const std::vector<std::vector<std::size_t>> tie{{0}, {0}};
  const std::vector<double> priority{1.0, 2.0};
  EXPECT_EQ(greedy_set_cover(tie, 1, priority).chosen, (std::vector<std::size_t>{1}));
}

TEST(SamplePath, LineIsSplitEvenlyWithSlerpedOrientation) {
  TaskPath path;
  path.T_world_start.translation() = Vector3(1.0, 2.0, 3.0);
  LineSegment line;
  line.end = Vector3(1.0, 2.25, 3.0);
  line.end_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Vector3::UnitX()));
  path.segments.emplace_back(line);
  const std::vector<Pose> poses = sample_path(path, 0.1, 10.0);
  ASSERT_EQ(poses.size(), 4U);  // 0.25 m in ceil(2.5) = 3 parts, plus the start
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const double s = static_cast<double>(k) / 3.0;
    EXPECT_TRUE(poses[k].translation().isApprox(Vector3(1.0, 2.0 + 0.25 * s, 3.0), 1e-12));
    EXPECT_NEAR(Eigen::AngleAxisd(poses[k].linear()).angle(), s, 1e-9);
  }
}

TEST(SamplePath, ArcKeepsTheRadiusAndTurnsTheTool) {
  TaskPath path;
  path.T_world_start.translation() = Vector3(2.0, 0.0, 0.5);
  ArcSegment arc;
  arc.centre = Vector3(1.0, 0.0, 0.0);
  arc.axis = Vector3(0.0, 0.0, 2.0);
  arc.angle_rad = std::numbers::pi / 2;
  path.segments.emplace_back(arc);
  const std::vector<Pose> poses = sample_path(path, 0.2, 1.0);
  // Arc length pi/2 * 1 m = 1.571 m -> 8 parts.
  ASSERT_EQ(poses.size(), 9U);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const double a = std::numbers::pi / 2 * static_cast<double>(k) / 8.0;
    EXPECT_TRUE(
        poses[k].translation().isApprox(Vector3(1.0 + std::cos(a), std::sin(a), 0.5), 1e-12));
    EXPECT_NEAR(std::atan2(poses[k].linear()(1, 0), poses[k].linear()(0, 0)), a, 1e-12);
  }
  EXPECT_THAT([&] { (void)sample_path(path, 0.0); },
              ThrowsMessage<Error>(HasSubstr("step must be > 0")));
}

}  // namespace
}  // namespace reuleaux
