// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include "support/planar.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

namespace reuleaux {
namespace {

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

TEST(IkFactory, UnknownSpecificationIsNamed) {
  const RobotModel model = wide_arm();
  const KinematicChain chain(model, {"a", "c", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ik_solver(chain, "magic"); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("unknown IK solver 'magic'")));
}

}  // namespace
}  // namespace reuleaux
