// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map_build.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using ::testing::UnorderedElementsAreArray;

/// Every point (a, b, c) with coordinates from `values`.
std::vector<Vector3> cube_of(const std::vector<double>& values) {
  std::vector<Vector3> out;
  for (double x : values) {
    for (double y : values) {
      for (double z : values) {
        out.emplace_back(x, y, z);
      }
    }
  }
  return out;
}

/// Matches a point within 1e-12 m.
auto near_point(const Vector3& p) {
  return ::testing::Truly([p](const Vector3& q) { return (q - p).norm() < 1e-12; });
}

auto points_are(const std::vector<Vector3>& expected) {
  std::vector<decltype(near_point(Vector3::Zero()))> matchers;
  for (const Vector3& p : expected) {
    matchers.push_back(near_point(p));
  }
  return UnorderedElementsAreArray(matchers);
}

PlanOptions tiny(double resolution, double radius) {
  PlanOptions o;
  o.resolution_m = resolution;
  o.radius_m = radius;
  return o;
}

TEST(MapBuildPlan, CentredCubeOfThreeVoxelsPerAxis) {
  PlanOptions o = tiny(0.5, 0.5);
  o.chunk_voxels = 10;
  const BuildPlan plan = make_build_plan(o, 1.0, 6);
  // Centres at integer multiples of 0.5 within 0.5 of the origin: {-0.5, 0, 0.5}^3.
  EXPECT_THAT(plan.centres, points_are(cube_of({-0.5, 0.0, 0.5})));
  EXPECT_EQ(plan.region, "cube:half_width=0.5,lattice=centred");
  EXPECT_DOUBLE_EQ(plan.sphere_radius_m, 0.5);
  EXPECT_EQ(plan.offsets.direction.size(), 50U);
  EXPECT_EQ(plan.excluded, 0U);
  ASSERT_EQ(plan.chunk_count(), 3U);  // 27 voxels by 10
  EXPECT_EQ(plan.chunk_begin(2), 20U);
  EXPECT_EQ(plan.chunk_end(1), 20U);
  EXPECT_EQ(plan.chunk_end(2), 27U);
  EXPECT_GT(plan.estimated_bytes, 0U);
}

TEST(MapBuildPlan, BallKeepsCentresWithinTheRadius) {
  PlanOptions o = tiny(0.5, 0.5);
  o.shape = RegionShape::Ball;
  const BuildPlan plan = make_build_plan(o, 1.0, 6);
  // The origin and its six face neighbours; the edge and corner voxels are 0.71 m and 0.87 m out.
  EXPECT_THAT(plan.centres, points_are({Vector3::Zero(), Vector3(0.5, 0, 0), Vector3(-0.5, 0, 0),
                                        Vector3(0, 0.5, 0), Vector3(0, -0.5, 0), Vector3(0, 0, 0.5),
                                        Vector3(0, 0, -0.5)}));
  EXPECT_EQ(plan.region, "ball:radius=0.5,lattice=centred");
}

TEST(MapBuildPlan, ReuleauxLatticeStartsAtMinusTheRadius) {
  PlanOptions o = tiny(0.5, 0.6);
  o.reuleaux_lattice = true;
  const BuildPlan plan = make_build_plan(o, 1.0, 6);
  // -0.6 + k 0.5 up to 0.6: -0.6, -0.1, 0.4.
  EXPECT_THAT(plan.centres, points_are(cube_of({-0.6, -0.1, 0.4})));
  EXPECT_EQ(plan.region, "cube:half_width=0.6,lattice=reuleaux");
  // The centred lattice of the same radius keeps a voxel on the origin.
  o.reuleaux_lattice = false;
  EXPECT_THAT(make_build_plan(o, 1.0, 6).centres, points_are(cube_of({-0.5, 0.0, 0.5})));
}

TEST(MapBuildPlan, ZeroRadiusTakesTheReachPlusOneVoxel) {
  const BuildPlan plan = make_build_plan(tiny(0.5, 0.0), 0.3, 6);
  // radius 0.3 + 0.5 = 0.8: multiples of 0.5 up to 0.8 are -0.5, 0, 0.5.
  EXPECT_EQ(plan.region, "cube:half_width=0.8,lattice=centred");
  EXPECT_THAT(plan.centres, points_are(cube_of({-0.5, 0.0, 0.5})));
}

