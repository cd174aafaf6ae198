// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

using test::pose_near;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<Link> make_links(std::initializer_list<const char*> names) {
  std::vector<Link> links;
  for (const char* n : names) {
    Link l;
    l.name = n;
    links.push_back(l);
  }
  return links;
}

Joint make_joint(const char* name, JointType type, std::size_t parent, std::size_t child,
                 const Vector3& axis = Vector3::UnitZ()) {
  Joint j;
  j.name = name;
  j.type = type;
  j.parent_link = parent;
  j.child_link = child;
  j.axis = axis;
  return j;
}

Pose translation(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.translation() = Vector3(x, y, z);
  return T;
}

/// root -> a (revolute about z, at x = 1) -> b (prismatic along x, at x = 0.5 of a), and
/// root -> c (fixed, at y = 2): the joints listed child-first to check the tree's ordering.
RobotModel small_tree() {
  Joint prismatic = make_joint("slide", JointType::Prismatic, 1, 2, Vector3(2.0, 0.0, 0.0));
  prismatic.T_parent_joint = translation(0.5, 0, 0);
  prismatic.limits = {true, 0.1, 0.4, 0.0, 0.0};
  Joint revolute = make_joint("turn", JointType::Revolute, 0, 1);
  revolute.T_parent_joint = translation(1.0, 0, 0);
  revolute.limits = {true, -1.0, 1.0, 0.0, 0.0};
  Joint fixed = make_joint("mount", JointType::Fixed, 0, 3);
  fixed.T_parent_joint = translation(0, 2.0, 0);
  return RobotModel("tree", make_links({"root", "a", "b", "c"}), {prismatic, revolute, fixed},
                    "tree.urdf");
}

TEST(RobotModel, BuildsTheTreeAndFindsItsParts) {
  const RobotModel model = small_tree();
  EXPECT_EQ(model.name(), "tree");
  EXPECT_EQ(model.source(), "tree.urdf");
  EXPECT_EQ(model.root_link(), 0U);
  EXPECT_FALSE(model.links()[0].parent_joint.has_value());
  EXPECT_EQ(model.links()[2].parent_joint, std::optional<std::size_t>(0));
  EXPECT_THAT(model.links()[0].child_joints, ElementsAre(1U, 2U));
  EXPECT_EQ(model.find_link("c"), std::optional<std::size_t>(3));
  EXPECT_EQ(model.find_link("d"), std::nullopt);
  EXPECT_EQ(model.find_joint("turn"), std::optional<std::size_t>(1));
  EXPECT_EQ(model.find_joint("nothing"), std::nullopt);
  EXPECT_EQ(model.link_index("b"), 2U);
  // Axes are normalised.
  EXPECT_TRUE(model.joints()[0].axis.isApprox(Vector3::UnitX()));
}

TEST(RobotModel, UnknownLinkNamesFileAndRobot) {
  const RobotModel model = small_tree();
  EXPECT_THAT([&] { (void)model.link_index("hand"); },
              ThrowsMessage<Error>(HasSubstr("tree.urdf: no link named 'hand' in robot 'tree'")));
}

TEST(RobotModel, LinkPosesMatchClosedForm) {
  const RobotModel model = small_tree();
  const double q = 0.7;
  const double s = 0.3;
  // Joint entries follow joints(): slide, turn, mount.
  const std::vector<Pose> T = model.link_poses({s, q, 123.0});
  ASSERT_EQ(T.size(), 4U);
  EXPECT_TRUE(pose_near(T[0], Pose::Identity(), 1e-15, 1e-15));
  const Pose T_a = translation(1.0, 0, 0) * Pose(Eigen::AngleAxisd(q, Vector3::UnitZ()));
  EXPECT_TRUE(pose_near(T[1], T_a, 1e-15, 1e-15));
  const Vector3 p_b(1.0 + (0.5 + s) * std::cos(q), (0.5 + s) * std::sin(q), 0.0);
  EXPECT_TRUE(T[2].translation().isApprox(p_b, 1e-15));
  EXPECT_TRUE(pose_near(T[3], translation(0, 2.0, 0), 1e-15, 1e-15));
  EXPECT_THAT([&] { (void)model.link_poses({0.0}); },
              ThrowsMessage<Error>(HasSubstr("tree.urdf: expected 3 joint positions, got 1")));
}

TEST(RobotModel, DefaultPositionsClampZeroAndFollowMimicMasters) {
  Joint master = make_joint("master", JointType::Prismatic, 0, 1, Vector3::UnitX());
  master.limits = {true, 0.2, 1.0, 0.0, 0.0};
  Joint follower = make_joint("follower", JointType::Revolute, 1, 2);
  follower.limits = {true, -3.0, 3.0, 0.0, 0.0};
  follower.mimic = Mimic{"master", 2.0, 0.1};
  Joint wheel = make_joint("wheel", JointType::Continuous, 0, 3);
  const RobotModel model("m", make_links({"r", "a", "b", "w"}), {master, follower, wheel},
                         "m.urdf");
  const std::vector<double> q = model.default_positions();
  ASSERT_EQ(q.size(), 3U);
  EXPECT_DOUBLE_EQ(q[0], 0.2);
  EXPECT_DOUBLE_EQ(q[1], 2.0 * 0.2 + 0.1);
  EXPECT_DOUBLE_EQ(q[2], 0.0);
}

