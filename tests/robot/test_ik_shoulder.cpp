// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/ik_shoulder.hpp"

#include "support/ik_checks.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

KinematicChain panda(const Pose& tool = Pose::Identity()) {
  return test::load_chain(test::shared_robot("panda/panda.urdf"), "panda_link0", "panda_link8",
                          tool);
}

KinematicChain iiwa() {
  return test::load_chain(test::shared_robot("iiwa14/iiwa14.urdf"), "iiwa_link_0", "iiwa_link_ee");
}

/// Largest joint difference modulo 2 pi.
double wrapped_distance(const std::array<double, 7>& a, const JointVector& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < 7; ++i) {
    const double x = a[i] - b[static_cast<Eigen::Index>(i)];
    d = std::max(d, std::abs(x - kTwoPi * std::round(x / kTwoPi)));
  }
  return d;
}

/// For random configurations q: the closed form at joint 7 = q7 returns q among its branches,
/// and every branch reaches the pose.
::testing::AssertionResult closed_form_recovers(const KinematicChain& chain, int samples,
                                                std::uint64_t seed) {
  const ShoulderExtraction e = extract_shoulder_model(chain);
  if (!e.fit.fits) {
    return ::testing::AssertionFailure() << e.fit.reason;
  }
  std::mt19937_64 rng(seed);
  KinematicsWorkspace kin(chain);
  ShoulderSolutions raw;
  JointVector x(7);
  Jacobian J(6, 7);
  for (int s = 0; s < samples; ++s) {
    const JointVector q = test::random_configuration(chain, rng);
    const Pose T = forward_kinematics(chain, q, kin);
    shoulder_inverse(e.model, T, q[6], raw);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < raw.count; ++k) {
      best = std::min(best, wrapped_distance(raw.q[k], q));
      for (Eigen::Index i = 0; i < 7; ++i) {
        x[i] = raw.q[k][static_cast<std::size_t>(i)];
      }
      if (auto near = test::pose_near(forward_kinematics(chain, x, kin), T, 1e-8, 1e-8); !near) {
        return near << "\n  sample " << s << ", branch " << k << " of " << raw.count;
      }
    }
    if (best > 1e-9) {
      // Near a singularity of joints 1 to 6 the pose fixes q only to about rounding / the
      // smallest singular value of their Jacobian; allow that, not more.
      (void)forward_kinematics(chain, q, kin);
      jacobian(chain, kin, J);
      const double sigma_min =
          Eigen::JacobiSVD<Eigen::MatrixXd>(J.leftCols<6>()).singularValues().minCoeff();
      if (best > std::max(1e-9, 1e-14 / sigma_min)) {
        return ::testing::AssertionFailure()
               << "sample " << s << ": q = " << q.transpose() << " not among the " << raw.count
               << " branches (closest " << best << " rad, smallest singular value " << sigma_min
               << ")";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(ShoulderIk, PandaClosedFormRecoversEveryConfiguration) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  EXPECT_TRUE(closed_form_recovers(panda(), test::scaled(20000), 1));
  EXPECT_TRUE(closed_form_recovers(panda(test::example_tool_offset()), test::scaled(5000), 2));
}

TEST(ShoulderIk, IiwaClosedFormRecoversEveryConfiguration) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  EXPECT_TRUE(closed_form_recovers(iiwa(), test::scaled(20000), 3));
}

// Brute force with joint 7 held: damped least squares over joints 1 to 6 from many random
// starts. Every solution it finds must be one of the closed form's branches within the limits.
TEST(ShoulderIk, PandaAgreesWithBruteForceAtFixedJoint7) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = panda();
  const ShoulderExtraction e = extract_shoulder_model(chain);
  ASSERT_TRUE(e.fit.fits) << e.fit.reason;
  ShoulderLimits limits;
  for (std::size_t i = 0; i < 7; ++i) {
    limits.lower[i] = chain.lower_limits()[static_cast<Eigen::Index>(i)];
    limits.upper[i] = chain.upper_limits()[static_cast<Eigen::Index>(i)];
  }
  std::mt19937_64 rng(4);
  KinematicsWorkspace kin(chain);
  ShoulderSolutions raw;
  std::size_t found_total = 0;
  std::size_t branches_total = 0;
  for (int p = 0; p < test::scaled(60); ++p) {
    const JointVector target_q = test::random_configuration(chain, rng);
    const Pose T = forward_kinematics(chain, target_q, kin);
    shoulder_inverse(e.model, T, target_q[6], raw, &limits);
    branches_total += raw.count;
    const std::vector<JointVector> found =
        test::multistart_solutions(chain, T, 200, rng, 6, target_q[6]);
    found_total += found.size();
    for (const JointVector& f : found) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < raw.count; ++k) {
        best = std::min(best, wrapped_distance(raw.q[k], f));
      }
      EXPECT_LT(best, 1e-6) << "pose " << p << ": the search found " << f.transpose()
                            << ", which the closed form missed";
    }
    EXPECT_GE(raw.count, found.size()) << "pose " << p;
  }
  // The oracle works: it finds the target's own configuration and more.
  EXPECT_GE(found_total, static_cast<std::size_t>(test::scaled(60)));
  EXPECT_GE(branches_total, found_total);
}

