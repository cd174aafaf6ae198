// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/chain_selection.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

RobotModel load(const char* file) { return io::load_urdf(test::test_data(file)).model; }

std::string default_tip(const RobotModel& model, const SemanticModel* srdf = nullptr) {
  return default_tip_link(model, model.root_link(), srdf);
}

/// A revolute joint about z, 0.1 m along x of its parent.
std::string revolute(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name='" + name + "' type='revolute'><parent link='" + parent + "'/><child link='" +
         child +
         "'/><origin xyz='0.1 0 0'/><axis xyz='0 0 1'/>"
         "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
}

std::string fixed(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" +
         child + "'/></joint>";
}

std::string links(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) {
    out += std::string("<link name='") + n + "'/>";
  }
  return out;
}

RobotModel parse(const std::string& body) {
  return io::parse_urdf("<robot name='r'>" + body + "</robot>", "r.urdf", ".").model;
}

TEST(ChainSelection, ToolFrameWinsOverALongerFingerChain) {
  const RobotModel model = load("mimic_gripper.urdf");
  const auto candidates = arm_chain_candidates(model, model.root_link());
  ASSERT_EQ(candidates.size(), 1U);
  EXPECT_EQ(candidates[0].base_link, "base_link");
  EXPECT_EQ(candidates[0].tip_link, "gripper_tcp");
  EXPECT_EQ(candidates[0].dof, 2U);
  EXPECT_EQ(candidates[0].why, "name '*_tcp'");
  EXPECT_EQ(default_tip(model), "gripper_tcp");
}

TEST(ChainSelection, WithoutToolFramesTheLongestChainIsTaken) {
  EXPECT_TRUE(arm_chain_candidates(load("planar_2r.urdf"), 0).empty());
  EXPECT_EQ(default_tip(load("planar_2r.urdf")), "tip");
  EXPECT_EQ(default_tip(load("planar_3r.urdf")), "tip");
}

TEST(ChainSelection, FallbackSkipsFingersAndLinksMovedLastByAMimicJoint) {
  // arm: a -> b -> c (2 joints); from c an actuated finger (2 more joints) and a mimic joint.
  const RobotModel model =
      parse(links({"a", "b", "c", "finger_1", "finger_2", "follower"}) + revolute("j1", "a", "b") +
            revolute("j2", "b", "c") + revolute("f1", "c", "finger_1") +
            revolute("f2", "finger_1", "finger_2") +
            "<joint name='m' type='revolute'><parent link='c'/><child link='follower'/>"
            "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/>"
            "<mimic joint='j2'/></joint>");
  EXPECT_EQ(default_tip(model), "c");
}

TEST(ChainSelection, MoreMovingJointsFirstThenNamePatternOrder) {
  const RobotModel model = parse(
      links({"base", "l1", "l2", "l3", "ee_link", "tool0", "wrist_tcp"}) +
      revolute("j1", "base", "l1") + revolute("j2", "l1", "l2") + fixed("f1", "l2", "ee_link") +
      fixed("f2", "l2", "tool0") + revolute("j3", "l2", "l3") + fixed("f3", "l3", "wrist_tcp"));
  const auto candidates = arm_chain_candidates(model, model.root_link());
  ASSERT_EQ(candidates.size(), 3U);
  EXPECT_EQ(candidates[0].tip_link, "wrist_tcp");
  EXPECT_EQ(candidates[0].dof, 3U);
  EXPECT_EQ(candidates[1].tip_link, "tool0");
  EXPECT_EQ(candidates[2].tip_link, "ee_link");
  EXPECT_EQ(candidates[2].why, "name '*_ee*'");
  // From a base further down, only what lies below it counts.
  const auto below = arm_chain_candidates(model, model.link_index("l2"));
  ASSERT_EQ(below.size(), 1U);
  EXPECT_EQ(below[0].base_link, "l2");
  EXPECT_EQ(below[0].tip_link, "wrist_tcp");
  EXPECT_EQ(below[0].dof, 1U);
}

TEST(ChainSelection, SrdfEndEffectorParentIsACandidate) {
  const RobotModel model = load("planar_2r.urdf");
  const SemanticModel srdf = io::parse_srdf(
      "<robot name='planar_2r'><group name='hand'><link name='tip'/></group>"
      "<end_effector name='hand' parent_link='link2' group='hand'/></robot>",
      "planar_2r.srdf", model);
  const auto candidates = arm_chain_candidates(model, model.root_link(), &srdf);
  ASSERT_EQ(candidates.size(), 1U);
  EXPECT_EQ(candidates[0].tip_link, "link2");
  EXPECT_EQ(candidates[0].why, "parent of SRDF end effector 'hand'");
  EXPECT_EQ(default_tip(model, &srdf), "link2");
  EXPECT_EQ(default_tip(model), "tip");
}

