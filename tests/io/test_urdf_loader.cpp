// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <console_bridge/console.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

namespace reuleaux::io {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct RealRobot {
  const char* file;
  const char* base;
  const char* tip;
  std::size_t dof;
  Vector3 tip_at_zero;  ///< from the robot's SOURCE.md
};

void PrintTo(const RealRobot& r, std::ostream* os) { *os << r.file; }

class RealRobots : public ::testing::TestWithParam<RealRobot> {};

TEST_P(RealRobots, LoadWithTheirChainAndMatchSourceCheckValue) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RealRobot& r = GetParam();
  const UrdfLoadResult loaded = load_urdf(test::shared_robot(r.file));
  // The PR2 declares materials without colour: one summary line, nothing else.
  EXPECT_LE(loaded.warnings.size(), 1U);
  for (const std::string& w : loaded.warnings) {
    EXPECT_THAT(w, HasSubstr("without colour or texture ignored"));
  }
  const KinematicChain chain(loaded.model, {r.base, r.tip, Pose::Identity(), {}});
  EXPECT_EQ(chain.dof(), r.dof);
  KinematicsWorkspace ws(chain);
  const Pose T = forward_kinematics(chain, JointVector::Zero(static_cast<Eigen::Index>(r.dof)), ws);
  if (!std::isnan(r.tip_at_zero.x())) {  // Kinova's SOURCE.md gives no check value
    EXPECT_LT((T.translation() - r.tip_at_zero).norm(), 1e-3)
        << "tip at q = 0: " << T.translation().transpose();
  }
  EXPECT_GE(chain.reach_radius(), T.translation().norm());
  for (const Link& link : loaded.model.links()) {
    for (const Geometry& g : link.collision) {
      if (g.type == ShapeType::Mesh) {
        EXPECT_TRUE(std::filesystem::is_regular_file(g.mesh_path)) << g.mesh_path;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    SharedRobots, RealRobots,
    ::testing::Values(
        RealRobot{"ur5/ur5.urdf", "base_link", "tool0", 6, {0.81725, 0.19145, -0.00549}},
        RealRobot{"panda/panda.urdf", "panda_link0", "panda_hand_tcp", 7, {0.088, 0, 0.8226}},
        RealRobot{"iiwa14/iiwa14.urdf", "iiwa_link_0", "iiwa_link_ee", 7, {0, 0, 1.306}},
        RealRobot{"motoman_mh5/motoman_mh5.urdf", "base_link", "link_t", 6, {0.4795, 0, 0.6799}},
        RealRobot{"kuka_kr6r900_2/kuka_kr6r900_2.urdf", "base_link", "tool0", 6, {0.990, 0, 0.425}},
        RealRobot{
            "kuka_kr6r900sixx/kuka_kr6r900sixx.urdf", "base_link", "tool0", 6, {0.980, 0, 0.435}},
        RealRobot{"kinova_j2n6s300/kinova_j2n6s300.urdf",
                  "root",
                  "j2n6s300_end_effector",
                  6,
                  {std::nan(""), 0, 0}},
        RealRobot{"fetch/fetch.urdf", "base_link", "gripper_link", 8, {1.1281, 0, 0.7860}},
        RealRobot{"pr2/pr2.urdf", "base_link", "r_gripper_tool_frame", 8, {0.951, -0.188, 0.7397}},
        RealRobot{"husky_ur5/husky_ur5.urdf",
                  "base_link",
                  "ur5_arm_tool0",
                  6,
                  {0.5791, -0.8171, 0.2460}}),
    [](const auto& param_info) {
      std::string name = param_info.param.file;
      return name.substr(0, name.find('/'));
    });

UrdfLoadResult parse(const std::string& body) {
  return parse_urdf("<robot name='r'>" + body + "</robot>", "test.urdf", ".");
}

const std::string kTwoLinks =
    "<link name='a'/><link name='b'/>"
    "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
    "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";

TEST(UrdfLoader, ReadsLimitsAxisAndOrigin) {
  const UrdfLoadResult r = parse(
      "<link name='a'/><link name='b'/>"
      "<joint name='j' type='prismatic'><parent link='a'/><child link='b'/>"
      "<origin xyz='1 2 3' rpy='0 0 1.5707963267948966'/><axis xyz='0 0 2'/>"
      "<limit lower='-0.1' upper='0.4' effort='5' velocity='0.5'/></joint>");
  const Joint& j = r.model.joints().at(0);
  EXPECT_EQ(j.type, JointType::Prismatic);
  EXPECT_TRUE(j.limits.has_position_limits);
  EXPECT_DOUBLE_EQ(j.limits.lower, -0.1);
  EXPECT_DOUBLE_EQ(j.limits.upper, 0.4);
  EXPECT_DOUBLE_EQ(j.limits.velocity, 0.5);
  EXPECT_TRUE(j.axis.isApprox(Vector3::UnitZ()));
  EXPECT_TRUE(j.T_parent_joint.translation().isApprox(Vector3(1, 2, 3)));
  EXPECT_TRUE((j.T_parent_joint.linear() * Vector3::UnitX()).isApprox(Vector3::UnitY(), 1e-12));
}

TEST(UrdfLoader, AxesAreNormalisedWithoutOverflowAndZeroAxesAreRefused) {
  const auto joint = [](const std::string& axis) {
    return "<link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/>"
           "<child link='b'/><axis xyz='" +
           axis + "'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  };
  // |(0 0 1e200)| overflows to infinity and 1e-200^2 underflows: both are still directions.
  EXPECT_TRUE(parse(joint("0 0 1e200")).model.joints()[0].axis.isApprox(Vector3::UnitZ()));
  EXPECT_TRUE(parse(joint("1e-200 0 0")).model.joints()[0].axis.isApprox(Vector3::UnitX()));
  EXPECT_THAT([&] { (void)parse(joint("0 0 0")); },
              ThrowsMessage<Error>(HasSubstr("joint 'j' has axis (0 0 0); it must be finite "
                                             "and non-zero")));
}

TEST(UrdfLoader, EveryNumberIsCheckedFiniteAndInRangeWithItsLine) {
  const auto with = [](const std::string& body) {
    return "<link name='a'><collision><geometry>" + body +
           "</geometry></collision></link><link name='b'/>"
           "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
           "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  };
  // urdfdom drops a collision element whose number it cannot read; it must be an error.
  EXPECT_THAT(
      [&] { (void)parse(with("<sphere radius='nan'/>")); },
      ThrowsMessage<Error>(HasSubstr("<sphere radius=\"nan\">: nan is not a finite number")));
  EXPECT_THAT([&] { (void)parse(with("<mesh filename='x.stl' scale='1 nan 1'/>")); },
              ThrowsMessage<Error>(HasSubstr("<mesh scale=\"1 nan 1\">: nan is not a finite")));
  EXPECT_THAT([&] { (void)parse(with("<box size='1e300 1 1'/>")); },
              ThrowsMessage<Error>(HasSubstr("1e+300 is outside +-1e+06")));
  EXPECT_THAT([&] { (void)parse(with("<box size='1 1'/>")); },
              ThrowsMessage<Error>(HasSubstr("<box size=\"1 1\">: expected 3 numbers")));
  EXPECT_THAT([&] { (void)parse(with("<cylinder radius='.1' length='two'/>")); },
              ThrowsMessage<Error>(HasSubstr("<cylinder length=\"two\">: expected 1 number")));
  EXPECT_THAT(
      [&] {
        (void)parse(
            "<link name='a'/><link name='b'/><joint name='j' type='revolute'>"
            "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
            "<limit lower='-1e9' upper='1'/></joint>");
      },
      ThrowsMessage<Error>(HasSubstr("<limit lower=\"-1e9\">: -1e+09 is outside")));
}

TEST(UrdfLoader, MalformedXmlNamesFileAndLine) {
  EXPECT_THAT(
      [] { (void)parse_urdf("<robot name='r'>\n<link name='a'>\n</robot>", "bad.urdf", "."); },
      ThrowsMessage<Error>(HasSubstr("bad.urdf: malformed XML at line")));
}

TEST(UrdfLoader, MissingFileIsNamed) {
  EXPECT_THAT([] { (void)load_urdf("/nonexistent/robot.urdf"); },
              ThrowsMessage<Error>(HasSubstr("/nonexistent/robot.urdf: robot description file "
                                             "does not exist")));
}

TEST(UrdfLoader, RevoluteJointWithoutLimitsIsRefused) {
  EXPECT_THAT(
      [] {
        (void)parse(
            "<link name='a'/><link name='b'/><joint name='elbow' type='revolute'>"
            "<parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint>");
      },
      ThrowsMessage<Error>(HasSubstr("test.urdf: joint 'elbow' (line 1) is revolute but has no "
                                     "<limit>")));
}

TEST(UrdfLoader, UnknownJointTypeIsNamed) {
  EXPECT_THAT(
      [] {
        (void)parse(
            "<link name='a'/><link name='b'/><joint name='j' type='hinge'>"
            "<parent link='a'/><child link='b'/></joint>");
      },
      ThrowsMessage<Error>(HasSubstr("joint 'j' (line 1) has unknown type 'hinge'")));
}

TEST(UrdfLoader, NegativeBoxSizeIsRefused) {
  EXPECT_THAT(
      [] {
        (void)parse(
            "<link name='a'><collision><geometry><box size='-0.1 0.2 0.2'/></geometry>"
            "</collision></link>");
      },
      ThrowsMessage<Error>(HasSubstr("link 'a' collision (line 1): box size '-0.1 0.2 0.2' has "
                                     "a negative edge length")));
}

TEST(UrdfLoader, MissingCollisionMeshIsAnError) {
  EXPECT_THAT(
      [] {
        (void)parse(
            "<link name='a'><collision><geometry><mesh filename='meshes/none.stl'/>"
            "</geometry></collision></link>");
      },
      ThrowsMessage<Error>(HasSubstr("test.urdf: link 'a' collision: mesh file "
                                     "'./meshes/none.stl' does not exist")));
}

TEST(UrdfLoader, MissingVisualMeshIsAWarningUnlessRequired) {
  const std::string body =
      "<link name='a'><visual><geometry><mesh filename='none.dae'/></geometry></visual></link>";
  const UrdfLoadResult r = parse(body);
  ASSERT_EQ(r.warnings.size(), 1U);
  EXPECT_THAT(r.warnings[0], HasSubstr("link 'a' visual: mesh file './none.dae' does not exist"));
  EXPECT_TRUE(r.model.links()[0].visual.empty());
  UrdfLoadOptions strict;
  strict.require_visual_meshes = true;
  EXPECT_THROW((void)parse_urdf("<robot name='r'>" + body + "</robot>", "t.urdf", ".", strict),
               Error);
}

TEST(UrdfLoader, ResolvesPackageUrisThroughThePackagePath) {
  const std::filesystem::path root = std::filesystem::path(::testing::TempDir()) / "pkgpath";
  std::filesystem::create_directories(root / "my_robot" / "meshes");
  std::ofstream(root / "my_robot" / "meshes" / "link.stl") << "solid x\nendsolid x\n";
  const std::string body =
      "<link name='a'><collision><geometry><mesh filename='package://my_robot/meshes/link.stl' "
      "scale='0.001 0.001 0.001'/></geometry></collision></link>";
  EXPECT_THAT([&] { (void)parse(body); },
              ThrowsMessage<Error>(HasSubstr("package 'my_robot' cannot be resolved without a "
                                             "package path")));
  UrdfLoadOptions options;
  options.package_paths = {root / "elsewhere", root};
  const UrdfLoadResult r =
      parse_urdf("<robot name='r'>" + body + "</robot>", "t.urdf", ".", options);
  const Geometry& g = r.model.links()[0].collision.at(0);
  EXPECT_EQ(g.type, ShapeType::Mesh);
  EXPECT_EQ(g.mesh_path, (root / "my_robot" / "meshes" / "link.stl").string());
  EXPECT_TRUE(g.mesh_scale.isApprox(Vector3::Constant(0.001)));
  // file:// URIs are absolute paths.
  const std::string file_body = "<link name='a'><collision><geometry><mesh filename='file://" +
                                (root / "my_robot/meshes/link.stl").string() +
                                "'/></geometry></collision></link>";
  EXPECT_NO_THROW((void)parse(file_body));
}

TEST(UrdfLoader, HarmlessParserMessagesBecomeOneWarningLine) {
  const std::string file = test::test_data("empty_material.urdf").string();
  ::testing::internal::CaptureStderr();
  const UrdfLoadResult r = load_urdf(file);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  ASSERT_EQ(r.warnings.size(), 1U);
  EXPECT_EQ(r.warnings[0], file +
                               ": 1 material without colour or texture ignored ('Caster'; "
                               "urdfdom: \"Material [Caster] color has no rgba\")");
  EXPECT_EQ(r.model.joints().size(), 1U);
}

TEST(UrdfLoader, Pr2LoadsWithOneWarningAndNothingOnStderr) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const std::string file = test::shared_robot("pr2/pr2.urdf").string();
  ::testing::internal::CaptureStderr();
  const UrdfLoadResult r = load_urdf(file);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  ASSERT_EQ(r.warnings.size(), 1U);
  // pr2.urdf declares Caster, Wheel_l, Wheel_r and RollLinks with no <color> or <texture>.
  EXPECT_THAT(r.warnings[0], HasSubstr(file + ": 4 materials without colour or texture ignored "
                                              "('Caster', 'Wheel_l', 'Wheel_r', 'RollLinks'; "));
}

TEST(UrdfLoader, JointNamingAnUnknownLinkIsRefusedBeforeTheParser) {
  EXPECT_THAT(
      [] {
        (void)parse(
            "<link name='a'/><link name='b'/>"
            "<joint name='j' type='fixed'><parent link='nowhere'/><child link='b'/></joint>");
      },
      ThrowsMessage<Error>(HasSubstr("joint 'j' (line 1) names link 'nowhere', which is not "
                                     "defined")));
}

TEST(UrdfLoader, ParserRejectionGivesTheParsersReason) {
  ::testing::internal::CaptureStderr();
  EXPECT_THAT(
      [] {
        // A limit without effort: urdfdom's own rule, which the loader does not check first.
        (void)parse(
            "<link name='a'/><link name='b'/>"
            "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
            "<limit lower='-1' upper='1'/></joint>");
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("test.urdf: the robot description was rejected by the "
                                           "URDF parser: "),
                                 HasSubstr("joint limit: no effort"))));
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

/// Records what console_bridge sends it.
class RecordingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel /*level*/, const char* /*filename*/,
           int /*line*/) override {
    messages.push_back(text);
  }
  std::vector<std::string> messages;
};

TEST(UrdfLoader, RestoresTheApplicationsConsoleHandler) {
  RecordingHandler mine;
  console_bridge::OutputHandler* const previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&mine);
  const UrdfLoadResult r = load_urdf(test::test_data("empty_material.urdf"));
  CONSOLE_BRIDGE_logError("after the load");
  console_bridge::useOutputHandler(previous);
  EXPECT_EQ(r.warnings.size(), 1U);
  // The parser's messages went to the load result, later ones to the application's handler.
  EXPECT_THAT(mine.messages, ::testing::ElementsAre(HasSubstr("after the load")));
}

TEST(UrdfLoader, SplitsPathLists) {
  const auto paths = split_path_list("/a::/b/c:");
  ASSERT_EQ(paths.size(), 2U);
  EXPECT_EQ(paths[0], "/a");
  EXPECT_EQ(paths[1], "/b/c");
}

TEST(KinematicChainErrors, UnknownLinkNamesFileAndLink) {
  const UrdfLoadResult r = parse(kTwoLinks);
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(r.model, {"a", "hand", Pose::Identity(), {}});
      },
      ThrowsMessage<Error>(HasSubstr("test.urdf: no link named 'hand' in robot 'r'")));
}

