// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace reuleaux {
namespace {

/// A forward map of random poses around random lattice centres, with joint solutions.
ReachabilityMap random_map(std::mt19937_64& rng, double res, std::size_t spheres) {
  ReachabilityMap map;
  map.resolution_m = res;
  std::uniform_int_distribution<int> k(-8, 8);
  std::uniform_int_distribution<std::uint32_t> count(1, 6);
  std::normal_distribution<double> g;
  map.joint_solutions.resize(2, 0);
  for (std::size_t s = 0; s < spheres; ++s) {
    MapSphere sphere;
    sphere.centre = res * Vector3(k(rng), k(rng), k(rng));
    sphere.sampled = 50;
    sphere.first_pose = map.poses.size();
    sphere.pose_count = sphere.reachable = count(rng);
    for (std::uint32_t p = 0; p < sphere.pose_count; ++p) {
      MapPose pose;
      pose.sphere = static_cast<std::uint32_t>(s);
      pose.sample = p;
      pose.position = sphere.centre + res * Vector3(g(rng), g(rng), g(rng)).normalized();
      pose.orientation = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
      pose.solution_count = static_cast<std::uint16_t>(p + 1);
      pose.manipulability = static_cast<float>(p);
      map.poses.push_back(pose);
      map.joint_solutions.conservativeResize(2, map.joint_solutions.cols() + 1);
      map.joint_solutions.col(map.joint_solutions.cols() - 1) = Eigen::Vector2d(g(rng), g(rng));
    }
    map.spheres.push_back(sphere);
  }
  return map;
}

TEST(InverseReachability, EveryPoseIsTheInverseOfAForwardPose) {
  std::mt19937_64 rng(5);
  const ReachabilityMap forward = random_map(rng, 0.05, 40);
  const ReachabilityMap inverse = invert_map(forward);
  EXPECT_EQ(inverse.kind, MapKind::InverseReachability);
  ASSERT_EQ(inverse.poses.size(), forward.poses.size());
  ASSERT_EQ(inverse.joint_solutions.cols(), forward.joint_solutions.cols());
  // Match each inverted pose to its source by its (unique) joint solution.
  for (std::size_t i = 0; i < inverse.poses.size(); ++i) {
    const auto q = inverse.joint_solutions.col(static_cast<Eigen::Index>(i));
    std::size_t src = forward.poses.size();
    for (std::size_t j = 0; j < forward.poses.size(); ++j) {
      if (forward.joint_solutions.col(static_cast<Eigen::Index>(j)) == q) {
        src = j;
      }
    }
    ASSERT_LT(src, forward.poses.size());
    const Pose product = inverse.poses[i].pose() * forward.poses[src].pose();
    EXPECT_TRUE(test::pose_near(product, Pose::Identity(), 1e-12, 1e-12));
    EXPECT_EQ(inverse.poses[i].solution_count, forward.poses[src].solution_count);
    EXPECT_EQ(inverse.poses[i].manipulability, forward.poses[src].manipulability);
  }
}

TEST(InverseReachability, SpheresBinThePosesTheyHold) {
  std::mt19937_64 rng(6);
  const ReachabilityMap forward = random_map(rng, 0.05, 60);
  const ReachabilityMap inverse = invert_map(forward);
  std::size_t total = 0;
  for (std::size_t s = 0; s < inverse.spheres.size(); ++s) {
    const MapSphere& sphere = inverse.spheres[s];
    EXPECT_EQ(sphere.sampled, 50U);
    EXPECT_EQ(sphere.reachable, sphere.pose_count);
    EXPECT_EQ(sphere.first_pose, total);
    // The centre is a multiple of the resolution and the poses lie in its voxel.
    const Vector3 k = sphere.centre / 0.05;
    EXPECT_LT((k - k.array().round().matrix()).norm(), 1e-9);
    for (std::uint64_t p = sphere.first_pose; p < sphere.first_pose + sphere.pose_count; ++p) {
      EXPECT_EQ(inverse.poses[p].sphere, s);
      const Vector3 d = (inverse.poses[p].position - sphere.centre).cwiseAbs();
      EXPECT_LE(d.maxCoeff(), 0.025 + 1e-9);
    }
    total += sphere.pose_count;
  }
  EXPECT_EQ(total, forward.poses.size());
  // Distinct spheres have distinct centres.
  for (std::size_t a = 1; a < inverse.spheres.size(); ++a) {
    EXPECT_GT((inverse.spheres[a].centre - inverse.spheres[a - 1].centre).norm(), 0.01);
  }
}

TEST(InverseReachability, InvertingTwiceGivesBackThePoses) {
  std::mt19937_64 rng(8);
  const ReachabilityMap forward = random_map(rng, 0.08, 30);
  const ReachabilityMap twice = invert_map(invert_map(forward));
  EXPECT_EQ(twice.kind, MapKind::Reachability);
  ASSERT_EQ(twice.poses.size(), forward.poses.size());
  for (std::size_t i = 0; i < twice.poses.size(); ++i) {
    const auto q = twice.joint_solutions.col(static_cast<Eigen::Index>(i));
    bool found = false;
    for (std::size_t j = 0; j < forward.poses.size() && !found; ++j) {
      if (forward.joint_solutions.col(static_cast<Eigen::Index>(j)) == q) {
        EXPECT_TRUE(test::pose_near(twice.poses[i].pose(), forward.poses[j].pose(), 1e-12, 1e-12));
        found = true;
      }
    }
    EXPECT_TRUE(found);
  }
}

TEST(InverseReachability, BadResolutionIsNamed) {
  ReachabilityMap map;
  EXPECT_THAT(
      [&] { (void)invert_map(map); },
      ::testing::ThrowsMessage<Error>(::testing::HasSubstr("cannot invert a map of resolution")));
}

}  // namespace
}  // namespace reuleaux
