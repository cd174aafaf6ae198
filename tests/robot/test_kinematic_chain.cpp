// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace reuleaux {
namespace {

using test::pose_near;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

RobotModel load(const char* file) { return io::load_urdf(test::test_data(file)).model; }

Pose rotation_z(double angle) { return Pose(Eigen::AngleAxisd(angle, Vector3::UnitZ())); }

Pose translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Vector3(x, y, z);
  return T;
}

TEST(KinematicChain, Planar2RJointsOffsetsAndReach) {
  const RobotModel model = load("planar_2r.urdf");
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  EXPECT_THAT(chain.joint_names(), ElementsAre("joint1", "joint2"));
  ASSERT_EQ(chain.fixed_transforms().size(), 3U);
  // planar_2r.urdf: joint1 at the origin, joint2 1.0 m along x, tip 0.5 m beyond.
  EXPECT_TRUE(pose_near(chain.fixed_transforms()[0], Pose::Identity(), 1e-15, 1e-15));
  EXPECT_TRUE(pose_near(chain.fixed_transforms()[1], translation(1.0, 0, 0), 1e-15, 1e-15));
  EXPECT_TRUE(pose_near(chain.fixed_transforms()[2], translation(0.5, 0, 0), 1e-15, 1e-15));
  EXPECT_DOUBLE_EQ(chain.reach_radius(), 1.5);
  EXPECT_TRUE(pose_near(chain.T_root_base(), Pose::Identity(), 1e-15, 1e-15));
  EXPECT_TRUE(chain.followers().empty());
  EXPECT_EQ(chain.joints()[1].model_joint, *model.find_joint("joint2"));
  EXPECT_DOUBLE_EQ(chain.lower_limits()[0], -std::numbers::pi);
  EXPECT_DOUBLE_EQ(chain.upper_limits()[1], std::numbers::pi);
}

TEST(KinematicChain, BaseAboveAFixedJointPositionSitsWhereThatJointPutsIt) {
  const RobotModel model = load("planar_2r.urdf");
  const KinematicChain chain(model, {"link1", "tip", Pose::Identity(), {{"joint1", 0.5}}});
  EXPECT_THAT(chain.joint_names(), ElementsAre("joint2"));
  EXPECT_TRUE(pose_near(chain.T_root_base(), rotation_z(0.5), 1e-15, 1e-15));
  EXPECT_DOUBLE_EQ(chain.reach_radius(), 1.5);
  // The base link itself is fixed in the chain's frame; the tip link moves with joint2.
  const LinkAnchor& base = chain.link_anchors()[model.link_index("base_link")];
  EXPECT_EQ(base.anchor, -1);
  EXPECT_TRUE(pose_near(base.T_anchor_link, rotation_z(-0.5), 1e-15, 1e-15));
  EXPECT_EQ(chain.link_anchors()[model.link_index("tip")].anchor, 0);
}

TEST(KinematicChain, PrismaticTravelCountsInTheReach) {
  const KinematicChain chain(load("planar_2r_prismatic.urdf"),
                             {"base_link", "tip", Pose::Identity(), {}});
  ASSERT_EQ(chain.dof(), 2U);
  EXPECT_EQ(chain.joints()[1].type, JointType::Prismatic);
  // 0.5 m link, 0.3 m tip offset and up to 0.5 m of travel.
  EXPECT_DOUBLE_EQ(chain.reach_radius(), 0.5 + 0.3 + 0.5);
  EXPECT_DOUBLE_EQ(chain.lower_limits()[1], 0.0);
  EXPECT_DOUBLE_EQ(chain.upper_limits()[1], 0.5);
}

TEST(KinematicChain, UpAndDownPathNegatesTheAxesCrossedUpward) {
  const KinematicChain chain(load("bad/two_branches.urdf"),
                             {"left_tip", "right_tip", Pose::Identity(), {}});
  EXPECT_THAT(chain.joint_names(),
              ElementsAre("left_joint2", "left_joint1", "right_joint1", "right_joint2"));
  EXPECT_TRUE(chain.joints()[0].axis.isApprox(-Vector3::UnitZ()));
  EXPECT_TRUE(chain.joints()[1].axis.isApprox(-Vector3::UnitZ()));
  EXPECT_TRUE(chain.joints()[2].axis.isApprox(Vector3::UnitZ()));
  // At q = 0 the tips are 0.8 m apart along y (two_branches.urdf: branches at y = +-0.4).
  KinematicsWorkspace ws(chain);
  const Pose T = forward_kinematics(chain, JointVector::Zero(4), ws);
  EXPECT_TRUE(pose_near(T, translation(0, -0.8, 0), 1e-12, 1e-12));
}

TEST(KinematicChain, WithinLimitsChecksSizeAndBounds) {
  const KinematicChain chain(load("planar_2r_prismatic.urdf"),
                             {"base_link", "tip", Pose::Identity(), {}});
  EXPECT_TRUE(chain.within_limits(Eigen::Vector2d(0.1, 0.25)));
  EXPECT_FALSE(chain.within_limits(Eigen::Vector2d(0.1, 0.6)));
  EXPECT_TRUE(chain.within_limits(Eigen::Vector2d(0.1, 0.5 + 1e-10)));
  EXPECT_FALSE(chain.within_limits(Eigen::Vector3d(0.1, 0.2, 0.0)));
}

