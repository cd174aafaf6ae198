// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/capability_map.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/sphere_sampling.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(CapabilityMap, ConeFitRecoversAKnownCone) {
  const SphereOffsets s = sphere_offsets({SamplingScheme::Fibonacci, 400, 1});
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector3 axis = Vector3(g(rng), g(rng), g(rng)).normalized();
    const double half = (20.0 + 5.0 * trial) * kPi / 180.0;
    std::vector<bool> reachable(s.approach.size());
    for (std::size_t k = 0; k < reachable.size(); ++k) {
      reachable[k] = std::acos(std::clamp(s.approach[k].dot(axis), -1.0, 1.0)) <= half;
    }
    const CapabilityShape shape = fit_capability(s.approach, reachable);
    ASSERT_EQ(shape.type, CapabilityType::Cone);
    // The point set is discrete: allow about one spacing (sqrt(4 pi / N) ~ 10 deg).
    EXPECT_LT(std::acos(std::clamp(shape.axis.dot(axis), -1.0, 1.0)), 3.0 * kPi / 180.0);
    EXPECT_NEAR(shape.half_angle_rad, half, 6.0 * kPi / 180.0);
    EXPECT_LE(shape.misclassified, 6U);
    EXPECT_EQ(shape.directions, 400U);
  }
}

TEST(CapabilityMap, MostlyReachableVoxelsAreSpheres) {
  const SphereOffsets s = sphere_offsets({SamplingScheme::Fibonacci, 100, 1});
  std::vector<bool> reachable(100, true);
  reachable[3] = false;
  const CapabilityShape shape = fit_capability(s.approach, reachable);
  EXPECT_EQ(shape.type, CapabilityType::Sphere);
  EXPECT_EQ(shape.misclassified, 1U);
  EXPECT_DOUBLE_EQ(shape.half_angle_rad, kPi);
}

TEST(CapabilityMap, RepeatedDirectionsCountOnce) {
  // Reuleaux50 samples the pole ten times: 41 distinct directions.
  const SphereOffsets s = sphere_offsets(SphereSampling{});
  std::vector<bool> reachable(50, false);
  reachable[0] = true;  // pole, first yaw only
  const CapabilityShape shape = fit_capability(s.approach, reachable);
  EXPECT_EQ(shape.directions, 41U);
  EXPECT_EQ(shape.reachable_directions, 1U);
  EXPECT_EQ(shape.type, CapabilityType::Cone);
  EXPECT_LT((shape.axis - Vector3(0, 0, -1)).norm(), 1e-9);
  EXPECT_EQ(shape.misclassified, 0U);
}

TEST(CapabilityMap, MapHasOneShapePerSphere) {
  const SphereOffsets s = sphere_offsets(SphereSampling{});
  ReachabilityMap map;
  map.resolution_m = 0.1;
  for (int v = 0; v < 3; ++v) {
    MapSphere sphere;
    sphere.centre = Vector3(0.1 * v, 0, 0);
    sphere.sampled = 50;
    sphere.first_pose = map.poses.size();
    for (std::uint32_t k = 0; k < 50; k += static_cast<std::uint32_t>(1 + v * 10)) {
      MapPose p;
      p.sphere = static_cast<std::uint32_t>(v);
      p.sample = k;
      map.poses.push_back(p);
      ++sphere.pose_count;
    }
    sphere.reachable = sphere.pose_count;
    map.spheres.push_back(sphere);
  }
  const CapabilityMap cap = make_capability_map(map, s);
  ASSERT_EQ(cap.shapes.size(), 3U);
  EXPECT_EQ(cap.shapes[0].type, CapabilityType::Sphere);  // every sample reachable
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(cap.shapes[v].centre, map.spheres[v].centre);
    EXPECT_DOUBLE_EQ(cap.shapes[v].reachability_index, map.spheres[v].reachability_index());
  }
  map.poses[0].sample = 77;
  EXPECT_THAT([&] { (void)make_capability_map(map, s); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("sample index 77")));
}

TEST(CapabilityMap, OriginalAlphaRoundTrips) {
  for (const double a : {2.0, 2.5, 5.0, 10.0}) {
    EXPECT_NEAR(original_cone_alpha(half_angle_from_alpha(a)), a, 1e-12);
  }
  EXPECT_EQ(original_cone_alpha(kPi / 2), 0.0);
}

}  // namespace
}  // namespace reuleaux
