// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/core/sphere_sampling.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace reuleaux {
namespace {

struct Synthetic {
  ReachabilityMap map;
  SphereOffsets offsets;
  VoxelGrid grid{Vector3::Zero(), 1.0, {1, 1, 1}};
  /// reachable[v][k]: sample k of voxel v was found reachable (stored).
  std::vector<std::vector<bool>> reachable;
};

/// Whether sample k of voxel v is stored: a fixed pseudo-random pattern, no voxel full or
/// empty, except voxel 4 which has no reachable sample (so no sphere).
bool pattern(std::size_t v, std::size_t k) {
  if (v == 4) {
    return false;
  }
  const std::uint64_t h = (v * 2654435761U + k * 40503U) % 7U;
  return h < 3U;
}

/// A hand-made map: the 4 x 3 x 3 voxels of a grid of resolution 0.1 m, each sample of each
/// voxel stored at its exact pose when `pattern` says so, as a build would store it.
Synthetic synthetic(const SphereSampling& sampling) {
  Synthetic s;
  s.grid = VoxelGrid(Vector3(-0.2, -0.15, -0.15), 0.1, {4, 3, 3});
  s.offsets = sphere_offsets(sampling);
  s.map.kind = MapKind::Reachability;
  s.map.resolution_m = s.grid.resolution();
  s.map.metadata.sampling = to_string(sampling);
  const std::size_t n = s.offsets.direction.size();
  s.reachable.assign(s.grid.size(), std::vector<bool>(n, false));
  for (std::size_t v = 0; v < s.grid.size(); ++v) {
    const Vector3 c = s.grid.centre(s.grid.unlinear(v));
    MapSphere sphere;
    sphere.centre = c;
    sphere.sampled = static_cast<std::uint32_t>(n);
    sphere.first_pose = s.map.poses.size();
    // Stored in reverse sample order: the lookup must not rely on the order within a sphere.
    for (std::size_t kk = n; kk-- > 0;) {
      if (!pattern(v, kk)) {
        continue;
      }
      s.reachable[v][kk] = true;
      const Pose T = sample_pose(s.offsets, kk, c, s.map.resolution_m);
      MapPose p;
      p.sphere = static_cast<std::uint32_t>(s.map.spheres.size());
      p.sample = static_cast<std::uint32_t>(kk);
      p.position = T.translation();
      p.orientation = s.offsets.orientation[kk];
      p.solution_count = 1;
      s.map.poses.push_back(p);
      ++sphere.pose_count;
    }
    sphere.reachable = sphere.pose_count;
    if (sphere.pose_count > 0) {
      s.map.spheres.push_back(sphere);
    }
  }
  return s;
}

std::vector<SphereSampling> schemes() {
  return {parse_sampling("reuleaux50"), parse_sampling("fibonacci:12"),
          parse_sampling("fibonacci:20,rotations=4")};
}

// Every sample of every voxel, queried at exactly its pose, gets that sample's recorded answer:
// reachable and in its own sphere when stored, unreachable when not.
TEST(MapLookup, ExactSamplePosesGetTheirOwnAnswer) {
  for (const SphereSampling& sampling : schemes()) {
    SCOPED_TRACE(to_string(sampling));
    const Synthetic s = synthetic(sampling);
    const MapLookup lookup(s.map);
    std::size_t stored = 0;
    for (std::size_t v = 0; v < s.grid.size(); ++v) {
      const Vector3 c = s.grid.centre(s.grid.unlinear(v));
      for (std::size_t k = 0; k < s.offsets.direction.size(); ++k) {
        const Pose T = sample_pose(s.offsets, k, c, s.map.resolution_m);
        const MapEstimate e = estimate_pose(s.map, lookup, &s.offsets, T);
        ASSERT_EQ(e.predicted_reachable, s.reachable[v][k]) << "voxel " << v << " sample " << k;
        ASSERT_TRUE(e.nearest_sample);
        EXPECT_EQ(*e.nearest_sample, k);
        EXPECT_LT((e.centre - c).norm(), 1e-12);
        EXPECT_LT(e.nearest_distance_m, 1e-6);
        if (s.reachable[v][k]) {
          ++stored;
          ASSERT_TRUE(e.sphere);
          EXPECT_LT((s.map.spheres[*e.sphere].centre - c).norm(), 1e-12);
          ASSERT_TRUE(e.nearest_pose);
          EXPECT_EQ(s.map.poses[*e.nearest_pose].sample, k);
          EXPECT_EQ(s.map.poses[*e.nearest_pose].sphere, *e.sphere);
        }
      }
    }
    EXPECT_EQ(stored, s.map.poses.size());
  }
}

// The stored poses lie one radius from their centres, mostly in another voxel: a lookup of the
// voxel that contains the position answers for the wrong sphere. Here more than half of them.
TEST(MapLookup, StoredPosesMostlyLieOutsideTheirOwnVoxel) {
  for (const SphereSampling& sampling : schemes()) {
    SCOPED_TRACE(to_string(sampling));
    const Synthetic s = synthetic(sampling);
    const MapLookup lookup(s.map);
    std::size_t elsewhere = 0;
    for (const MapPose& p : s.map.poses) {
      const auto at = lookup.sphere_at(p.position);
      elsewhere += at && *at == p.sphere ? 0U : 1U;
    }
    EXPECT_GT(2 * elsewhere, s.map.poses.size());
  }
}

// A pose slightly off a stored sample (a few millimetres, a few degrees) still gets it: the
// nearest sample in the combined distance is the one it was moved from.
TEST(MapLookup, SmallPerturbationsKeepTheNearestSample) {
  const Synthetic s = synthetic(parse_sampling("reuleaux50"));
  const MapLookup lookup(s.map);
  for (std::size_t i = 0; i < s.map.poses.size(); i += 3) {
    const MapPose& p = s.map.poses[i];
    Pose T = p.pose();
    T.translation() += Vector3(0.004, -0.003, 0.002);
    T.linear() = T.linear() * Eigen::AngleAxisd(0.05, Vector3(1, 2, 3).normalized());
    const MapEstimate e = estimate_pose(s.map, lookup, &s.offsets, T);
    ASSERT_TRUE(e.nearest_sample);
    EXPECT_EQ(*e.nearest_sample, p.sample);
    EXPECT_EQ(e.sphere, p.sphere);
    EXPECT_TRUE(e.predicted_reachable);
    EXPECT_NEAR(e.nearest_angle_rad, 0.05, 1e-9);
    EXPECT_NEAR(e.nearest_distance_m,
                pose_distance(T.translation(), Eigen::Quaterniond(T.linear()), p.position,
                              p.orientation, s.map.resolution_m),
                1e-9);
  }
}

// The nearest sample found is the nearest of all samples of all voxels (brute force over the
// grid and two rings of voxels around it), for random poses in and around the grid.
TEST(MapLookup, NearestSampleMatchesBruteForce) {
  const SphereSampling sampling = parse_sampling("fibonacci:20,rotations=4");
  const Synthetic s = synthetic(sampling);
  const MapLookup lookup(s.map);
  const double r = s.map.resolution_m;
  std::uint64_t state = 12345;
  auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11U) * 0x1.0p-53;
  };
  for (int trial = 0; trial < 200; ++trial) {
    Pose T = Pose::Identity();
    T.translation() =
        Vector3(-0.25 + 0.5 * uniform(), -0.2 + 0.4 * uniform(), -0.2 + 0.4 * uniform());
    Eigen::Quaterniond q(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
    q.normalize();
    T.linear() = q.toRotationMatrix();
    double best = 1e9;
    // Every centre within one radius of the sampled positions' box.
    for (int i = -2; i <= 5; ++i) {
      for (int j = -2; j <= 4; ++j) {
        for (int k = -2; k <= 4; ++k) {
          const Vector3 c = s.grid.centre({i, j, k});
          for (std::size_t n = 0; n < s.offsets.direction.size(); ++n) {
            const Pose S = sample_pose(s.offsets, n, c, r);
            best = std::min(best, pose_distance(T.translation(), q, S.translation(),
                                                s.offsets.orientation[n], r));
          }
        }
      }
    }
    const MapEstimate e = estimate_pose(s.map, lookup, &s.offsets, T);
    EXPECT_NEAR(e.nearest_distance_m, best, 1e-9) << "trial " << trial;
  }
}

// Without the sampling (a file whose scheme is unknown) a stored pose is still found by the
// search over the stored poses around the position.
TEST(MapLookup, UnknownSamplingFallsBackToTheNearestStoredPose) {
  Synthetic s = synthetic(parse_sampling("reuleaux50"));
  s.map.metadata.sampling.clear();
  const MapLookup lookup(s.map);
  for (std::size_t i = 0; i < s.map.poses.size(); i += 5) {
    const MapPose& p = s.map.poses[i];
    const MapEstimate e = estimate_pose(s.map, lookup, nullptr, p.pose());
    ASSERT_TRUE(e.nearest_pose);
    EXPECT_EQ(*e.nearest_pose, i);
    EXPECT_EQ(e.sphere, p.sphere);
    EXPECT_TRUE(e.predicted_reachable);
  }
  Pose far = Pose::Identity();
  far.translation() = Vector3(3, 0, 0);
  EXPECT_FALSE(estimate_pose(s.map, lookup, nullptr, far).predicted_reachable);
  EXPECT_FALSE(estimate_pose(s.map, lookup, &s.offsets, far).predicted_reachable);
}

}  // namespace
}  // namespace reuleaux
