// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include "support/planar.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;

RobotModel wide_arm() {
  // Two revolute joints: the first spans [-2 pi, 2 pi], the second [-pi/2, pi/2].
  std::vector<Link> links{{"a", {}, {}, {}, {}}, {"b", {}, {}, {}, {}}, {"c", {}, {}, {}, {}}};
  Joint j1;
  j1.name = "j1";
  j1.type = JointType::Revolute;
  j1.parent_link = 0;
  j1.child_link = 1;
  j1.axis = Vector3::UnitZ();
  j1.limits = {true, -2 * kPi, 2 * kPi, 1, 1};
  Joint j2 = j1;
  j2.name = "j2";
  j2.parent_link = 1;
  j2.child_link = 2;
  j2.limits = {true, -kPi / 2, kPi / 2, 1, 1};
  return RobotModel("wide", std::move(links), {j1, j2}, "wide_arm()");
}

TEST(AppendSolution, AddsEveryTwoPiEquivalentWithinLimits) {
  const RobotModel model = wide_arm();
  const KinematicChain chain(model, {"a", "c", Pose::Identity(), {}});
  IkResult result;
  result.reset(2);
  JointVector q(2);
  q << 0.5, 0.25;
  EXPECT_EQ(append_solution(chain, q, result), 2U);  // 0.5 and 0.5 - 2 pi
  ASSERT_EQ(result.count, 2U);
  EXPECT_EQ(result.status, IkStatus::Solved);
  EXPECT_NEAR(result.solution(0)[0], 0.5 - 2 * kPi, 1e-12);
  EXPECT_NEAR(result.solution(1)[0], 0.5, 1e-12);
  // The same solution given as q + 2 pi adds nothing new.
  q[0] += 2 * kPi;
  EXPECT_EQ(append_solution(chain, q, result), 0U);
  // Outside the second joint's range: no equivalent fits.
  q << 0.1, 2.0;
  EXPECT_EQ(append_solution(chain, q, result), 0U);
  EXPECT_EQ(result.count, 2U);
}

TEST(AppendSolution, EndpointsWithinToleranceAreClampedAndCounted) {
  const RobotModel model = wide_arm();
  const KinematicChain chain(model, {"a", "c", Pose::Identity(), {}});
  IkResult result;
  result.reset(2);
  JointVector q(2);
  q << 2 * kPi, kPi / 2 + 1e-12;
  // 2 pi, 0 and -2 pi all lie within [-2 pi, 2 pi].
  EXPECT_EQ(append_solution(chain, q, result), 3U);
  for (std::size_t k = 0; k < result.count; ++k) {
    EXPECT_TRUE(chain.within_limits(result.solution(k), 0.0));
  }
}

RobotModel arm_with_limits(double lower, double upper) {
  RobotModel wide = wide_arm();
  std::vector<Joint> joints = wide.joints();
  for (Joint& j : joints) {
    j.limits.lower = lower;
    j.limits.upper = upper;
  }
  return RobotModel("limits", wide.links(), std::move(joints), "arm_with_limits()");
}

TEST(ChainLimits, RangesThatGiveTooManyEquivalentsAreRefusedWithTheCount) {
  // +-1e3 rad: floor(2000 / 2 pi) + 1 = 319 equivalents per joint, 319^2 > 65536.
  const RobotModel wide = arm_with_limits(-1e3, 1e3);
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(wide, {"a", "c", Pose::Identity(), {}});
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("arm_with_limits()"), HasSubstr("101761 equivalents"),
                                 HasSubstr("narrow the limits"))));
  // +-60 rad: at most 20 per joint, 400 in all: accepted. 0.25 + 2 pi k lies in [-60, 60]
  // for k = -9 .. 9, so append_solution adds 19 x 19 solutions.
  const RobotModel ok = arm_with_limits(-60.0, 60.0);
  const KinematicChain chain(ok, {"a", "c", Pose::Identity(), {}});
  IkResult result;
  result.reset(2);
  const JointVector q = JointVector::Constant(2, 0.25);
  std::size_t per_joint = 0;
  for (int k = -20; k <= 20; ++k) {
    per_joint += std::abs(0.25 + 2 * kPi * k) <= 60.0 ? 1U : 0U;
  }
  EXPECT_EQ(append_solution(chain, q, result), per_joint * per_joint);
  EXPECT_EQ(count_equivalents(chain, q), per_joint * per_joint);
}

TEST(ChainLimits, LimitsWhereTwoPiIsLostOrNotFiniteAreRefused) {
  // At 1e17, v + 2 pi == v: stepping by 2 pi would never end.
  for (const double limit : {1e17, 1e308}) {
    const RobotModel model = arm_with_limits(limit, limit);
    EXPECT_THAT(
        [&] {
          (void)KinematicChain(model, {"a", "c", Pose::Identity(), {}});
        },
        ThrowsMessage<Error>(AllOf(HasSubstr("joint 'j1' limits"), HasSubstr("exceed"))))
        << limit;
  }
}

TEST(EquivalentsFrom, IsAClosedFormThatEndsForAnyInput) {
  EXPECT_EQ(equivalents_from(0.0, 0.0, 1e-9), 1);
  EXPECT_EQ(equivalents_from(-kPi, kPi, 1e-9), 2);  // -pi and pi
  EXPECT_EQ(equivalents_from(0.0, 4 * kPi - 0.1, 1e-9), 2);
  // v + 2 pi == v here; the count is capped instead of looping.
  EXPECT_EQ(equivalents_from(1e17, 1e18, 1e-9), static_cast<int>(kMaxEquivalentsPerSolution));
  EXPECT_EQ(equivalents_from(0.0, std::numeric_limits<double>::quiet_NaN(), 1e-9), 1);
}

TEST(IkFactory, UnknownSpecificationIsNamed) {
  const RobotModel model = wide_arm();
  const KinematicChain chain(model, {"a", "c", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ik_solver(chain, "magic"); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("unknown IK solver 'magic'")));
}

}  // namespace
}  // namespace reuleaux
