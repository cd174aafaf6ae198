// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace reuleaux::io {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

RobotModel two_link_model() {
  return parse_urdf(
             "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
             "<joint name='j1' type='revolute'><parent link='a'/><child link='b'/>"
             "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
             "<joint name='j2' type='revolute'><parent link='b'/><child link='c'/>"
             "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>",
             "r.urdf", ".")
      .model;
}

TEST(SrdfLoader, ReadsGroupsEndEffectorsAndCollisionPairs) {
  const RobotModel model = two_link_model();
  const SemanticModel srdf = parse_srdf(
      "<robot name='r'><group name='arm'><chain base_link='a' tip_link='c'/></group>"
      "<group name='joints'><joint name='j1'/><joint name='j2'/></group>"
      "<group name='wrapper'><group name='arm'/></group>"
      "<end_effector name='hand' parent_link='c' group='arm'/>"
      "<disable_collisions link1='a' link2='b' reason='Adjacent'/>"
      "<disable_default_collisions link='c'/>"
      "<enable_collisions link1='c' link2='a' reason='Explicit'/></robot>",
      "r.srdf", model);
  ASSERT_EQ(srdf.groups.size(), 3U);
  EXPECT_EQ(srdf.disabled_collisions.at(0).reason, "Adjacent");
  EXPECT_EQ(srdf.disabled_default_links.at(0), "c");
  EXPECT_EQ(srdf.enabled_collisions.at(0).link2, "a");
  EXPECT_EQ(srdf.end_effectors.at(0).parent_link, "c");
  using Chain = std::pair<std::string, std::string>;
  for (const char* name : {"arm", "joints", "wrapper"}) {
    EXPECT_EQ(group_chain(srdf, *srdf.find_group(name), model), (Chain{"a", "c"})) << name;
  }
}

TEST(SrdfLoader, UnknownLinkIsNamedWithFileAndLine) {
  const RobotModel model = two_link_model();
  EXPECT_THAT(
      [&] {
        (void)parse_srdf(
            "<robot name='r'>\n<disable_collisions link1='a' link2='gripper'/></robot>", "r.srdf",
            model);
      },
      ThrowsMessage<Error>(HasSubstr("r.srdf: <disable_collisions> at line 2 names unknown link "
                                     "'gripper' (robot 'r')")));
}

TEST(SrdfLoader, UnknownJointAndSubgroupAreNamed) {
  const RobotModel model = two_link_model();
  EXPECT_THAT(
      [&] {
        (void)parse_srdf("<robot name='r'><group name='g'><joint name='elbow'/></group></robot>",
                         "r.srdf", model);
      },
      ThrowsMessage<Error>(HasSubstr("names unknown joint 'elbow'")));
  EXPECT_THAT(
      [&] {
        (void)parse_srdf("<robot name='r'><group name='g'><group name='h'/></group></robot>",
                         "r.srdf", model);
      },
      ThrowsMessage<Error>(HasSubstr("group 'g' names unknown subgroup 'h'")));
}

TEST(SrdfLoader, MalformedXmlNamesTheLine) {
  const RobotModel model = two_link_model();
  EXPECT_THAT(
      [&] { (void)parse_srdf("<robot name='r'>\n<group name='g'>\n</robot>", "r.srdf", model); },
      ThrowsMessage<Error>(HasSubstr("r.srdf: malformed XML at line")));
}

TEST(SrdfLoader, RealRobotSrdfsLoadAgainstTheirUrdf) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  struct Case {
    const char* urdf;
    const char* srdf;
    const char* group;
    const char* base;
    const char* tip;
  };
  for (const Case& c :
       {Case{"ur5/ur5.urdf", "ur5/ur5.srdf", "manipulator", "base_link", "tool0"},
        Case{"panda/panda.urdf", "panda/panda.srdf", "panda_arm", "panda_link0", "panda_link8"},
        Case{"iiwa14/iiwa14.urdf", "iiwa14/iiwa14.srdf", "manipulator", "iiwa_link_0",
             "iiwa_link_ee"},
        Case{"fetch/fetch.urdf", "fetch/fetch.srdf", "arm", "torso_lift_link", "wrist_roll_link"},
        Case{"pr2/pr2.urdf", "pr2/pr2.srdf", "right_arm", "torso_lift_link", "r_wrist_roll_link"},
        Case{"kinova_j2n6s300/kinova_j2n6s300.urdf", "kinova_j2n6s300/kinova_j2n6s300.srdf", "arm",
             "root", "j2n6s300_end_effector"}}) {
    SCOPED_TRACE(c.srdf);
    const RobotModel model = load_urdf(test::shared_robot(c.urdf)).model;
    const SemanticModel srdf = load_srdf(test::shared_robot(c.srdf), model);
    EXPECT_FALSE(srdf.disabled_collisions.empty() && srdf.disabled_default_links.empty());
    const PlanningGroup* group = srdf.find_group(c.group);
    ASSERT_NE(group, nullptr);
    const auto chain = group_chain(srdf, *group, model);
    ASSERT_TRUE(chain.has_value());
    EXPECT_EQ(chain->first, c.base);
    EXPECT_EQ(chain->second, c.tip);
  }
}

}  // namespace
}  // namespace reuleaux::io
