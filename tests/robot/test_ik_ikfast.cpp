// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_ikfast.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

namespace reuleaux {
namespace {

using test::pose_near;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Stand-in IKFast libraries built from tests/robot/ikfast_test_solver.cpp: a closed-form IK of
// the bundled arm7 (arm7_link_0 -> arm7_link_ee) with joint 3 as the free parameter.
const char* const kSolverV61 = REULEAUX_IKFAST_TEST_SOLVER_V61;
const char* const kSolverV4c = REULEAUX_IKFAST_TEST_SOLVER_V4C;
const char* const kSolverMislabelled = REULEAUX_IKFAST_TEST_SOLVER_MISLABELLED;
const char* const kSolverBroken = REULEAUX_IKFAST_TEST_SOLVER_BROKEN;

RobotModel arm7() { return io::load_urdf(test::bundled("robots/arm7/arm7.urdf")).model; }

/// Round trips FK -> IK through the IkSolver interface: every solution reaches the target within
/// the limits, and the configuration the pose came from is among the solutions (to the free
/// joint's sampling: the original q3 is replaced by the nearest sampled value, so the round trip
/// is run on configurations whose q3 lies on the sampling grid).
void expect_round_trips(const KinematicChain& chain, const IkSolver& solver, int poses) {
  const auto ws = solver.make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult result;
  std::mt19937_64 rng(31);
  const IkfastOptions defaults;
  const double lo = chain.lower_limits()[2];
  const double hi = chain.upper_limits()[2];
  for (int k = 0; k < poses; ++k) {
    JointVector q = test::random_configuration(chain, rng);
    const int cell = static_cast<int>(rng() % static_cast<unsigned>(defaults.free_joint_samples));
    q[2] = lo + (hi - lo) * cell / (defaults.free_joint_samples - 1);
    const Pose target = forward_kinematics(chain, q, kin);
    solver.solve(target, *ws, result);
    ASSERT_EQ(result.status, IkStatus::Solved) << "q = " << q.transpose();
    bool found_original = false;
    for (std::size_t s = 0; s < result.count; ++s) {
      const JointVector sol = result.solution(s);
      EXPECT_TRUE(chain.within_limits(sol, 0.0));
      EXPECT_TRUE(pose_near(forward_kinematics(chain, sol, kin), target, 1e-8, 1e-8));
      found_original = found_original || (sol - q).cwiseAbs().maxCoeff() < 1e-9;
    }
    EXPECT_TRUE(found_original) << "q = " << q.transpose() << " not among " << result.count;
  }
}

TEST(IkfastSolver, Ikfast61LibraryRoundTrips) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_ikfast_solver(chain, kSolverV61);
  EXPECT_EQ(solver->name(), "ikfast");
  EXPECT_EQ(solver->dof(), 7U);
  EXPECT_FALSE(solver->exhaustive());  // one free parameter, sampled
  expect_round_trips(chain, *solver, test::scaled(300));
}

TEST(IkfastSolver, Ikfast0x1000004cLibraryRoundTrips) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_ikfast_solver(chain, kSolverV4c);
  expect_round_trips(chain, *solver, test::scaled(300));
}

TEST(IkfastSolver, SolutionLayoutIsFoundWhenTheVersionMisleads) {
  // A 0x1000004c-layout library that reports version 61: the construction-time probe notices
  // the record size and switches layout.
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_ikfast_solver(chain, kSolverMislabelled);
  expect_round_trips(chain, *solver, test::scaled(50));
}

TEST(IkfastSolver, AppliesTheChainsToolOffset) {
  const RobotModel model = arm7();
  Pose T_tip_tool = Pose::Identity();
  T_tip_tool.translation() = Vector3(0.03, 0.0, 0.15);
  T_tip_tool.linear() = Eigen::AngleAxisd(0.5, Vector3::UnitY()).toRotationMatrix();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", T_tip_tool, {}});
  const auto solver = make_ikfast_solver(chain, kSolverV61);
  expect_round_trips(chain, *solver, test::scaled(100));
}

TEST(IkfastSolver, AgreesWithTheNumericSolverOnReachability) {
  // Poses the numeric solver reaches are reached by the IKFast library too, and the other way
  // round on a sample of random poses near the arm.
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto ikfast = make_ikfast_solver(chain, kSolverV61);
  const auto numeric = make_numeric_solver(chain);
  const auto ws_ik = ikfast->make_workspace();
  const auto ws_num = numeric->make_workspace();
  KinematicsWorkspace kin(chain);
  IkResult r_ik;
  IkResult r_num;
  std::mt19937_64 rng(37);
  int both = 0;
  for (int k = 0; k < test::scaled(100); ++k) {
    const Pose target = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    ikfast->solve(target, *ws_ik, r_ik);
    numeric->solve(target, *ws_num, r_num);
    both += r_ik.status == IkStatus::Solved && r_num.status == IkStatus::Solved ? 1 : 0;
  }
  // The free joint is sampled at 16 values, so a few poses reachable only for q3 between
  // samples may be missed; nearly all must agree.
  EXPECT_GE(both, static_cast<int>(0.95 * test::scaled(100)));
}