TEST(ShoulderIk, SolverSolutionsAreValidAndDistinct) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = panda(test::example_tool_offset());
  const auto solver = make_ik_solver(chain, "shoulder");
  EXPECT_EQ(solver->name(), "shoulder");
  EXPECT_FALSE(solver->exhaustive());
  EXPECT_TRUE(solver->closed_form());
  const auto ws = solver->make_workspace();
  std::mt19937_64 rng(5);
  KinematicsWorkspace kin(chain);
  IkResult result;
  int solved = 0;
  const int samples = test::scaled(4000);
  for (int s = 0; s < samples; ++s) {
    const Pose T = forward_kinematics(chain, test::random_configuration(chain, rng), kin);
    solver->solve(T, *ws, result);
    if (result.count == 0) {
      EXPECT_EQ(result.status, IkStatus::NotConverged);
      continue;
    }
    ++solved;
    EXPECT_EQ(result.status, IkStatus::Solved);
    for (std::size_t k = 0; k < result.count; ++k) {
      const auto q = result.solution(k);
      ASSERT_TRUE(chain.within_limits(q, 1e-12)) << q.transpose();
      ASSERT_TRUE(test::pose_near(forward_kinematics(chain, q, kin), T, 1e-9, 1e-9))
          << q.transpose();
      for (std::size_t j = 0; j < k; ++j) {
        ASSERT_GT((result.solution(j) - q).cwiseAbs().maxCoeff(), 1e-9) << "duplicate";
      }
    }
  }
  // Measured 99.9 % with 32 values of joint 7; a reachable pose is missed only when its window
  // of joint 7 falls between two of them.
  EXPECT_GE(solved, samples * 995 / 1000);
}

TEST(ShoulderIk, SolverReturnsTheConfigurationWhenJoint7IsOnTheSweep) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = panda();
  constexpr int kValues = 9;
  const auto solver = make_ik_solver(chain, "shoulder:" + std::to_string(kValues));
  const auto ws = solver->make_workspace();
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> pick(0, kValues - 1);
  KinematicsWorkspace kin(chain);
  IkResult result;
  const double lo = chain.lower_limits()[6];
  const double hi = chain.upper_limits()[6];
  for (int s = 0; s < test::scaled(3000); ++s) {
    JointVector q = test::random_configuration(chain, rng);
    q[6] = lo + (hi - lo) * pick(rng) / (kValues - 1);
    solver->solve(forward_kinematics(chain, q, kin), *ws, result);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < result.count; ++k) {
      best = std::min(best, (result.solution(k) - q).cwiseAbs().maxCoeff());
    }
    ASSERT_LT(best, 1e-7) << "sample " << s << ": q = " << q.transpose() << " not among "
                          << result.count << " solutions";
  }
}

TEST(ShoulderIk, ChainsWithoutTheStructureAreRefusedWithTheReason) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain ur5 =
      test::load_chain(test::shared_robot("ur5/ur5.urdf"), "base_link", "tool0");
  EXPECT_THAT(check_shoulder_fit(ur5).reason, HasSubstr("6 joints"));
  const KinematicChain fetch =
      test::load_chain(test::shared_robot("fetch/fetch.urdf"), "torso_lift_link", "gripper_link");
  const AnalyticFit fit = check_shoulder_fit(fetch);
  EXPECT_FALSE(fit.fits);
  EXPECT_THAT(fit.reason, HasSubstr("shoulder_pan_joint"));
  EXPECT_THAT(fit.reason, HasSubstr("do not meet"));
  EXPECT_THAT([&] { (void)make_ik_solver(fetch, "shoulder"); },
              ThrowsMessage<Error>(HasSubstr("does not fit the shoulder solver")));
  EXPECT_TRUE(check_shoulder_fit(panda()).fits);
  EXPECT_TRUE(check_shoulder_fit(iiwa()).fits);
}

TEST(ShoulderIk, AutoKeepsTheNumericSolver) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = panda();
  EXPECT_EQ(auto_family(chain), "numeric");
  EXPECT_EQ(make_ik_solver(chain, "auto")->name(), "numeric");
}

TEST(ShoulderIk, SweepCountIsChecked) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const KinematicChain chain = panda();
  for (const char* spec : {"shoulder:0", "shoulder:x", "shoulder:4x", "shoulder:-3"}) {
    EXPECT_THAT([&] { (void)make_ik_solver(chain, spec); },
                ThrowsMessage<Error>(HasSubstr("whole number >= 1")))
        << spec;
  }
  EXPECT_THAT([&] { (void)make_shoulder_solver(chain, 0); },
              ThrowsMessage<Error>(HasSubstr("got 0")));
  EXPECT_EQ(make_ik_solver(chain, "shoulder:1")->name(), "shoulder");
}

}  // namespace
}  // namespace reuleaux
