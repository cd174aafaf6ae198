// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/environment_collision.hpp"

#include "support/collision_support.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// One revolute joint about z carrying a sphere of radius 0.1 m at 0.5 m from the axis.
constexpr const char* kSphereArm = R"(<robot name="sphere_arm">
  <link name="base_link"/>
  <link name="arm">
    <collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/>
  </joint>
</robot>)";

struct SphereArm {
  RobotModel model = io::parse_urdf(kSphereArm, "sphere_arm.urdf", ".").model;
  KinematicChain chain{model, {"base_link", "arm", Pose::Identity(), {}}};
  CollisionModel collision{model, io::load_collision_meshes(model)};
};

/// Distance from a point to an axis-aligned box (centre c, half edges h), 0 inside.
double point_box_distance(const Vector3& p, const Vector3& c, const Vector3& h) {
  return ((p - c).cwiseAbs() - h).cwiseMax(0.0).norm();
}

Scene box_scene(const Vector3& centre, const Vector3& size, const std::string& frame) {
  Scene scene;
  scene.source = "test scene";
  SceneObject box;
  box.name = "box";
  box.geometry.type = ShapeType::Box;
  box.geometry.size = size;
  box.geometry.T_link_geometry = Pose(Eigen::Translation3d(centre));
  box.frame = frame;
  scene.objects.push_back(box);
  return scene;
}

TEST(EnvironmentCollision, SphereLinkAgainstBoxMatchesClosedForm) {
  const SphereArm arm;
  const Vector3 centre(0.65, 0.1, 0.05);
  const Vector3 size(0.2, 0.3, 0.4);
  const Scene scene = box_scene(centre, size, "");
  const EnvironmentChecker checker(arm.collision, arm.chain, scene);
  const auto ws = checker.make_workspace();
  std::mt19937_64 rng(23);
  int hits = 0;
  for (int k = 0; k < test::scaled(400); ++k) {
    const JointVector q = test::random_configuration(arm.chain, rng);
    const Vector3 c(0.5 * std::cos(q[0]), 0.5 * std::sin(q[0]), 0.0);
    const double expected = point_box_distance(c, centre, 0.5 * size) - 0.1;
    if (std::abs(expected) < 1e-6) {
      continue;
    }
    const bool in = checker.in_collision(q, Pose::Identity(), *ws);
    EXPECT_EQ(in, expected < 0.0) << "q = " << q[0] << ", expected distance " << expected;
    EXPECT_EQ(checker.is_valid(q, *ws), !in);
    const Clearance cl = checker.clearance(q, Pose::Identity(), *ws);
    EXPECT_NEAR(cl.distance_m, std::max(0.0, expected), 1e-4) << "q = " << q[0];
    EXPECT_EQ(cl.link, arm.model.link_index("arm"));
    hits += in ? 1 : 0;
  }
  EXPECT_GT(hits, 0);
}

TEST(EnvironmentCollision, WorldObjectsFollowTheBasePose) {
  const SphereArm arm;
  const Scene scene = box_scene(Vector3(1.0, 0.0, 0.0), Vector3(0.2, 0.2, 0.2), kWorldFrame);
  const EnvironmentChecker checker(arm.collision, arm.chain, scene);
  const auto ws = checker.make_workspace();
  const JointVector q = test::joints({0.0});
  // Sphere surface at x = 0.6, box face at x = 0.9 with the base at the origin.
  EXPECT_NEAR(checker.clearance(q, Pose::Identity(), *ws).distance_m, 0.3, 1e-6);
  const Pose T_world_base(Eigen::Translation3d(0.35, 0.0, 0.0));
  EXPECT_TRUE(checker.in_collision(q, T_world_base, *ws));
  const Pose back(Eigen::Translation3d(-0.2, 0.0, 0.0));
  EXPECT_NEAR(checker.clearance(q, back, *ws).distance_m, 0.5, 1e-6);
  // Turned by pi about z at the origin the arm points away from the box.
  const Pose turned(Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitZ()));
  EXPECT_NEAR(checker.clearance(q, turned, *ws).distance_m, 1.3, 1e-6);
  // A base-frame object ignores the base pose.
  const Scene on_base = box_scene(Vector3(1.0, 0.0, 0.0), Vector3(0.2, 0.2, 0.2), "");
  const EnvironmentChecker carried(arm.collision, arm.chain, on_base);
  const auto ws2 = carried.make_workspace();
  EXPECT_NEAR(carried.clearance(q, T_world_base, *ws2).distance_m, 0.3, 1e-6);
}

TEST(EnvironmentCollision, CombinedCheckerNeedsSelfAndSceneFree) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("ur5", "base_link", "tool0");
  // A wall 0.5 m in front of the stretched arm's tool (x = 0.817 m at q = 0).
  const Scene scene = box_scene(Vector3(0.75, 0.0, 0.0), Vector3(0.1, 2.0, 2.0), "");
  const CollisionChecker checker(r->collision, r->chain, r->acm, scene);
  const auto ws = checker.make_workspace();
  EXPECT_FALSE(checker.is_valid(test::joints({0, 0, 0, 0, 0, 0}), *ws));  // hits the wall
  EXPECT_TRUE(
      checker.is_valid(test::joints({std::numbers::pi, 0, 0, 0, 0, 0}), *ws));  // turned away
  EXPECT_FALSE(
      checker.is_valid(test::joints({std::numbers::pi, 0, 3.0, 0, 0, 0}), *ws));  // self-collision
}

TEST(EnvironmentCollision, BadSceneObjectsAreRejected) {
  const SphereArm arm;
  Scene negative = box_scene(Vector3::Zero(), Vector3(0.2, -0.1, 0.2), "");
  EXPECT_THAT([&] { EnvironmentChecker c(arm.collision, arm.chain, negative); },
              ThrowsMessage<Error>(AllOf(HasSubstr("test scene"), HasSubstr("object 'box'"),
                                         HasSubstr("box size must be > 0, got -0.1"))));
  const Scene unknown = box_scene(Vector3::Zero(), Vector3::Constant(0.1), "shelf_link");
  EXPECT_THAT([&] { EnvironmentChecker c(arm.collision, arm.chain, unknown); },
              ThrowsMessage<Error>(AllOf(HasSubstr("object 'box'"), HasSubstr("'shelf_link'"))));
  const Scene moving = box_scene(Vector3::Zero(), Vector3::Constant(0.1), "arm");
  EXPECT_THAT([&] { EnvironmentChecker c(arm.collision, arm.chain, moving); },
              ThrowsMessage<Error>(HasSubstr("moves with the chain")));
}

}  // namespace
}  // namespace reuleaux
