// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/ik_opw.hpp"

#include "support/ik_checks.hpp"
#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

KinematicChain mh5(const Pose& tool = Pose::Identity()) {
  return test::load_chain(test::shared_robot("motoman_mh5/motoman_mh5.urdf"), "base_link", "link_t",
                          tool);
}

KinematicChain kr6r900_2() {
  return test::load_chain(test::shared_robot("kuka_kr6r900_2/kuka_kr6r900_2.urdf"), "base_link",
                          "tool0");
}

KinematicChain kr6r900sixx() {
  return test::load_chain(test::shared_robot("kuka_kr6r900sixx/kuka_kr6r900sixx.urdf"), "base_link",
                          "tool0");
}

TEST(OpwIk, MotomanMh5RoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = mh5();
  const auto solver = make_opw_solver(chain);
  EXPECT_EQ(solver->name(), "opw");
  EXPECT_TRUE(solver->exhaustive());
  EXPECT_TRUE(test::round_trips(chain, *solver, test::scaled(10000), 11));
}

TEST(OpwIk, MotomanMh5WithToolOffsetRoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = mh5(test::example_tool_offset());
  EXPECT_TRUE(test::round_trips(chain, *make_opw_solver(chain), test::scaled(10000), 12));
}

TEST(OpwIk, KukaKr6R900RoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = kr6r900_2();
  EXPECT_TRUE(test::round_trips(chain, *make_opw_solver(chain), test::scaled(10000), 13));
}

TEST(OpwIk, KukaKr6R900SixxRoundTrips) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = kr6r900sixx();
  EXPECT_TRUE(test::round_trips(chain, *make_opw_solver(chain), test::scaled(10000), 14));
}

TEST(OpwIk, KukaParametersMatchPublishedOpwFile) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const std::filesystem::path yaml =
      test::shared_robot("kuka_kr6r900_2/config/opw_parameters_kr6r900_2.yaml");
  const OpwExtraction e = extract_opw_model(kr6r900_2());
  ASSERT_TRUE(e.fit.fits) << e.fit.reason;
  EXPECT_LE(e.model.fit_error, 1e-12);  // exact up to rounding
  const OpwParameters& p = e.model.parameters;
  // The extraction picks the same conventions as the published file for this arm (arm up at
  // zero, c's positive, axis 1 pointing up), so the values agree with their signs.
  EXPECT_NEAR(p.a1, test::yaml_number(yaml, "a1"), 1e-12);
  EXPECT_NEAR(p.a2, test::yaml_number(yaml, "a2"), 1e-12);
  EXPECT_NEAR(p.b, test::yaml_number(yaml, "b"), 1e-12);
  EXPECT_NEAR(p.c1, test::yaml_number(yaml, "c1"), 1e-12);
  EXPECT_NEAR(p.c2, test::yaml_number(yaml, "c2"), 1e-12);
  EXPECT_NEAR(p.c3, test::yaml_number(yaml, "c3"), 1e-12);
  EXPECT_NEAR(p.c4, test::yaml_number(yaml, "c4"), 1e-12);
  const std::vector<double> offsets = test::yaml_list(yaml, "opw_kinematics_joint_offsets");
  const std::vector<double> signs = test::yaml_list(yaml, "opw_kinematics_joint_sign_corrections");
  ASSERT_EQ(offsets.size(), 6U);
  ASSERT_EQ(signs.size(), 6U);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(std::remainder(p.offsets[i] - offsets[i], 2 * std::numbers::pi), 0.0, 1e-12)
        << "joint " << i + 1;
    EXPECT_EQ(p.sign_corrections[i], static_cast<int>(signs[i])) << "joint " << i + 1;
  }
}

TEST(OpwIk, Mh5ParametersMatchItsJointOrigins) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  // Reference: the lengths read from the URDF's joint origins in motoman_mh5/SOURCE.md.
  const OpwExtraction e = extract_opw_model(mh5());
  ASSERT_TRUE(e.fit.fits) << e.fit.reason;
  const OpwParameters& p = e.model.parameters;
  EXPECT_NEAR(p.c1, 0.330, 1e-12);
  EXPECT_NEAR(p.a1, 0.088, 1e-12);
  EXPECT_NEAR(p.c2, 0.310, 1e-12);
  EXPECT_NEAR(std::abs(p.a2), 0.0399, 1e-12);  // the sign depends on the convention
  EXPECT_NEAR(p.c3, 0.305, 1e-12);
  EXPECT_NEAR(p.c4, 0.0865, 1e-12);
  EXPECT_NEAR(p.b, 0.0, 1e-12);
}

