// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

using test::pose_near;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kPi = std::numbers::pi;
// The solver converges to 1e-6 m / 1e-6 rad by default; allow for rounding in the check.
constexpr double kTolM = 1.5e-6;
constexpr double kTolRad = 1.5e-6;

struct NamedChain {
  std::string name;
  std::filesystem::path urdf;
  std::string base;
  std::string tip;
};

std::vector<NamedChain> real_arms() {
  return {
      {"panda", test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8"},
      {"iiwa14", test::shared_robot("iiwa14/iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee"},
      {"ur5", test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0"},
      {"fetch_arm", test::shared_robot("fetch/fetch.urdf"), "torso_lift_link", "gripper_link"},
  };
}

/// Every solution in `result` reaches `target` and lies within the limits.
::testing::AssertionResult all_solutions_valid(const KinematicChain& chain, const IkResult& result,
                                               const Pose& target, KinematicsWorkspace& kin) {
  for (std::size_t k = 0; k < result.count; ++k) {
    const JointVector q = result.solution(k);
    if (!chain.within_limits(q, 0.0)) {
      return ::testing::AssertionFailure()
             << "solution " << k << " outside the limits: " << q.transpose();
    }
    const auto near = pose_near(forward_kinematics(chain, q, kin), target, kTolM, kTolRad);
    if (!near) {
      return ::testing::AssertionFailure() << "solution " << k << ": " << near.message();
    }
  }
  return ::testing::AssertionSuccess();
}

/// Solves FK images of random in-limit configurations; expects a success rate >= 99.5 % and
/// checks every returned solution.
void expect_round_trips(const KinematicChain& chain, int poses, std::uint64_t seed) {
  const auto solver = make_numeric_solver(chain);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(seed);
  int solved = 0;
  for (int k = 0; k < poses; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    const Pose target = forward_kinematics(chain, q, kin);
    solver->solve(target, *ws, result);
    EXPECT_NE(result.status, IkStatus::OutOfReach)
        << "reachable pose rejected: q = " << q.transpose();
    if (result.status == IkStatus::Solved) {
      ++solved;
      EXPECT_EQ(result.count, 1U);
      EXPECT_TRUE(all_solutions_valid(chain, result, target, kin));
    }
  }
  EXPECT_GE(solved, static_cast<int>(std::ceil(0.995 * poses)))
      << chain.robot_name() << ": solved " << solved << " of " << poses;
}

TEST(NumericIk, RealArmsSolveRandomReachablePoses) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  std::uint64_t seed = 1;
  for (const NamedChain& arm : real_arms()) {
    SCOPED_TRACE(arm.name);
    const RobotModel model = io::load_urdf(arm.urdf).model;
    const KinematicChain chain(model, {arm.base, arm.tip, Pose::Identity(), {}});
    expect_round_trips(chain, test::scaled(2000), seed++);
  }
}

/// `config` with joints moved to a limit (lower or upper at random): each bounded joint with
/// probability `probability`. Continuous joints have no limit to sit at and stay.
JointVector at_limits(const KinematicChain& chain, JointVector q, double probability,
                      std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool at_limit = u(rng) < probability;
    const bool upper = u(rng) < 0.5;
    if (at_limit && chain.joints()[static_cast<std::size_t>(i)].type != JointType::Continuous) {
      q[i] = upper ? chain.upper_limits()[i] : chain.lower_limits()[i];
    }
  }
  return q;
}

// Reachable poses whose configurations have joints at their limits (half of them, then all):
// the solution lies on the boundary of the joint box, where a projected descent stalls unless
// it holds the blocked joints.
TEST(NumericIk, PosesWithJointsAtTheirLimitsAreSolved) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const std::vector<NamedChain> arms{
      {"pr2_arm", test::shared_robot("pr2/pr2.urdf"), "torso_lift_link", "r_wrist_roll_link"},
      {"panda", test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8"},
      {"iiwa14", test::shared_robot("iiwa14/iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee"},
  };
  const int poses = test::scaled(400);
  std::uint64_t seed = 31;
  for (const NamedChain& arm : arms) {
    const RobotModel model = io::load_urdf(arm.urdf).model;
    const KinematicChain chain(model, {arm.base, arm.tip, Pose::Identity(), {}});
    const auto solver = make_numeric_solver(chain);
    const auto ws = solver->make_workspace();
    KinematicsWorkspace kin(chain);
    IkResult result;
    for (const double probability : {0.5, 1.0}) {
      SCOPED_TRACE(arm.name + (probability < 1.0 ? ", some joints at limits" : ", all"));
      std::mt19937_64 rng(seed++);
      int solved = 0;
      for (int k = 0; k < poses; ++k) {
        const JointVector q =
            at_limits(chain, test::random_configuration(chain, rng), probability, rng);
        const Pose target = forward_kinematics(chain, q, kin);
        solver->solve(target, *ws, result);
        if (result.status == IkStatus::Solved) {
          ++solved;
          EXPECT_TRUE(all_solutions_valid(chain, result, target, kin));
        }
      }
      EXPECT_GE(solved, static_cast<int>(std::ceil(0.995 * poses)))
          << "solved " << solved << " of " << poses;
    }
  }
}

// A configuration from the field that the solver used to miss: several PR2 arm joints close
// to their limits.
TEST(NumericIk, Pr2ArmConfigurationNearItsLimitsIsSolved) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel model = io::load_urdf(test::shared_robot("pr2/pr2.urdf")).model;
  const KinematicChain chain(model, {"torso_lift_link", "r_wrist_roll_link", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 7U);
  JointVector q(7);
  q << -2.16638, 1.394709, -3.773656, -0.805619, -0.307331, -0.344661, 0.188242;
  ASSERT_TRUE(chain.within_limits(q, 0.0));
  KinematicsWorkspace kin(chain);
  const Pose target = forward_kinematics(chain, q, kin);
  const auto solver = make_numeric_solver(chain);
  const auto ws = solver->make_workspace();
  IkResult result;
  solver->solve(target, *ws, result);
  ASSERT_EQ(result.status, IkStatus::Solved);
  EXPECT_TRUE(all_solutions_valid(chain, result, target, kin));
}

TEST(NumericIk, BundledArm7SolvesRandomReachablePoses) {
  const RobotModel model = io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model;
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 7U);
  expect_round_trips(chain, test::scaled(2000), 7);
}

TEST(NumericIk, PrismaticTorsoAndToolOffset) {
  // Torso lift (prismatic) + 6-DOF arm, with a tool offset: 7 DOF of mixed joint types.
  const RobotModel model =
      io::load_urdf(test::bundled("robots/mobile_manipulator/mobile_manipulator.urdf")).model;
  Pose T_tip_tool = Pose::Identity();
  T_tip_tool.translation() = Vector3(0.0, 0.02, 0.12);
  T_tip_tool.linear() = Eigen::AngleAxisd(0.3, Vector3::UnitX()).toRotationMatrix();
  const KinematicChain chain(model, {"base_link", "arm_tool0", T_tip_tool, {}});
  ASSERT_EQ(chain.joints().front().type, JointType::Prismatic);
  expect_round_trips(chain, test::scaled(500), 11);
}

TEST(NumericIk, RevolutePrismaticChainMatchesClosedForm) {
  // joint1 about z at the origin, joint2 sliding along x from 0.5 m; the tip 0.3 m further.
  // A planar pose has exactly one solution: q1 is the tip's heading, q2 = |p| - 0.8.
  const RobotModel model = io::load_urdf(test::test_data("planar_2r_prismatic.urdf")).model;
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 2U);
  NumericIkOptions options;
  options.max_solutions = 4;
  const auto solver = make_numeric_solver(chain, options);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(3);
  for (int k = 0; k < test::scaled(200); ++k) {
    const Pose target = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    solver->solve(target, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved);
    ASSERT_EQ(result.count, 1U);
    const Vector3 p = target.translation();
    EXPECT_NEAR(result.solution(0)[0], std::atan2(p.y(), p.x()), 1e-5);
    EXPECT_NEAR(result.solution(0)[1], p.norm() - 0.8, 1e-5);
  }
}