TEST(RobotModel, JointMotionRotatesOrTranslates) {
  const Vector3 axis = Vector3(1.0, 1.0, 0.0).normalized();
  EXPECT_TRUE(pose_near(joint_motion(JointType::Revolute, axis, 0.5),
                        Pose(Eigen::AngleAxisd(0.5, axis)), 1e-15, 1e-15));
  EXPECT_TRUE(pose_near(joint_motion(JointType::Continuous, Vector3::UnitZ(), -2.0),
                        Pose(Eigen::AngleAxisd(-2.0, Vector3::UnitZ())), 1e-15, 1e-15));
  EXPECT_TRUE(pose_near(joint_motion(JointType::Prismatic, axis, 0.5),
                        translation(0.5 * axis.x(), 0.5 * axis.y(), 0), 1e-15, 1e-15));
  EXPECT_TRUE(pose_near(joint_motion(JointType::Fixed, axis, 0.5), Pose::Identity(), 1e-15, 1e-15));
  EXPECT_EQ(to_string(JointType::Prismatic), "prismatic");
  EXPECT_EQ(to_string(JointType::Planar), "planar");
  EXPECT_TRUE(is_single_dof(JointType::Continuous));
  EXPECT_FALSE(is_single_dof(JointType::Floating));
}

struct BadTree {
  const char* what;
  std::vector<Link> links;
  std::vector<Joint> joints;
  const char* message;
};

void PrintTo(const BadTree& b, std::ostream* os) { *os << b.what; }

class RobotModelErrors : public ::testing::TestWithParam<BadTree> {};

TEST_P(RobotModelErrors, AreNamed) {
  const BadTree& b = GetParam();
  EXPECT_THAT([&] { (void)RobotModel("bad", b.links, b.joints, "bad.urdf"); },
              ThrowsMessage<Error>(HasSubstr(b.message)));
}

Joint with_limits(Joint j, double lower, double upper) {
  j.limits = {true, lower, upper, 0.0, 0.0};
  return j;
}

Joint with_mimic(Joint j, const char* master) {
  j.mimic = Mimic{master, 1.0, 0.0};
  return j;
}

INSTANTIATE_TEST_SUITE_P(
    Trees, RobotModelErrors,
    ::testing::Values(
        BadTree{"no links", {}, {}, "bad.urdf: robot 'bad' has no links"},
        BadTree{"link twice", make_links({"a", "a"}), {}, "bad.urdf: link 'a' is defined twice"},
        BadTree{"joint twice",
                make_links({"a", "b", "c"}),
                {make_joint("j", JointType::Fixed, 0, 1), make_joint("j", JointType::Fixed, 1, 2)},
                "bad.urdf: joint 'j' is defined twice"},
        BadTree{"missing link",
                make_links({"a"}),
                {make_joint("j", JointType::Fixed, 0, 5)},
                "bad.urdf: joint 'j' refers to a link that does not exist"},
        BadTree{
            "two parents",
            make_links({"a", "b", "c"}),
            {make_joint("j1", JointType::Fixed, 0, 2), make_joint("j2", JointType::Fixed, 1, 2)},
            "bad.urdf: link 'c' has two parent joints ('j1' and 'j2')"},
        BadTree{"zero axis",
                make_links({"a", "b"}),
                {make_joint("j", JointType::Revolute, 0, 1, Vector3::Zero())},
                "bad.urdf: joint 'j' has axis (0 0 0)"},
        BadTree{"inverted limits",
                make_links({"a", "b"}),
                {with_limits(make_joint("j", JointType::Revolute, 0, 1), 1.0, -1.0)},
                "bad.urdf: joint 'j' has lower limit 1.000000 above upper limit -1.000000"},
        BadTree{"unknown mimic master",
                make_links({"a", "b"}),
                {with_mimic(make_joint("j", JointType::Revolute, 0, 1), "ghost")},
                "bad.urdf: joint 'j' mimics unknown joint 'ghost'"},
        BadTree{"two roots",
                make_links({"a", "b", "c"}),
                {make_joint("j", JointType::Fixed, 0, 1)},
                "bad.urdf: the links do not form one tree; root links: 'a', 'c'"},
        BadTree{
            "cycle",
            make_links({"a", "b"}),
            {make_joint("j1", JointType::Fixed, 0, 1), make_joint("j2", JointType::Fixed, 1, 0)},
            "bad.urdf: the links do not form one tree; root links: none (a cycle)"}),
    [](const auto& param_info) {
      std::string name = param_info.param.what;
      std::replace(name.begin(), name.end(), ' ', '_');
      return name;
    });

}  // namespace
}  // namespace reuleaux