TEST(MapBuildPlan, ExcludedVoxelsAreCountedAndLeftOut) {
  PlanOptions o = tiny(0.5, 0.5);
  o.exclude_voxel = [](const Vector3& c) { return c.x() > 0.25; };
  const BuildPlan plan = make_build_plan(o, 1.0, 6);
  EXPECT_EQ(plan.excluded, 9U);
  EXPECT_THAT(plan.centres, points_are([] {
                auto all = cube_of({-0.5, 0.0, 0.5});
                all.erase(std::remove_if(all.begin(), all.end(),
                                         [](const Vector3& c) { return c.x() > 0.25; }),
                          all.end());
                return all;
              }()));
}

TEST(MapBuildPlan, InvalidOptionsAreNamed) {
  EXPECT_THAT([] { (void)make_build_plan(tiny(0.0, 1.0), 1.0, 6); },
              ThrowsMessage<Error>(HasSubstr("voxel resolution must be > 0, got 0")));
  EXPECT_THAT([] { (void)make_build_plan(tiny(-0.05, 1.0), 1.0, 6); },
              ThrowsMessage<Error>(HasSubstr("voxel resolution must be > 0, got -0.05")));
  EXPECT_THAT([] { (void)make_build_plan(tiny(0.1, -1.0), 1.0, 6); },
              ThrowsMessage<Error>(HasSubstr("workspace radius must be >= 0 (0: from the robot's "
                                             "reach), got -1")));
  PlanOptions no_chunk = tiny(0.1, 1.0);
  no_chunk.chunk_voxels = 0;
  EXPECT_THAT([&] { (void)make_build_plan(no_chunk, 1.0, 6); },
              ThrowsMessage<Error>(HasSubstr("chunk size must be >= 1 voxel, got 0")));
  PlanOptions fibonacci = tiny(0.1, 1.0);
  fibonacci.sampling = {SamplingScheme::Fibonacci, 0, 1};
  EXPECT_THROW((void)make_build_plan(fibonacci, 1.0, 6), Error);
}

TEST(MapBuildPlan, RefusesPlansAboveTheMemoryLimit) {
  PlanOptions o = tiny(0.5, 0.5);
  o.max_memory_bytes = 1000;
  EXPECT_THAT([&] { (void)make_build_plan(o, 1.0, 6); },
              ThrowsMessage<Error>(HasSubstr("resolution 0.5 m over a workspace of radius 0.5 m "
                                             "gives 27 voxels and 1350 poses, estimated to need")));
}

TEST(MapBuildMemory, GrowsLinearlyWithSamplesAndDof) {
  const auto bytes = [](std::size_t samples, std::size_t dof) {
    return estimate_build_memory(1000.0, 1000.0, 0.1, samples, 0.5, dof);
  };
  const double per_sample = bytes(2, 6) - bytes(1, 6);
  EXPECT_GT(per_sample, 0.0);
  EXPECT_NEAR(bytes(3, 6) - bytes(2, 6), per_sample, 1e-9 * per_sample);
  const double per_two_joints = bytes(1, 8) - bytes(1, 6);
  EXPECT_GT(per_two_joints, 0.0);
  EXPECT_NEAR(bytes(1, 10) - bytes(1, 8), per_two_joints, 1e-9 * per_two_joints);
}

TEST(MapBuildMemory, OnlyVoxelsWithinReachHoldPoses) {
  // With a reach of 0.05 m at 0.1 m voxels, a larger region adds voxels but no poses.
  const auto per_sample = [](double region_voxels) {
    return estimate_build_memory(1.0e6, region_voxels, 0.1, 51, 0.05, 6) -
           estimate_build_memory(1.0e6, region_voxels, 0.1, 50, 0.05, 6);
  };
  EXPECT_GT(per_sample(1.0e5), 0.0);
  EXPECT_NEAR(per_sample(1.0e6), per_sample(1.0e5), 1e-6 * per_sample(1.0e5));
  EXPECT_LT(estimate_build_memory(1.0e6, 1.0e5, 0.1, 50, 0.05, 6),
            estimate_build_memory(1.0e6, 1.0e6, 0.1, 50, 0.05, 6));
}

/// A two-voxel plan (one voxel per chunk) whose first voxel reached samples 3 and 5.
struct TwoVoxels {
  BuildPlan plan;
  BuildState state;
  TwoVoxels() : plan(make_plan()), state(make_build_state(plan)) {
    ChunkResult& c0 = state.chunks[0];
    c0.reachable = {2};
    c0.poses = {{0, 3, 2, 0.5F}, {0, 5, 1, 0.25F}};
    c0.joints = {0.1, 0.2, 0.3, 0.4};  // dof 2: best solution of each pose
    c0.all_joints = {0.1, 0.2, -0.1, -0.2, 0.3, 0.4};
    state.chunks[1].reachable = {0};
    state.done = {1, 1};
  }
  static BuildPlan make_plan() {
    PlanOptions o = tiny(0.5, 0.5);
    o.chunk_voxels = 1;
    // Keep two voxels: the origin and (0.5, 0, 0).
    o.exclude_voxel = [](const Vector3& c) {
      return !(c.isApprox(Vector3(0.5, 0, 0)) || c.norm() < 1e-12);
    };
    return make_build_plan(o, 1.0, 2);
  }
};

