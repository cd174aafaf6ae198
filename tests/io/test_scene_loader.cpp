// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

TEST(SceneLoader, ReadsEveryShapeTypeWithPoses) {
  const fs::path dir(::testing::TempDir());
  {
    std::ofstream f(dir / "scene_cube.obj");
    for (int i = 0; i < 8; ++i) {
      f << "v " << ((i & 1) ? 0.5 : -0.5) << ' ' << ((i & 2) ? 0.5 : -0.5) << ' '
        << ((i & 4) ? 0.5 : -0.5) << '\n';
    }
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const std::string yaml = R"(objects:
  - name: table
    type: box
    size: [1.2, 0.8, 0.04]
    pose: {position: [0.8, 0, 0.7], orientation: [0, 0, 0.7071068, 0.7071068]}
    frame: world
  - {name: post, type: cylinder, radius: 0.05, length: 1.0, pose: {position: [0.5, 0.5, 0.5], rpy: [0, 0, 1.5707963]}}
  - {name: ball, type: sphere, radius: 0.1}
  - {name: bin, type: mesh, filename: scene_cube.obj, scale: 0.5}
)";
  const Scene scene = io::parse_scene(yaml, "scene.yaml", dir);
  ASSERT_EQ(scene.objects.size(), 4U);
  const SceneObject& table = scene.objects[0];
  EXPECT_EQ(table.geometry.type, ShapeType::Box);
  EXPECT_EQ(table.frame, kWorldFrame);
  EXPECT_TRUE(table.geometry.size.isApprox(Vector3(1.2, 0.8, 0.04)));
  EXPECT_TRUE(table.geometry.T_link_geometry.translation().isApprox(Vector3(0.8, 0, 0.7)));
  // Quaternion and rpy give the same quarter turn about z.
  const Eigen::Matrix3d quarter =
      Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(table.geometry.T_link_geometry.linear().isApprox(quarter, 1e-6));
  EXPECT_TRUE(scene.objects[1].geometry.T_link_geometry.linear().isApprox(quarter, 1e-6));
  EXPECT_EQ(scene.objects[1].geometry.size.x(), 0.05);
  EXPECT_EQ(scene.objects[2].frame, "");
  const SceneObject& bin = scene.objects[3];
  ASSERT_LT(bin.mesh, scene.meshes.size());
  const MeshBounds b = bounds(scene.meshes[bin.mesh]);
  EXPECT_TRUE(b.max.isApprox(Vector3::Constant(0.25), 1e-9));
}

TEST(SceneLoader, UrdfOfFixedObjectsBecomesOneObjectPerGeometry) {
  const Scene scene = io::load_scene_urdf(test::test_data("planar_3r.urdf"));
  const RobotModel model = io::load_urdf(test::test_data("planar_3r.urdf")).model;
  std::size_t shapes = 0;
  for (const Link& l : model.links()) {
    shapes += l.collision.size();
  }
  EXPECT_EQ(scene.objects.size(), shapes);
  for (const SceneObject& o : scene.objects) {
    EXPECT_EQ(o.frame, kWorldFrame);
  }
}

TEST(SceneLoader, BadEntriesNameFileAndObject) {
  const fs::path dir(::testing::TempDir());
  const auto parse = [&](const std::string& yaml) {
    return io::parse_scene(yaml, "scene.yaml", dir);
  };
  EXPECT_THAT([&] { (void)parse("objects:\n  - {name: shelf, type: box, size: [1, -0.2, 1]}\n"); },
              ThrowsMessage<Error>(AllOf(HasSubstr("scene.yaml: object 'shelf'"),
                                         HasSubstr("box 'size' must be > 0, got -0.2"))));
  EXPECT_THAT([&] { (void)parse("objects:\n  - {name: ball, type: sphere, radius: 0}\n"); },
              ThrowsMessage<Error>(HasSubstr("object 'ball': 'radius' must be > 0")));
  EXPECT_THAT([&] { (void)parse("objects:\n  - {name: bin, type: mesh, filename: no_bin.stl}\n"); },
              ThrowsMessage<Error>(AllOf(HasSubstr("scene.yaml: object 'bin'"),
                                         HasSubstr("no_bin.stl' does not exist"))));
  EXPECT_THAT([&] { (void)parse("objects:\n  - {name: x, type: cone}\n"); },
              ThrowsMessage<Error>(HasSubstr("object 'x': unknown type 'cone'")));
  EXPECT_THAT([&] { (void)parse("objects:\n  - {name: x, type: box, size: [1, 1]}\n"); },
              ThrowsMessage<Error>(HasSubstr("'size' must be a list of 3 numbers")));
  EXPECT_THAT([&] { (void)parse("objects: [\n"); },
              ThrowsMessage<Error>(HasSubstr("scene.yaml: malformed YAML at line")));
  const RobotModel model = io::load_urdf(test::test_data("planar_3r.urdf")).model;
  EXPECT_THAT(
      [&] {
        (void)io::parse_scene(
            "objects:\n  - {name: tray, type: sphere, radius: 0.1, frame: gripper}\n", "scene.yaml",
            dir, &model);
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("scene.yaml: object 'tray'"),
                                 HasSubstr("frame 'gripper' is neither 'world' nor a link"))));
}

}  // namespace
}  // namespace reuleaux
