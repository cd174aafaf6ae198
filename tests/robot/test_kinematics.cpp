// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/planar.hpp"
#include "support/test_support.hpp"
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

using test::pose_near;

TEST(ForwardKinematics, Planar2RMatchesClosedForm) {
  const double l1 = 1.0;
  const double l2 = 0.5;
  const RobotModel model = test::planar_arm({l1, l2});
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 2U);
  KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    const Pose T = forward_kinematics(chain, q, ws);
    EXPECT_NEAR(T.translation().x(), l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]), 1e-12);
    EXPECT_NEAR(T.translation().y(), l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]), 1e-12);
    EXPECT_NEAR(T.translation().z(), 0.0, 1e-12);
    const double yaw = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
    EXPECT_NEAR(std::remainder(yaw - q[0] - q[1], 2 * std::numbers::pi), 0.0, 1e-12);
  }
}

TEST(ForwardKinematics, Planar3RMatchesClosedFormAndToolOffset) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  Pose T_tip_tool = Pose::Identity();
  T_tip_tool.translation() = Vector3(0.1, 0.0, 0.05);
  const KinematicChain chain(model, {"base_link", "tip", T_tip_tool, {}});
  KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 1000; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    const double a1 = q[0];
    const double a2 = q[0] + q[1];
    const double a3 = q[0] + q[1] + q[2];
    const Pose T = forward_kinematics(chain, q, ws);
    const double x = 0.5 * std::cos(a1) + 0.4 * std::cos(a2) + 0.4 * std::cos(a3);
    const double y = 0.5 * std::sin(a1) + 0.4 * std::sin(a2) + 0.4 * std::sin(a3);
    EXPECT_NEAR(T.translation().x(), x, 1e-12);
    EXPECT_NEAR(T.translation().y(), y, 1e-12);
    EXPECT_NEAR(T.translation().z(), 0.05, 1e-12);
  }
  // The tool offset folds into the last constant transform.
  EXPECT_NEAR(chain.reach_radius(), 0.5 + 0.4 + std::hypot(0.3 + 0.1, 0.05), 1e-12);
}

TEST(ForwardKinematics, ReversedChainInvertsForwardChain) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  const KinematicChain forward(model, {"base_link", "tip", Pose::Identity(), {}});
  const KinematicChain backward(model, {"tip", "base_link", Pose::Identity(), {}});
  ASSERT_EQ(backward.dof(), 3U);
  EXPECT_EQ(backward.joint_names().front(), "joint3");
  KinematicsWorkspace wf(forward);
  KinematicsWorkspace wb(backward);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    const JointVector q = test::random_configuration(forward, rng);
    const JointVector q_rev = q.reverse();
    EXPECT_TRUE(pose_near(forward_kinematics(forward, q, wf).inverse(),
                          forward_kinematics(backward, q_rev, wb), 1e-12, 1e-12));
  }
}

/// Standard DH of the UR5 (Universal Robots' published parameters).
Pose ur5_dh(const JointVector& q) {
  const double d[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  const double alpha[6] = {std::numbers::pi / 2,  0.0, 0.0, std::numbers::pi / 2,
                           -std::numbers::pi / 2, 0.0};
  Pose T = Pose::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * Eigen::AngleAxisd(q[i], Vector3::UnitZ()) * Eigen::Translation3d(a[i], 0.0, d[i]) *
        Eigen::AngleAxisd(alpha[i], Vector3::UnitX());
  }
  return T;
}

TEST(ForwardKinematics, Ur5UrdfMatchesHandBuiltDh) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto loaded = io::load_urdf(test::shared_robot("ur5/ur5.urdf"));
  const KinematicChain chain(loaded.model, {"base_link", "tool0", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 6U);
  KinematicsWorkspace ws(chain);
  // ur_description's base_link is the DH base turned by pi about z; tool0 is the DH flange.
  const Pose T_baselink_dhbase(Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitZ()));
  std::mt19937_64 rng(2024);
  for (int k = 0; k < 2000; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    ASSERT_TRUE(
        pose_near(forward_kinematics(chain, q, ws), T_baselink_dhbase * ur5_dh(q), 1e-9, 1e-9))
        << "q = " << q.transpose();
  }
  const Pose T0 = forward_kinematics(chain, JointVector::Zero(6), ws);
  EXPECT_NEAR(T0.translation().x(), 0.81725, 1e-5);
  EXPECT_NEAR(T0.translation().y(), 0.19145, 1e-5);
  EXPECT_NEAR(T0.translation().z(), -0.00549, 1e-5);
}