TEST(KinematicChainErrors, ChainWithoutMovingJointsIsRefused) {
  const UrdfLoadResult r = parse(kTwoLinks);
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(r.model, {"a", "a", Pose::Identity(), {}});
      },
      ThrowsMessage<Error>(HasSubstr("the chain from 'a' to 'a' has no moving joints")));
}

TEST(KinematicChainErrors, NoPathThroughAFloatingJoint) {
  const UrdfLoadResult r = parse(
      "<link name='world'/><link name='a'/><link name='b'/>"
      "<joint name='free' type='floating'><parent link='world'/><child link='a'/></joint>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
      "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>");
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(r.model, {"world", "b", Pose::Identity(), {}});
      },
      ThrowsMessage<Error>(HasSubstr("no kinematic chain from 'world' to 'b': the path "
                                     "crosses floating joint 'free'")));
}

TEST(KinematicChainErrors, FixedPositionOfUnknownJoint) {
  const UrdfLoadResult r = parse(kTwoLinks);
  EXPECT_THAT(
      [&] {
        (void)KinematicChain(r.model, {"a", "b", Pose::Identity(), {{"torso", 0.1}}});
      },
      ThrowsMessage<Error>(HasSubstr("no joint named 'torso'")));
}

TEST(KinematicChain, ContinuousJointsSpanMinusPiToPi) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const UrdfLoadResult r = load_urdf(test::shared_robot("kinova_j2n6s300/kinova_j2n6s300.urdf"));
  const KinematicChain chain(r.model, {"root", "j2n6s300_end_effector", Pose::Identity(), {}});
  EXPECT_EQ(r.model.joints()[chain.joints()[0].model_joint].type, JointType::Continuous);
  EXPECT_DOUBLE_EQ(chain.lower_limits()[0], -std::numbers::pi);
  EXPECT_DOUBLE_EQ(chain.upper_limits()[0], std::numbers::pi);
}

}  // namespace
}  // namespace reuleaux::io