TEST(KinematicChain, MimicFingerAfterTheLastMovingJointIsFollowed) {
  const RobotModel model = load("mimic_gripper.urdf");
  const KinematicChain chain(model, {"base_link", "left_tip_frame", Pose::Identity(), {}});
  EXPECT_THAT(chain.joint_names(), ElementsAre("joint1", "joint2", "finger_joint"));
  ASSERT_EQ(chain.followers().size(), 1U);
  const ChainFollower& f = chain.followers().front();
  EXPECT_EQ(f.name, "left_tip_joint");
  EXPECT_EQ(f.master, 2U);
  EXPECT_DOUBLE_EQ(f.multiplier, -2.0);
  EXPECT_DOUBLE_EQ(f.offset, 0.1);
  // mimic_gripper.urdf: links 1.0 and 0.5 + 0.1, finger 0.2, finger tip 0.1.
  EXPECT_NEAR(chain.reach_radius(), 1.0 + 0.6 + 0.2 + 0.1, 1e-15);
  // The finger tip's link rides on the follower's frame.
  EXPECT_EQ(chain.link_anchors()[model.link_index("left_finger_tip")].anchor, 3);
  EXPECT_EQ(chain.link_anchors()[model.link_index("left_finger")].anchor, 2);
}

TEST(KinematicChain, SolversRefuseChainsWithFollowers) {
  const KinematicChain chain(load("mimic_gripper.urdf"),
                             {"base_link", "left_tip_frame", Pose::Identity(), {}});
  const auto message = HasSubstr(
      "mimic_gripper.urdf: the chain from 'base_link' to 'left_tip_frame' ends in mimic joints "
      "'left_tip_joint' (follows 'finger_joint')");
  EXPECT_THAT([&] { (void)make_ik_solver(chain, "numeric"); }, ThrowsMessage<Error>(message));
  EXPECT_THAT([&] { (void)make_ik_solver(chain, "auto"); }, ThrowsMessage<Error>(message));
  EXPECT_THAT(followers_reason(chain), message);
  const KinematicChain arm(load("mimic_gripper.urdf"),
                           {"base_link", "gripper_tcp", Pose::Identity(), {}});
  EXPECT_EQ(followers_reason(arm), "");
}

TEST(KinematicChain, MimicOfAJointOutsideTheChainIsFixedWhereItsMasterIs) {
  const RobotModel model = load("mimic_gripper.urdf");
  // right_finger_joint (axis -z) mimics finger_joint, which is not on this chain.
  const KinematicChain chain(
      model, {"base_link", "right_finger_tip", Pose::Identity(), {{"finger_joint", 0.3}}});
  EXPECT_THAT(chain.joint_names(), ElementsAre("joint1", "joint2"));
  EXPECT_TRUE(chain.followers().empty());
  KinematicsWorkspace ws(chain);
  const double q1 = 0.4;
  const double q2 = -0.7;
  const double b = q1 + q2;
  const double finger = b - 0.3;
  const Pose expected =
      Pose(Eigen::Translation3d(std::cos(q1) + 0.6 * std::cos(b) + 0.2 * std::cos(finger),
                                std::sin(q1) + 0.6 * std::sin(b) + 0.2 * std::sin(finger), 0.0)) *
      rotation_z(finger);
  EXPECT_TRUE(
      pose_near(forward_kinematics(chain, Eigen::Vector2d(q1, q2), ws), expected, 1e-12, 1e-12));
}

TEST(KinematicChainErrors, MimicInsideTheChainIsRefused) {
  const RobotModel model = load("bad/mimic_chain.urdf");
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(model, {"base_link", "tip", Pose::Identity(), {}});
      },
      ThrowsMessage<Error>(HasSubstr("mimic_chain.urdf: joint 'joint2' on the chain from "
                                     "'base_link' to 'tip' mimics joint 'joint1'; mimic joints "
                                     "inside a chain are not supported")));
  // Up to the mimic joint's parent the chain is an ordinary one.
  EXPECT_EQ(KinematicChain(model, {"base_link", "link1", Pose::Identity(), {}}).dof(), 1U);
}

TEST(KinematicChainErrors, MimicJointCannotBeGivenItsOwnPosition) {
  const RobotModel model = load("mimic_gripper.urdf");
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(
            model, {"base_link", "gripper_tcp", Pose::Identity(), {{"right_finger_joint", 0.2}}});
      },
      ThrowsMessage<Error>(HasSubstr("joint 'right_finger_joint' mimics joint 'finger_joint' and "
                                     "cannot be given a position of its own")));
}

TEST(KinematicChainErrors, ChainJointCannotAlsoBeFixed) {
  const RobotModel model = load("planar_2r.urdf");
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(model, {"base_link", "tip", Pose::Identity(), {{"joint2", 0.1}}});
      },
      ThrowsMessage<Error>(HasSubstr(
          "planar_2r.urdf: joint 'joint2' is part of the chain and cannot also be given a fixed "
          "position")));
}

}  // namespace
}  // namespace reuleaux