TEST(NumericIk, Planar3RFindsBothElbowSolutions) {
  // l1 = 0.5, l2 = 0.4, l3 = 0.3: the wrist point is the tip minus l3 along the heading, and the
  // 2R sub-arm reaches it with the elbow on either side (both inside the +-pi limits).
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  NumericIkOptions options;
  options.max_solutions = 4;
  const auto solver = make_numeric_solver(chain, options);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(5);
  int checked = 0;
  while (checked < test::scaled(200)) {
    const JointVector q = test::random_configuration(chain, rng);
    if (std::abs(std::sin(q[1])) < 0.1) {
      continue;  // near the stretched/folded singularity the two branches merge
    }
    ++checked;
    const Pose target = forward_kinematics(chain, q, kin);
    const double heading = std::atan2(target.linear()(1, 0), target.linear()(0, 0));
    const Vector3 w = target.translation() - 0.3 * Vector3(std::cos(heading), std::sin(heading), 0);
    const double c2 = (w.squaredNorm() - 0.25 - 0.16) / (2 * 0.5 * 0.4);
    std::vector<JointVector> expected;
    for (double sign : {1.0, -1.0}) {
      JointVector e(3);
      e[1] = sign * std::acos(std::clamp(c2, -1.0, 1.0));
      e[0] =
          std::atan2(w.y(), w.x()) - std::atan2(0.4 * std::sin(e[1]), 0.5 + 0.4 * std::cos(e[1]));
      e[2] = heading - e[0] - e[1];
      for (Eigen::Index i = 0; i < 3; ++i) {
        e[i] = std::remainder(e[i], 2 * kPi);
      }
      expected.push_back(e);
    }
    solver->solve(target, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved);
    ASSERT_EQ(result.count, 2U) << "q = " << q.transpose();
    for (const JointVector& e : expected) {
      bool found = false;
      for (std::size_t s = 0; s < result.count; ++s) {
        JointVector d = result.solution(s) - e;
        for (Eigen::Index i = 0; i < 3; ++i) {
          d[i] = std::remainder(d[i], 2 * kPi);
        }
        // The pose converges to 1e-6; near-singular branches amplify that in joint space.
        found = found || d.cwiseAbs().maxCoeff() < 1e-4;
      }
      EXPECT_TRUE(found) << "closed-form solution " << e.transpose() << " not found";
    }
  }
}