TEST(IkfastSolver, AlignedWristReportsAFamilyOfSolutions) {
  // q6 = 0 aligns joints 5 and 7: the library reports q5 as a free value of the solution.
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_ikfast_solver(chain, kSolverV4c);
  const auto ws = solver->make_workspace();
  KinematicsWorkspace kin(chain);
  JointVector q(7);
  q << 0.3, 0.7, 0.0, 1.1, 0.4, 0.0, -0.2;
  // q3 on the free joint's sampling grid (16 values over its limits), so the library is asked
  // for exactly this arm configuration.
  q[2] = chain.lower_limits()[2] + (chain.upper_limits()[2] - chain.lower_limits()[2]) * 9 / 15;
  const Pose target = forward_kinematics(chain, q, kin);
  IkResult result;
  solver->solve(target, *ws, result);
  ASSERT_EQ(result.status, IkStatus::Solved);
  int aligned = 0;
  for (std::size_t s = 0; s < result.count; ++s) {
    EXPECT_TRUE(pose_near(forward_kinematics(chain, result.solution(s), kin), target, 1e-8, 1e-8));
    aligned += std::abs(result.solution(s)[5]) < 1e-9 ? 1 : 0;
  }
  EXPECT_GT(aligned, 1);  // several members of the q5 + q7 = const family
}

TEST(IkfastSolver, UnreachablePoseIsAResultNotAnError) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const auto solver = make_ikfast_solver(chain, kSolverV61);
  const auto ws = solver->make_workspace();
  Pose target = Pose::Identity();
  target.translation() = Vector3(2.0, 0.0, 0.5);
  IkResult result;
  solver->solve(target, *ws, result);
  EXPECT_EQ(result.count, 0U);
  EXPECT_EQ(result.status, IkStatus::NotConverged);  // free joint sampled: not a proof
}

TEST(IkfastSolver, MissingFileIsNamed) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, "/nonexistent/libik.so"); },
              ThrowsMessage<Error>(
                  AllOf(HasSubstr("/nonexistent/libik.so"), HasSubstr("library not found"))));
}

TEST(IkfastSolver, NonLibraryFileIsNamed) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  const std::string urdf = test::bundled("robots/arm7/arm7.urdf").string();
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, urdf); },
              ThrowsMessage<Error>(AllOf(HasSubstr(urdf), HasSubstr("as a shared library"))));
}

TEST(IkfastSolver, MissingSymbolIsNamed) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, kSolverBroken); },
              ThrowsMessage<Error>(AllOf(HasSubstr(kSolverBroken), HasSubstr("'ComputeIk'"))));
}

TEST(IkfastSolver, WrongJointCountIsNamed) {
  const RobotModel model = io::load_urdf(test::bundled("robots/ur5_like/ur5_like.urdf")).model;
  const KinematicChain chain(model, {"base_link", "tool0", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, kSolverV61); },
              ThrowsMessage<Error>(AllOf(HasSubstr(kSolverV61), HasSubstr("has 7 joints"),
                                         HasSubstr("'base_link' -> 'tool0' has 6"))));
}

TEST(IkfastSolver, OtherFramesAreRefused) {
  // Same joints, but the tip is arm7_link_7, 0.045 m short of the library's arm7_link_ee.
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_7", Pose::Identity(), {}});
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, kSolverV61); },
              ThrowsMessage<Error>(AllOf(HasSubstr(kSolverV61), HasSubstr("ComputeFk"),
                                         HasSubstr("'arm7_link_0' -> 'arm7_link_7'"))));
}

TEST(IkfastSolver, InvalidOptionIsNamed) {
  const RobotModel model = arm7();
  const KinematicChain chain(model, {"arm7_link_0", "arm7_link_ee", Pose::Identity(), {}});
  IkfastOptions options;
  options.free_joint_samples = 0;
  EXPECT_THAT([&] { (void)make_ikfast_solver(chain, kSolverV61, options); },
              ThrowsMessage<Error>(HasSubstr("free_joint_samples must be >= 1, got 0")));
}

}  // namespace
}  // namespace reuleaux