struct RobotTip {
  const char* file;
  const char* tip;  ///< the tool frame its SOURCE.md names
  std::size_t dof;
};

void PrintTo(const RobotTip& r, std::ostream* os) { *os << r.file; }

class DefaultChainOfSharedRobots : public ::testing::TestWithParam<RobotTip> {};

TEST_P(DefaultChainOfSharedRobots, EndsInItsToolFrameAndMatchesWholeTreeKinematics) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotTip& r = GetParam();
  const io::UrdfLoadResult loaded = io::load_urdf(test::shared_robot(r.file));
  const RobotModel& model = loaded.model;
  const std::string tip = default_tip(model);
  EXPECT_EQ(tip, r.tip);
  EXPECT_THAT(tip, Not(HasSubstr("finger")));
  const std::string base = model.links()[model.root_link()].name;
  const KinematicChain chain(model, {base, tip, Pose::Identity(), {}});
  EXPECT_EQ(chain.dof(), r.dof);
  EXPECT_TRUE(chain.followers().empty());
  // FK at q = 0 against the whole tree's poses with the chain's joints at 0.
  std::vector<double> q_all = model.default_positions();
  for (const ChainJoint& j : chain.joints()) {
    q_all[j.model_joint] = 0.0;
  }
  const std::vector<Pose> T_root_link = model.link_poses(q_all);
  KinematicsWorkspace ws(chain);
  const Pose T =
      forward_kinematics(chain, JointVector::Zero(static_cast<Eigen::Index>(chain.dof())), ws);
  EXPECT_TRUE(test::pose_near(T, T_root_link[model.link_index(tip)], 1e-12, 1e-12));
}

INSTANTIATE_TEST_SUITE_P(
    SharedRobots, DefaultChainOfSharedRobots,
    ::testing::Values(RobotTip{"ur5/ur5.urdf", "tool0", 6},
                      RobotTip{"panda/panda.urdf", "panda_hand_tcp", 7},
                      RobotTip{"iiwa14/iiwa14.urdf", "iiwa_link_ee", 7},
                      RobotTip{"motoman_mh5/motoman_mh5.urdf", "link_t", 6},
                      RobotTip{"kuka_kr6r900_2/kuka_kr6r900_2.urdf", "tool0", 6},
                      RobotTip{"kuka_kr6r900sixx/kuka_kr6r900sixx.urdf", "tool0", 6},
                      RobotTip{"kinova_j2n6s300/kinova_j2n6s300.urdf", "j2n6s300_end_effector", 6},
                      RobotTip{"fetch/fetch.urdf", "gripper_link", 8},
                      RobotTip{"pr2/pr2.urdf", "r_gripper_tool_frame", 8},
                      RobotTip{"husky_ur5/husky_ur5.urdf", "ur5_arm_tool0", 6}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('/'));
    });

TEST(ChainSelection, Pr2ListsBothArmsAndPandaItsSrdfFlange) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel pr2 = io::load_urdf(test::shared_robot("pr2/pr2.urdf")).model;
  const auto arms = arm_chain_candidates(pr2, pr2.root_link());
  ASSERT_GE(arms.size(), 2U);
  EXPECT_EQ(arms[0].tip_link, "r_gripper_tool_frame");
  EXPECT_EQ(arms[1].tip_link, "l_gripper_tool_frame");
  EXPECT_EQ(arms[1].dof, 8U);

  const RobotModel panda = io::load_urdf(test::shared_robot("panda/panda.urdf")).model;
  const SemanticModel srdf = io::load_srdf(test::shared_robot("panda/panda.srdf"), panda);
  const auto panda_arms = arm_chain_candidates(panda, panda.root_link(), &srdf);
  ASSERT_EQ(panda_arms.size(), 2U);
  EXPECT_EQ(panda_arms[0].tip_link, "panda_hand_tcp");
  EXPECT_EQ(panda_arms[1].tip_link, "panda_link8");
  EXPECT_EQ(panda_arms[1].why, "parent of SRDF end effector 'panda_hand'");
}

}  // namespace
}  // namespace reuleaux