/// Finite-difference Jacobian: the tool twist from small joint steps.
Jacobian numeric_jacobian(const KinematicChain& chain, const JointVector& q) {
  KinematicsWorkspace ws(chain);
  const Pose T = forward_kinematics(chain, q, ws);
  Jacobian J(6, static_cast<Eigen::Index>(chain.dof()));
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    JointVector qp = q;
    JointVector qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Pose Tp = forward_kinematics(chain, qp, ws);
    const Pose Tm = forward_kinematics(chain, qm, ws);
    J.block<3, 1>(0, i) = (Tp.translation() - Tm.translation()) / (2 * h);
    const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
    J.block<3, 1>(3, i) = dR.axis() * dR.angle() / (2 * h);
  }
  (void)T;
  return J;
}

void expect_jacobian_matches_finite_differences(const KinematicChain& chain, int samples) {
  KinematicsWorkspace ws(chain);
  Jacobian J(6, static_cast<Eigen::Index>(chain.dof()));
  std::mt19937_64 rng(99);
  for (int k = 0; k < samples; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    forward_kinematics(chain, q, ws);
    jacobian(chain, ws, J);
    const Jacobian Jn = numeric_jacobian(chain, q);
    ASSERT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-6) << "q = " << q.transpose() << "\nJ =\n"
                                                    << J << "\nfinite differences =\n"
                                                    << Jn;
  }
}

TEST(Jacobian, MatchesFiniteDifferencesOnPlanarArm) {
  const RobotModel model = test::planar_arm({0.5, 0.4, 0.3});
  expect_jacobian_matches_finite_differences(
      KinematicChain(model, {"base_link", "tip", Pose::Identity(), {}}), 200);
}

TEST(Jacobian, MatchesFiniteDifferencesOnRealRobots) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  struct Case {
    const char* file;
    const char* base;
    const char* tip;
  };
  for (const Case& c : {Case{"ur5/ur5.urdf", "base_link", "tool0"},
                        Case{"panda/panda.urdf", "panda_link0", "panda_hand_tcp"},
                        Case{"fetch/fetch.urdf", "base_link", "gripper_link"},
                        Case{"pr2/pr2.urdf", "torso_lift_link", "r_wrist_roll_link"}}) {
    SCOPED_TRACE(c.file);
    const auto loaded = io::load_urdf(test::shared_robot(c.file));
    expect_jacobian_matches_finite_differences(
        KinematicChain(loaded.model, {c.base, c.tip, Pose::Identity(), {}}), 200);
  }
}

TEST(Manipulability, VanishesAtStretchedSingularity) {
  const auto chain_model = test::planar_arm({0.5, 0.4});
  // A planar arm has rank <= 3 in 6-D: manipulability of the full Jacobian is 0.
  const KinematicChain chain(chain_model, {"base_link", "tip", Pose::Identity(), {}});
  KinematicsWorkspace ws(chain);
  forward_kinematics(chain, JointVector::Constant(2, 0.3), ws);
  Jacobian J(6, 2);
  jacobian(chain, ws, J);
  EXPECT_EQ(manipulability(J), 0.0);
}

// sqrt(det(J J^T)) is the product of J's singular values: six joints (|det J|) and seven.
TEST(Manipulability, IsTheProductOfTheSingularValues) {
  struct Case {
    const char* urdf;
    const char* base;
    const char* tip;
  };
  for (const Case& c : {Case{"robots/ur5_like/ur5_like.urdf", "base_link", "tool0"},
                        Case{"robots/arm7/arm7.urdf", "arm7_link_0", "arm7_link_ee"}}) {
    SCOPED_TRACE(c.urdf);
    const auto loaded = io::load_urdf(test::bundled(c.urdf));
    const KinematicChain chain(loaded.model, {c.base, c.tip, Pose::Identity(), {}});
    KinematicsWorkspace ws(chain);
    Jacobian J(6, static_cast<Eigen::Index>(chain.dof()));
    std::mt19937_64 rng(5);
    for (int k = 0; k < 100; ++k) {
      forward_kinematics(chain, test::random_configuration(chain, rng), ws);
      jacobian(chain, ws, J);
      const double product = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().prod();
      EXPECT_NEAR(manipulability(J), product, 1e-12 + 1e-9 * product);
    }
  }
}

