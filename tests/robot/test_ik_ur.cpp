// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/ik_ur.hpp"

#include "support/ik_checks.hpp"
#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

KinematicChain shared_ur5(const Pose& tool = Pose::Identity()) {
  return test::load_chain(test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0", tool);
}

KinematicChain bundled_ur5_like(const Pose& tool = Pose::Identity()) {
  return test::load_chain(test::bundled("robots/ur5_like/ur5_like.urdf"), "base_link", "tool0",
                          tool);
}

TEST(UrIk, Ur5RoundTripsRecoverEveryConfiguration) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = shared_ur5();
  const auto solver = make_ur_solver(chain);
  EXPECT_EQ(solver->name(), "ur");
  EXPECT_TRUE(solver->exhaustive());
  EXPECT_TRUE(test::round_trips(chain, *solver, test::scaled(10000), 1));
}

TEST(UrIk, HuskyUr5ArmRoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = test::load_chain(test::shared_robot("husky_ur5/husky_ur5.urdf"),
                                                "ur5_arm_base_link", "ur5_arm_tool0");
  EXPECT_TRUE(test::round_trips(chain, *make_ur_solver(chain), test::scaled(10000), 2));
}

TEST(UrIk, BundledUr5LikeRoundTrips) {
  const KinematicChain chain = bundled_ur5_like();
  EXPECT_TRUE(test::round_trips(chain, *make_ur_solver(chain), test::scaled(10000), 3));
}

TEST(UrIk, ToolOffsetRoundTrips) {
  const KinematicChain chain = bundled_ur5_like(test::example_tool_offset());
  EXPECT_TRUE(test::round_trips(chain, *make_ur_solver(chain), test::scaled(10000), 4));
}

TEST(UrIk, Ur5WithToolOffsetRoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = shared_ur5(test::example_tool_offset());
  EXPECT_TRUE(test::round_trips(chain, *make_ur_solver(chain), test::scaled(10000), 5));
}

TEST(UrIk, Ur5ParametersMatchPublishedDh) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const std::filesystem::path yaml = test::shared_robot("ur5/config/physical_parameters.yaml");
  const UrExtraction e = extract_ur_model(shared_ur5());
  ASSERT_TRUE(e.fit.fits) << e.fit.reason;
  const UrParameters& p = e.model.parameters;
  // The DH table's base frame is turned by pi about z relative to base_link, so its a2, a3
  // point the other way; the lengths agree.
  EXPECT_NEAR(p.d1, std::abs(test::yaml_number(yaml, "d1")), 1e-9);
  EXPECT_NEAR(p.a2, std::abs(test::yaml_number(yaml, "a2")), 1e-9);
  EXPECT_NEAR(p.a3, std::abs(test::yaml_number(yaml, "a3")), 1e-9);
  EXPECT_NEAR(p.d4, std::abs(test::yaml_number(yaml, "d4")), 1e-9);
  EXPECT_NEAR(p.d5, std::abs(test::yaml_number(yaml, "d5")), 1e-9);
  EXPECT_NEAR(p.d6, std::abs(test::yaml_number(yaml, "d6")), 1e-9);
  // The URDF rounds pi/2 to 1.570796327: the three right angles are off by about 1e-10 rad. The
  // model's tilts take that up, so it reproduces the chain to rounding and solutions need no
  // refinement.
  for (const double tilt : {p.tilt1, p.tilt4, p.tilt5}) {
    EXPECT_LE(std::abs(tilt), 1e-9);
  }
  EXPECT_GT(std::abs(p.tilt1) + std::abs(p.tilt4) + std::abs(p.tilt5), 1e-11);
  EXPECT_LE(e.model.fit_error, 1e-12);
}

