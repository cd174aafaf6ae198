// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

/// A unit cube centred on the origin as ASCII STL (12 triangles).
fs::path write_ascii_stl_cube(const fs::path& path) {
  std::ofstream f(path);
  const double c[8][3] = {{-.5, -.5, -.5}, {.5, -.5, -.5}, {.5, .5, -.5}, {-.5, .5, -.5},
                          {-.5, -.5, .5},  {.5, -.5, .5},  {.5, .5, .5},  {-.5, .5, .5}};
  const int t[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  f << "solid cube\n";
  for (const auto& tri : t) {
    f << " facet normal 0 0 0\n  outer loop\n";
    for (int v : tri) {
      f << "   vertex " << c[v][0] << ' ' << c[v][1] << ' ' << c[v][2] << '\n';
    }
    f << "  endloop\n endfacet\n";
  }
  f << "endsolid cube\n";
  return path;
}

TEST(MeshLoader, AsciiStlAndObjCubesLoadWithScale) {
  const fs::path dir(::testing::TempDir());
  const fs::path stl = write_ascii_stl_cube(dir / "mesh_cube.stl");
  const fs::path obj = dir / "mesh_cube.obj";
  {
    std::ofstream f(obj);
    for (int i = 0; i < 8; ++i) {
      f << "v " << ((i & 1) ? 0.5 : -0.5) << ' ' << ((i & 2) ? 0.5 : -0.5) << ' '
        << ((i & 4) ? 0.5 : -0.5) << '\n';
    }
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const Vector3 scale(2.0, 0.5, 0.1);
  for (const fs::path& file : {stl, obj}) {
    const TriangleMesh mesh = io::load_mesh(file, scale, "test");
    EXPECT_EQ(mesh.triangles.size(), 12U) << file;
    const MeshBounds b = bounds(mesh);
    EXPECT_TRUE(b.min.isApprox(-0.5 * scale, 1e-6)) << file << ": " << b.min.transpose();
    EXPECT_TRUE(b.max.isApprox(0.5 * scale, 1e-6)) << file << ": " << b.max.transpose();
  }
}

TEST(MeshLoader, ScaledRealMeshHasScaledBounds) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  // The PR2's Kinect mount is given in millimetres with scale 0.001 in its URDF.
  const fs::path file =
      test::shared_robot("pr2/meshes/sensors/kinect_prosilica_v0/115x100_swept_back--coarse.STL");
  const TriangleMesh raw = io::load_mesh(file, Vector3::Ones(), "test");
  const TriangleMesh scaled = io::load_mesh(file, Vector3::Constant(0.001), "test");
  ASSERT_EQ(raw.triangles.size(), scaled.triangles.size());
  const MeshBounds a = bounds(raw);
  const MeshBounds b = bounds(scaled);
  EXPECT_TRUE(b.min.isApprox(0.001 * a.min, 1e-9));
  EXPECT_TRUE(b.max.isApprox(0.001 * a.max, 1e-9));
  // Millimetres in the file: the scaled mount is some 0.1 m across, not 100 m.
  EXPECT_GT((b.max - b.min).maxCoeff(), 0.05);
  EXPECT_LT((b.max - b.min).maxCoeff(), 0.5);
}

TEST(MeshLoader, ColladaMatchesTheCollisionStlOfTheSameLink) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const fs::path dir = test::shared_robot("kuka_kr6r900sixx/meshes/kr6r900sixx");
  const MeshBounds dae = bounds(io::load_mesh(dir / "visual/link_2.dae", Vector3::Ones(), "t"));
  const MeshBounds stl = bounds(io::load_mesh(dir / "collision/link_2.stl", Vector3::Ones(), "t"));
  // Same link, same frame and unit: the visual and the (coarser) collision shell agree to a few
  // centimetres.
  EXPECT_LT((dae.min - stl.min).cwiseAbs().maxCoeff(), 0.03) << dae.min.transpose();
  EXPECT_LT((dae.max - stl.max).cwiseAbs().maxCoeff(), 0.03) << dae.max.transpose();
}

TEST(MeshLoader, RobotMeshesAreLoadedOncePerFileAndScale) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RobotModel model = io::load_urdf(test::shared_robot("ur5/ur5.urdf")).model;
  const RobotMeshes meshes = io::load_collision_meshes(model);
  EXPECT_EQ(meshes.meshes.size(), 7U);
  ASSERT_EQ(meshes.index.size(), model.links().size());
  const std::size_t forearm = model.link_index("forearm_link");
  ASSERT_EQ(meshes.index[forearm].size(), 1U);
  EXPECT_THAT(meshes.meshes[meshes.index[forearm][0]].source, HasSubstr("forearm.stl"));
  io::MeshCache cache;
  const fs::path f = test::shared_robot("ur5/meshes/ur5/collision/base.stl");
  EXPECT_EQ(cache.load(f, Vector3::Ones(), "a"), cache.load(f, Vector3::Ones(), "b"));
  EXPECT_NE(cache.load(f, Vector3::Ones(), "a"), cache.load(f, Vector3::Constant(2.0), "c"));
  EXPECT_EQ(cache.meshes().size(), 2U);
}

TEST(MeshLoader, MissingUnreadableAndEmptyMeshesAreErrors) {
  const fs::path dir(::testing::TempDir());
  EXPECT_THAT(
      [&] { (void)io::load_mesh(dir / "nothing_here.stl", Vector3::Ones(), "r.urdf: link 'l'"); },
      ThrowsMessage<Error>(
          AllOf(HasSubstr("r.urdf: link 'l'"), HasSubstr("nothing_here.stl' does not exist"))));
  const fs::path garbage = dir / "garbage.stl";
  std::ofstream(garbage) << "this is not a mesh at all\n";
  EXPECT_THAT([&] { (void)io::load_mesh(garbage, Vector3::Ones(), "r.urdf: link 'l'"); },
              ThrowsMessage<Error>(AllOf(HasSubstr("r.urdf: link 'l'"),
                                         HasSubstr("garbage.stl' cannot be read as a mesh"))));
  const fs::path empty = dir / "empty.obj";
  std::ofstream(empty) << "v 0 0 0\nv 1 0 0\n";
  EXPECT_THAT([&] { (void)io::load_mesh(empty, Vector3::Ones(), "ctx"); },
              ThrowsMessage<Error>(HasSubstr("empty.obj'")));
  EXPECT_THAT([&] { (void)io::load_mesh(garbage, Vector3(1, -1, 1), "ctx"); },
              ThrowsMessage<Error>(HasSubstr("non-positive scale")));
}

TEST(MeshLoader, RobotMeshErrorNamesTheRobotFileAndLink) {
  const fs::path dir(::testing::TempDir());
  const fs::path garbage = dir / "bad_link.stl";
  std::ofstream(garbage) << "garbage\n";
  const std::string urdf = R"(<robot name="r"><link name="base"><collision><geometry>
    <mesh filename=")" + garbage.string() +
                           R"("/></geometry></collision></link></robot>)";
  const RobotModel model = io::parse_urdf(urdf, "robot.urdf", dir).model;
  EXPECT_THAT([&] { (void)io::load_collision_meshes(model); },
              ThrowsMessage<Error>(AllOf(HasSubstr("robot.urdf: link 'base' collision"),
                                         HasSubstr("bad_link.stl"))));
}

}  // namespace
}  // namespace reuleaux