TEST(LinkPoses, AgreeWithWholeTreeForwardKinematics) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto loaded = io::load_urdf(test::shared_robot("fetch/fetch.urdf"));
  const RobotModel& model = loaded.model;
  const KinematicChain chain(
      model, {"torso_lift_link", "gripper_link", Pose::Identity(), {{"torso_lift_joint", 0.2}}});
  KinematicsWorkspace ws(chain);
  std::vector<Pose> T_base_link(model.links().size());
  std::mt19937_64 rng(3);
  for (int k = 0; k < 50; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    forward_kinematics(chain, q, ws);
    link_poses(chain, ws, T_base_link);
    std::vector<double> all = model.default_positions();
    all[*model.find_joint("torso_lift_joint")] = 0.2;
    for (std::size_t i = 0; i < chain.dof(); ++i) {
      all[chain.joints()[i].model_joint] = q[static_cast<Eigen::Index>(i)];
    }
    const std::vector<Pose> T_root_link = model.link_poses(all);
    const Pose T_base_root = T_root_link[model.link_index("torso_lift_link")].inverse();
    for (std::size_t l = 0; l < model.links().size(); ++l) {
      ASSERT_TRUE(pose_near(T_base_link[l], T_base_root * T_root_link[l], 1e-12, 1e-12))
          << model.links()[l].name;
    }
  }
}

/// The closed form of tests/data/mimic_gripper.urdf from base_link to left_tip_frame: the
/// heading and position after the arm, the gripper joint q3 and the finger tip that mimics it
/// (-2 q3 + 0.1).
Pose mimic_gripper_left_tip(const JointVector& q) {
  const double a = q[0];
  const double b = q[0] + q[1];
  const double c = b + q[2];
  const double d = c - 2.0 * q[2] + 0.1;
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(d, Vector3::UnitZ()).toRotationMatrix();
  T.translation() =
      Vector3(std::cos(a) + 0.6 * std::cos(b) + 0.2 * std::cos(c) + 0.1 * std::cos(d),
              std::sin(a) + 0.6 * std::sin(b) + 0.2 * std::sin(c) + 0.1 * std::sin(d), 0.0);
  return T;
}

TEST(ForwardKinematics, MimicFingerAtTheChainEndMovesWithItsMaster) {
  const auto loaded = io::load_urdf(test::test_data("mimic_gripper.urdf"));
  const KinematicChain chain(loaded.model, {"base_link", "left_tip_frame", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 3U);
  ASSERT_EQ(chain.followers().size(), 1U);
  KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(17);
  for (int k = 0; k < 500; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    ASSERT_TRUE(
        pose_near(forward_kinematics(chain, q, ws), mimic_gripper_left_tip(q), 1e-12, 1e-12))
        << "q = " << q.transpose();
  }
  expect_jacobian_matches_finite_differences(chain, 200);
}

TEST(LinkPoses, FollowerLinksAgreeWithWholeTreeForwardKinematics) {
  const auto loaded = io::load_urdf(test::test_data("mimic_gripper.urdf"));
  const RobotModel& model = loaded.model;
  const KinematicChain chain(model, {"base_link", "left_tip_frame", Pose::Identity(), {}});
  KinematicsWorkspace ws(chain);
  std::vector<Pose> T_base_link(model.links().size());
  std::mt19937_64 rng(23);
  for (int k = 0; k < 50; ++k) {
    const JointVector q = test::random_configuration(chain, rng);
    forward_kinematics(chain, q, ws);
    link_poses(chain, ws, T_base_link);
    // Every joint of the tree, mimic joints following their master by the URDF's rule.
    std::vector<double> all(model.joints().size(), 0.0);
    for (std::size_t i = 0; i < chain.dof(); ++i) {
      all[chain.joints()[i].model_joint] = q[static_cast<Eigen::Index>(i)];
    }
    all[*model.find_joint("left_tip_joint")] = -2.0 * q[2] + 0.1;
    const std::vector<Pose> T_root_link = model.link_poses(all);
    for (const char* name : {"palm", "left_finger", "left_finger_tip", "left_tip_frame"}) {
      const std::size_t l = model.link_index(name);
      ASSERT_TRUE(pose_near(T_base_link[l], T_root_link[l], 1e-12, 1e-12)) << name;
    }
  }
}

}  // namespace
}  // namespace reuleaux