TEST(UrIk, RightAnglesRoundedToFourDigitsAreSolvedExactly) {
  // pi/2 written as 1.5708 tilts axes 2, 5 and 6 by 3.7e-6 rad; the closed form includes the
  // tilts, so round trips through the chain's own forward kinematics hold to 1e-9.
  const KinematicChain chain =
      test::load_chain(test::test_data("ur5_rounded_rpy.urdf"), "base_link", "tool0");
  const UrExtraction e = extract_ur_model(chain);
  ASSERT_TRUE(e.fit.fits) << e.fit.reason;
  const double rounding = 1.5708 - std::numbers::pi / 2;
  EXPECT_NEAR(std::abs(e.model.parameters.tilt1), rounding, 1e-12);
  EXPECT_NEAR(std::abs(e.model.parameters.tilt4), rounding, 1e-12);
  EXPECT_NEAR(std::abs(e.model.parameters.tilt5), rounding, 1e-12);
  EXPECT_LE(e.model.fit_error, 1e-12);
  const auto solver = make_ur_solver(chain);
  EXPECT_TRUE(test::round_trips(chain, *solver, test::scaled(10000), 8));
  EXPECT_TRUE(test::agrees_with_exhaustive_search(chain, *solver, test::scaled(30),
                                                  std::max(20, test::scaled(100)), 9));
}