TEST(NumericIk, RedundantArmReturnsSeveralDistinctSolutions) {
  const RobotModel model = io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model;
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  NumericIkOptions options;
  options.max_solutions = 8;
  const auto solver = make_numeric_solver(chain, options);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(13);
  for (int k = 0; k < test::scaled(50); ++k) {
    const Pose target = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    solver->solve(target, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved);
    EXPECT_EQ(result.count, 8U);
    EXPECT_TRUE(all_solutions_valid(chain, result, target, kin));
    for (std::size_t a = 0; a < result.count; ++a) {
      for (std::size_t b = a + 1; b < result.count; ++b) {
        EXPECT_GT((result.solution(a) - result.solution(b)).cwiseAbs().maxCoeff(),
                  options.distinct_tolerance);
      }
    }
  }
}

// With an acceptance test, the search goes on past the configurations it rejects: here every
// configuration near the one found first (a stand-in for a configuration in collision).
TEST(NumericIk, SearchGoesOnPastRejectedConfigurations) {
  const RobotModel model = io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model;
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_numeric_solver(chain);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult plain;
  IkResult filtered;
  std::mt19937_64 rng(17);
  int found_other = 0;
  const int poses = test::scaled(50);
  for (int k = 0; k < poses; ++k) {
    const Pose target = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    solver->solve(target, *ws, plain);
    ASSERT_EQ(plain.status, IkStatus::Solved);
    ASSERT_EQ(plain.count, 1U);
    const JointVector first = plain.solution(0);
    int calls = 0;
    filtered.accept = [&](const Eigen::Ref<const JointVector>& q) {
      ++calls;
      return (q - first).cwiseAbs().maxCoeff() > 0.2;
    };
    solver->solve(target, *ws, filtered);
    ASSERT_GE(filtered.count, 1U);
    EXPECT_TRUE(all_solutions_valid(chain, filtered, target, kin));
    // The same first descent, rejected, is still returned; the last one found is accepted.
    EXPECT_LT((filtered.solution(0) - first).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_GE(calls, 1);
    bool accepted = false;
    for (std::size_t s = 0; s < filtered.count; ++s) {
      accepted = accepted || (filtered.solution(s) - first).cwiseAbs().maxCoeff() > 0.2;
    }
    if (accepted) {
      // The search stopped at the first configuration it accepted.
      EXPECT_GT((filtered.solution(filtered.count - 1) - first).cwiseAbs().maxCoeff(), 0.2);
      ++found_other;
    }
  }
  // A redundant arm's self-motion leaves other configurations for almost every pose.
  EXPECT_GE(found_other, poses * 9 / 10);
}

TEST(NumericIk, SixDofArmReturnsSeveralBranches) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  // UR5 joints span +-2 pi, so each branch also comes with its 2 pi equivalents.
  const RobotModel model = io::load_urdf(test::shared_robot("ur5/ur5.urdf")).model;
  const KinematicChain chain(model, {"base_link", "tool0", Pose::Identity(), {}});
  NumericIkOptions options;
  options.max_solutions = 64;
  options.iteration_budget = 20000;
  const auto solver = make_numeric_solver(chain, options);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(17);
  for (int k = 0; k < test::scaled(20); ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    const Pose target = forward_kinematics(chain, q, kin);
    solver->solve(target, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved);
    EXPECT_GT(result.count, 2U);
    EXPECT_TRUE(all_solutions_valid(chain, result, target, kin));
    for (std::size_t a = 0; a < result.count; ++a) {
      for (std::size_t b = a + 1; b < result.count; ++b) {
        EXPECT_GT((result.solution(a) - result.solution(b)).cwiseAbs().maxCoeff(), 1e-6);
      }
    }
  }
}

