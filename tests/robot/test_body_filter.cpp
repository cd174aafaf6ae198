// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/body_filter.hpp"

#include "support/collision_support.hpp"
#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>

namespace reuleaux {
namespace {

TEST(RobotBodyFilter, VoxelInsideFetchBaseIsFilteredFreeVoxelKept) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const auto r = test::load_collision_robot("fetch", "torso_lift_link", "gripper_link");
  const RobotBodyFilter filter(r->model, r->collision, r->chain);
  const std::size_t base = r->model.link_index("base_link");
  const auto& links = filter.links();
  EXPECT_NE(std::find(links.begin(), links.end(), base), links.end());
  // The arm's links and its own base (torso_lift_link) are not filtered.
  for (const char* name : {"torso_lift_link", "shoulder_pan_link", "gripper_link"}) {
    EXPECT_EQ(std::find(links.begin(), links.end(), r->model.link_index(name)), links.end())
        << name;
  }
  // The middle of the base's mesh, 0.2 m above the floor, in the chain's (torso) frame.
  const Geometry& g = r->model.links()[base].collision.front();
  const TriangleMesh mesh = io::load_mesh(g.mesh_path, g.mesh_scale, "fetch base");
  const MeshBounds b = bounds(mesh);
  const Pose T_torso_base = r->chain.link_anchors()[base].T_anchor_link;
  const Vector3 inside = T_torso_base * (g.T_link_geometry * (0.5 * (b.min + b.max)));
  EXPECT_TRUE(filter.contains(inside));
  // 1.5 m in front of the robot at shoulder height: free space.
  const Vector3 free_space = T_torso_base * Vector3(1.5, 0.0, 1.0);
  EXPECT_FALSE(filter.contains(free_space));
  const auto flags = filter.contains(std::vector<Vector3>{inside, free_space});
  EXPECT_EQ(flags, (std::vector<std::uint8_t>{1, 0}));
  // With the chain base included, a point inside the torso link is filtered too.
  const RobotBodyFilter with_torso(r->model, r->collision, r->chain, {.include_chain_base = true});
  EXPECT_GT(with_torso.links().size(), filter.links().size());
  // The links are known from the description alone, before any mesh is loaded.
  EXPECT_EQ(body_filter_links(r->model, r->chain), filter.links());
  EXPECT_EQ(body_filter_links(r->model, r->chain, {.include_chain_base = true}),
            with_torso.links());
}

/// A cube of edge 1 m centred on the origin, as a Wavefront OBJ.
std::filesystem::path write_cube_obj(const std::filesystem::path& dir) {
  const auto path = dir / "filter_cube.obj";
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i) {
    f << "v " << ((i & 1) ? 0.5 : -0.5) << ' ' << ((i & 2) ? 0.5 : -0.5) << ' '
      << ((i & 4) ? 0.5 : -0.5) << '\n';
  }
  // Faces as quads (1-based), wound outwards.
  f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return path;
}

TEST(RobotBodyFilter, PrimitivesAndMeshesMatchClosedForm) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  const auto cube = write_cube_obj(dir);
  // base_link: a box 0.4 x 0.4 x 0.2 on the floor and a cube mesh scaled to 0.2 m beside it;
  // torso (held by a prismatic joint) carries the arm, whose first link is a cylinder.
  const std::string urdf = R"(<robot name="boxy">
  <link name="base_link">
    <collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.4 0.2"/></geometry></collision>
    <collision><origin xyz="0.5 0 0.1" rpy="0 0 0.5"/>
      <geometry><mesh filename=")" +
                           cube.string() +
                           R"(" scale="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="torso"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="link1">
    <collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="lift" type="prismatic"><parent link="base_link"/><child link="torso"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j1" type="revolute"><parent link="torso"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";
  const RobotModel model = io::parse_urdf(urdf, "boxy.urdf", dir).model;
  const KinematicChain chain(model, {"torso", "link1", Pose::Identity(), {}});
  const CollisionModel collision(model, io::load_collision_meshes(model));
  const RobotBodyFilter filter(model, collision, chain);
  ASSERT_EQ(filter.links(), (std::vector<std::size_t>{model.link_index("base_link")}));
  const Pose T_mesh(Eigen::Translation3d(0.5, 0, 0.1) * Eigen::AngleAxisd(0.5, Vector3::UnitZ()));
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside_count = 0;
  for (int k = 0; k < test::scaled(4000); ++k) {
    // Points in the base frame, drawn around the base; the chain base (torso) is 0.3 m up.
    const Vector3 p_base(0.4 * u(rng) + 0.2, 0.3 * u(rng), 0.15 + 0.15 * u(rng));
    const Vector3 in_box = (p_base - Vector3(0, 0, 0.1)).cwiseAbs() - Vector3(0.2, 0.2, 0.1);
    const Vector3 in_cube = (T_mesh.inverse() * p_base).cwiseAbs() - Vector3::Constant(0.1);
    const double margin = std::min(in_box.cwiseAbs().minCoeff(), in_cube.cwiseAbs().minCoeff());
    if (margin < 1e-6) {
      continue;
    }
    const bool expected = in_box.maxCoeff() < 0.0 || in_cube.maxCoeff() < 0.0;
    const Vector3 p_torso = p_base - Vector3(0, 0, 0.3);
    EXPECT_EQ(filter.contains(p_torso), expected) << p_base.transpose();
    inside_count += expected ? 1 : 0;
  }
  EXPECT_GT(inside_count, 100);
}

}  // namespace
}  // namespace reuleaux