TEST(MapAssembly, OneSpherePerReachedVoxelWithItsPosesAndSolutions) {
  const TwoVoxels b;
  ASSERT_EQ(b.plan.centres.size(), 2U);
  MapMetadata metadata;
  metadata.robot_name = "r";
  const ReachabilityMap map = assemble_map(b.plan, b.state, 2, metadata);
  EXPECT_EQ(map.kind, MapKind::Reachability);
  EXPECT_DOUBLE_EQ(map.resolution_m, 0.5);
  ASSERT_EQ(map.spheres.size(), 1U);
  const MapSphere& s = map.spheres[0];
  EXPECT_TRUE(s.centre.isApprox(b.plan.centres[0]));
  EXPECT_EQ(s.sampled, 50U);
  EXPECT_EQ(s.reachable, 2U);
  EXPECT_EQ(s.first_pose, 0U);
  EXPECT_EQ(s.pose_count, 2U);
  ASSERT_EQ(map.poses.size(), 2U);
  for (std::size_t p = 0; p < 2; ++p) {
    const std::uint32_t k = p == 0 ? 3 : 5;
    EXPECT_EQ(map.poses[p].sample, k);
    EXPECT_EQ(map.poses[p].sphere, 0U);
    EXPECT_TRUE(
        map.poses[p].position.isApprox(s.centre + 0.5 * b.plan.offsets.direction[k], 1e-15));
    EXPECT_TRUE(map.poses[p].orientation.isApprox(b.plan.offsets.orientation[k]));
  }
  EXPECT_EQ(map.poses[0].solution_count, 2U);
  EXPECT_FLOAT_EQ(map.poses[1].manipulability, 0.25F);
  ASSERT_EQ(map.joint_solutions.rows(), 2);
  ASSERT_EQ(map.joint_solutions.cols(), 2);
  EXPECT_DOUBLE_EQ(map.joint_solutions(0, 1), 0.3);
  EXPECT_DOUBLE_EQ(map.joint_solutions(1, 1), 0.4);
  ASSERT_EQ(map.all_solutions.cols(), 3);
  EXPECT_DOUBLE_EQ(map.all_solutions(1, 1), -0.2);
  EXPECT_EQ(map.all_solution_first, (std::vector<std::uint64_t>{0, 2, 3}));
  EXPECT_EQ(map.metadata.robot_name, "r");
  EXPECT_EQ(map.metadata.sampling, "reuleaux50");
  EXPECT_EQ(map.metadata.region, b.plan.region);
  EXPECT_EQ(map.metadata.voxels_sampled, 2U);
}

TEST(MapAssembly, IncompleteOrMismatchedStatesAreRefused) {
  TwoVoxels b;
  b.state.done[1] = 0;
  EXPECT_THAT([&] { (void)assemble_map(b.plan, b.state, 2, {}); },
              ThrowsMessage<Error>(HasSubstr("build is incomplete: 1 of 2 chunks done")));
  b.state.done[1] = 1;
  BuildState short_state = b.state;
  short_state.chunks.pop_back();
  EXPECT_THAT([&] { (void)assemble_map(b.plan, short_state, 2, {}); },
              ThrowsMessage<Error>(HasSubstr("build state has 1 chunks but the plan has 2")));
  BuildState wrong_voxel = b.state;
  wrong_voxel.chunks[0].poses[1].voxel = 1;
  EXPECT_THAT([&] { (void)assemble_map(b.plan, wrong_voxel, 2, {}); },
              ThrowsMessage<Error>(HasSubstr("build state chunk 0 does not match the plan")));
  BuildState wrong_joints = b.state;
  wrong_joints.chunks[0].joints.pop_back();
  EXPECT_THAT([&] { (void)assemble_map(b.plan, wrong_joints, 2, {}); },
              ThrowsMessage<Error>(HasSubstr("build state chunk 0 does not match the plan")));
  EXPECT_EQ(make_build_state(b.plan).done_count(), 0U);
  EXPECT_TRUE(b.state.complete());
}

}  // namespace
}  // namespace reuleaux