TEST(UrIk, ClosedFormWithLargeTiltsInvertsItsForwardModel) {
  // The closed form holds for any tilt, not only rounding-sized ones: a UR5 whose three right
  // angles are off by 0.05-0.12 rad.
  UrParameters p;
  p.d1 = 0.089159;
  p.a2 = 0.425;
  p.a3 = 0.39225;
  p.d4 = 0.10915;
  p.d5 = 0.09465;
  p.d6 = 0.0823;
  p.tilt1 = 0.12;
  p.tilt4 = -0.08;
  p.tilt5 = 0.05;
  p.offsets = {0.1, -0.2, 0.3, 0.0, 0.4, -0.5};
  p.sign_corrections = {1, -1, 1, 1, -1, 1};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  AnalyticSolutions out;
  const int n = test::scaled(10000);
  int recovered = 0;
  for (int k = 0; k < n; ++k) {
    std::array<double, 6> q{};
    for (double& v : q) {
      v = angle(rng);
    }
    const Pose T = ur_forward(p, q);
    ur_inverse(p, T, out);
    bool found = false;
    for (std::size_t s = 0; s < out.count; ++s) {
      const Pose back = ur_forward(p, out.q[s]);
      if (!out.degenerate[s]) {
        ASSERT_LE((back.matrix() - T.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "solution " << s;
      }
      double worst = 0.0;
      for (std::size_t i = 0; i < 6; ++i) {
        const double d = std::remainder(out.q[s][i] - q[i], 2.0 * std::numbers::pi);
        worst = std::max(worst, std::abs(d));
      }
      found = found || worst <= 1e-9;
    }
    recovered += found ? 1 : 0;
  }
  EXPECT_EQ(recovered, n);
}

TEST(UrIk, SolutionCountAgreesWithExhaustiveSearch) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = shared_ur5();
  EXPECT_TRUE(test::agrees_with_exhaustive_search(chain, *make_ur_solver(chain), test::scaled(50),
                                                  std::max(20, test::scaled(100)), 6));
}

TEST(UrIk, WristSingularPosesGiveValidSolutions) {
  // An exact UR geometry, and one whose right angles are tilted (axes 4 and 6 then come within
  // the tilts of parallel).
  for (const KinematicChain& chain :
       {bundled_ur5_like(),
        test::load_chain(test::test_data("ur5_rounded_rpy.urdf"), "base_link", "tool0")}) {
    const UrExtraction e = extract_ur_model(chain);
    ASSERT_TRUE(e.fit.fits);
    const auto solver = make_ur_solver(chain);
    const auto ws = solver->make_workspace();
    KinematicsWorkspace kin(chain);
    IkResult result;
    std::mt19937_64 rng(7);
    for (int k = 0; k < test::scaled(200); ++k) {
      JointVector q = test::random_configuration(chain, rng);
      // Model angle t5 = 0: axes 4 and 6 parallel.
      const UrParameters& p = e.model.parameters;
      q[4] = p.sign_corrections[4] * (0.0 + p.offsets[4]) + (k % 2 == 0 ? 0.0 : 1e-13);
      const Pose T = forward_kinematics(chain, q, kin);
      solver->solve(T, *ws, result);
      ASSERT_EQ(result.status, IkStatus::Solved) << chain.source() << " q = " << q.transpose();
      EXPECT_TRUE(test::check_solutions(chain, T, result, kin, k < 3))
          << chain.source() << " q = " << q.transpose();
    }
  }
}

TEST(UrIk, FarTargetIsOutOfReach) {
  const KinematicChain chain = bundled_ur5_like();
  const auto solver = make_ur_solver(chain);
  const auto ws = solver->make_workspace();
  IkResult result;
  Pose T = Pose::Identity();
  T.translation() = Vector3(3.0, 1.0, 0.5);
  solver->solve(T, *ws, result);
  EXPECT_EQ(result.count, 0U);
  EXPECT_EQ(result.status, IkStatus::OutOfReach);
}

TEST(UrIk, NonRigidTargetHasNoSolution) {
  const KinematicChain chain = bundled_ur5_like();
  const auto solver = make_ur_solver(chain);
  const auto ws = solver->make_workspace();
  IkResult result;
  Pose T = Pose::Identity();
  T.translation() = Vector3(0.3, 0.2, 0.4);
  T.linear() *= 1.01;
  solver->solve(T, *ws, result);
  EXPECT_EQ(result.count, 0U);
  EXPECT_EQ(result.status, IkStatus::NoSolution);
  T.translation().x() = std::numeric_limits<double>::quiet_NaN();
  solver->solve(T, *ws, result);
  EXPECT_EQ(result.count, 0U);
}

TEST(UrIk, ChainsThatDoNotFitAreExplained) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  struct Case {
    KinematicChain chain;
    std::string reason;
  };
  const std::vector<Case> cases{
      {test::load_chain(test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8"),
       "7 joints; the UR solver needs 6 revolute joints"},
      {test::load_chain(test::shared_robot("iiwa14/iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee"),
       "7 joints; the UR solver needs 6 revolute joints"},
      {test::load_chain(test::shared_robot("motoman_mh5/motoman_mh5.urdf"), "base_link", "link_t"),
       "joint 'joint_r' axis is not parallel to joint 'joint_u' (angle 90 deg)"},
      {test::load_chain(test::shared_robot("kuka_kr6r900_2/kuka_kr6r900_2.urdf"), "base_link",
                        "tool0"),
       "joint 'joint_a4' axis is not parallel to joint 'joint_a3' (angle 90 deg)"},
  };
  for (const Case& c : cases) {
    const AnalyticFit fit = check_ur_fit(c.chain);
    EXPECT_FALSE(fit.fits);
    EXPECT_THAT(fit.reason, HasSubstr(c.reason));
    EXPECT_THAT([&] { (void)make_ur_solver(c.chain); }, ThrowsMessage<Error>(HasSubstr(c.reason)));
  }
}

TEST(UrIk, PlanarArmsDoNotFit) {
  const RobotModel planar3 = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain chain3(planar3, {"base_link", "tip", Pose::Identity(), {}});
  EXPECT_THAT(check_ur_fit(chain3).reason,
              HasSubstr("3 joints; the UR solver needs 6 revolute joints"));
  // Six parallel axes: the parallel middle is there, the perpendicular shoulder is not.
  const RobotModel planar6 = test::planar_arm({0.5, 0.4, 0.3, 0.2, 0.1, 0.1});
  const KinematicChain chain6(planar6, {"base_link", "tip", Pose::Identity(), {}});
  const AnalyticFit fit = check_ur_fit(chain6);
  EXPECT_FALSE(fit.fits);
  EXPECT_THAT(fit.reason, HasSubstr("axis is not perpendicular to joint"));
  EXPECT_THAT([&] { (void)make_ur_solver(chain6); },
              ThrowsMessage<Error>(HasSubstr("does not fit the UR solver")));
}

}  // namespace
}  // namespace reuleaux