TEST(OpwIk, SolutionCountAgreesWithExhaustiveSearch) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = mh5();
  EXPECT_TRUE(test::agrees_with_exhaustive_search(chain, *make_opw_solver(chain), test::scaled(50),
                                                  100, 15));
  const KinematicChain kuka = kr6r900_2();
  EXPECT_TRUE(test::agrees_with_exhaustive_search(kuka, *make_opw_solver(kuka), test::scaled(50),
                                                  std::max(20, test::scaled(100)), 16));
}

TEST(OpwIk, WristSingularPosesGiveValidSolutions) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = mh5();
  const OpwExtraction e = extract_opw_model(chain);
  ASSERT_TRUE(e.fit.fits);
  const auto solver = make_opw_solver(chain);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(17);
  const OpwParameters& p = e.model.parameters;
  for (int k = 0; k < test::scaled(200); ++k) {
    JointVector q = test::random_configuration(chain, rng);
    // Model angle t5 = 0: axes 4 and 6 coincide.
    q[4] = p.sign_corrections[4] * p.offsets[4] + (k % 2 == 0 ? 0.0 : 1e-13);
    const Pose T = forward_kinematics(chain, q, kin);
    solver->solve(T, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved) << "q = " << q.transpose();
    EXPECT_TRUE(test::check_solutions(chain, T, result, kin, k < 3)) << "q = " << q.transpose();
  }
}

TEST(OpwIk, FarTargetIsOutOfReach) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = kr6r900_2();
  const auto solver = make_opw_solver(chain);
  const auto ws = solver->make_workspace();
  IkResult result;
  Pose T = Pose::Identity();
  T.translation() = Vector3(2.5, -1.0, 0.4);
  solver->solve(T, *ws, result);
  EXPECT_EQ(result.count, 0U);
  EXPECT_EQ(result.status, IkStatus::OutOfReach);
}

TEST(OpwIk, ChainsThatDoNotFitAreExplained) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  struct Case {
    KinematicChain chain;
    std::string reason;
  };
  const std::vector<Case> cases{
      {test::load_chain(test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8"),
       "7 joints; the OPW solver needs 6 revolute joints"},
      {test::load_chain(test::shared_robot("iiwa14/iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee"),
       "7 joints; the OPW solver needs 6 revolute joints"},
      {test::load_chain(test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0"),
       "wrist axes do not intersect: offset 0.09465 m, so not a spherical wrist (OPW)"},
  };
  for (const Case& c : cases) {
    const AnalyticFit fit = check_opw_fit(c.chain);
    EXPECT_FALSE(fit.fits);
    EXPECT_THAT(fit.reason, HasSubstr(c.reason));
    EXPECT_THAT([&] { (void)make_opw_solver(c.chain); }, ThrowsMessage<Error>(HasSubstr(c.reason)));
  }
}

TEST(OpwIk, PlanarArmsDoNotFit) {
  const RobotModel planar3 = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain chain3(planar3, {"base_link", "tip", Pose::Identity(), {}});
  EXPECT_THAT(check_opw_fit(chain3).reason,
              HasSubstr("3 joints; the OPW solver needs 6 revolute joints"));
  const RobotModel planar6 = test::planar_arm({0.5, 0.4, 0.3, 0.2, 0.1, 0.1});
  const KinematicChain chain6(planar6, {"base_link", "tip", Pose::Identity(), {}});
  const AnalyticFit fit = check_opw_fit(chain6);
  EXPECT_FALSE(fit.fits);
  EXPECT_THAT(fit.reason, HasSubstr("axis is not perpendicular to joint"));
  EXPECT_THAT([&] { (void)make_opw_solver(chain6); },
              ThrowsMessage<Error>(HasSubstr("does not fit the OPW solver")));
}

TEST(OpwIk, FactoryAutoPicksTheFittingFamily) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  EXPECT_EQ(make_ik_solver(mh5(), "auto")->name(), "opw");
  EXPECT_EQ(make_ik_solver(
                test::load_chain(test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0"), "auto")
                ->name(),
            "ur");
}

}  // namespace
}  // namespace reuleaux