TEST(NumericIk, TargetsBeyondReachAreRejectedAtOnce) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  const auto solver = make_numeric_solver(chain);
  const auto ws = solver->make_workspace();
  IkResult result;
  Pose target = Pose::Identity();
  target.translation() = Vector3(0.9, 0.9, 0.0);  // 1.27 m from the base; the arm spans 1.2 m
  solver->solve(target, *ws, result);
  EXPECT_EQ(result.status, IkStatus::OutOfReach);
  EXPECT_EQ(result.count, 0U);
  // Within the reach sphere but off the arm's plane: searched, not found.
  target.translation() = Vector3(0.5, 0.2, 0.1);
  solver->solve(target, *ws, result);
  EXPECT_EQ(result.status, IkStatus::NotConverged);
  EXPECT_EQ(result.count, 0U);
}

TEST(NumericIk, ReachBoundCoversSampledConfigurations) {
  const RobotModel model = io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model;
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const double bound = numeric_reach_bound(chain);
  const Vector3 centre = chain.fixed_transforms().front().translation();
  // Joint 1 sits 0.15 m above the base; the rest of the arm is 1.116 m long when stretched.
  EXPECT_NEAR(bound, 1.116, 0.03);
  EXPECT_GE(bound, 1.116 - 1e-12);
  EXPECT_LE(bound, chain.reach_radius() + centre.norm());
  KinematicsWorkspace kin(chain);
  std::mt19937_64 rng(19);
  for (int k = 0; k < test::scaled(5000); ++k) {
    const Pose T = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    ASSERT_LE((T.translation() - centre).norm(), bound);
  }
}

TEST(NumericIk, DeterministicAndIndependentOfWorkspaceHistory) {
  const RobotModel model = io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model;
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  NumericIkOptions options;
  options.max_solutions = 3;
  options.seed = 42;
  const auto a = make_numeric_solver(chain, options);
  const auto b = make_numeric_solver(chain, options);
  options.seed = 43;
  const auto c = make_numeric_solver(chain, options);
  const auto ws_reused = a->make_workspace();
  KinematicsWorkspace kin(chain);
  std::mt19937_64 rng(23);
  IkResult ra;
  IkResult rb;
  IkResult rc;
  bool any_seed_difference = false;
  for (int k = 0; k < test::scaled(100); ++k) {
    const Pose target = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    a->solve(target, *ws_reused, ra);  // workspace carries over from the previous query
    const auto ws_fresh = b->make_workspace();
    b->solve(target, *ws_fresh, rb);
    ASSERT_EQ(ra.status, rb.status);
    ASSERT_EQ(ra.count, rb.count);
    for (std::size_t s = 0; s < ra.count; ++s) {
      EXPECT_EQ(ra.solution(s), rb.solution(s));  // bitwise equal
    }
    const auto ws_c = c->make_workspace();
    c->solve(target, *ws_c, rc);
    any_seed_difference = any_seed_difference || rc.count != ra.count ||
                          (rc.count > 1 && rc.solution(1) != ra.solution(1));
  }
  EXPECT_TRUE(any_seed_difference) << "the seed has no effect on the restarts";
}

TEST(NumericIk, InvalidOptionsAreNamed) {
  const RobotModel model = test::planar_arm({0.5, 0.4});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  NumericIkOptions options;
  options.position_tolerance_m = -1e-3;
  EXPECT_THAT([&] { (void)make_numeric_solver(chain, options); },
              ThrowsMessage<Error>(HasSubstr("position_tolerance_m must be > 0, got -0.001")));
  options = {};
  options.max_solutions = 0;
  EXPECT_THAT([&] { (void)make_numeric_solver(chain, options); },
              ThrowsMessage<Error>(HasSubstr("max_solutions must be >= 1, got 0")));
  options = {};
  options.iteration_budget = 0;
  EXPECT_THAT([&] { (void)make_numeric_solver(chain, options); },
              ThrowsMessage<Error>(HasSubstr("iteration_budget must be >= 1")));
}

TEST(NumericIk, ReportsItsFamily) {
  const RobotModel model = test::planar_arm({0.5, 0.4});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  const auto solver = make_numeric_solver(chain);
  EXPECT_EQ(solver->name(), "numeric");
  EXPECT_EQ(solver->dof(), 2U);
  EXPECT_FALSE(solver->exhaustive());
}

}  // namespace
}  // namespace reuleaux
