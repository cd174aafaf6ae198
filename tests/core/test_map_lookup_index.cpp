// SPDX-License-Identifier: BSD-3-Clause
// The sphere index of MapLookup (sphere_at) and the class histogram; the pose estimates are in
// test_map_lookup.cpp.
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map_lookup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

MapSphere sphere(const Vector3& centre, std::uint32_t reachable, std::uint32_t sampled = 50) {
  MapSphere s;
  s.centre = centre;
  s.sampled = sampled;
  s.reachable = reachable;
  return s;
}

/// Spheres on a 0.1 m lattice, with a hole at (0.2, 0, 0) inside their bounding box.
ReachabilityMap three_spheres() {
  ReachabilityMap map;
  map.resolution_m = 0.1;
  map.spheres = {sphere(Vector3(0, 0, 0), 5), sphere(Vector3(0.1, 0, 0), 25),
                 sphere(Vector3(0.3, 0.2, -0.1), 45)};
  return map;
}

Pose at(const Vector3& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

TEST(MapLookup, EverySphereCentreFindsItsSphere) {
  const ReachabilityMap map = three_spheres();
  const MapLookup lookup(map);
  for (std::uint32_t s = 0; s < map.spheres.size(); ++s) {
    EXPECT_EQ(lookup.sphere_at(map.spheres[s].centre), std::optional<std::uint32_t>(s));
  }
}

TEST(MapLookup, CentresOfVoxelsWithoutSphereFindNothing) {
  const ReachabilityMap map = three_spheres();
  const MapLookup lookup(map);
  EXPECT_EQ(lookup.sphere_at(Vector3(0.2, 0, 0)), std::nullopt);
  EXPECT_EQ(lookup.sphere_at(Vector3(0.3, 0.2, 0)), std::nullopt);
}

TEST(MapLookup, PositionsOutsideTheGridFindNothing) {
  const ReachabilityMap map = three_spheres();
  const MapLookup lookup(map);
  EXPECT_EQ(lookup.sphere_at(Vector3(10, 10, 10)), std::nullopt);
  EXPECT_EQ(lookup.sphere_at(Vector3(-5, 0, 0)), std::nullopt);
  for (const Vector3& p : {Vector3(10, 10, 10), Vector3(-5, 0, 0), Vector3(0, 0, 3)}) {
    SCOPED_TRACE(p.transpose());
    const MapEstimate e = estimate_pose(map, lookup, nullptr, at(p));
    EXPECT_FALSE(e.sphere.has_value());
    EXPECT_FALSE(e.predicted_reachable);
    EXPECT_EQ(e.reachability_index, 0.0);
  }
}

TEST(MapLookup, EmptyMapFindsNothing) {
  ReachabilityMap map;
  map.resolution_m = 0.05;
  const MapLookup lookup(map);
  EXPECT_EQ(lookup.sphere_at(Vector3::Zero()), std::nullopt);
  const MapEstimate e = estimate_pose(map, lookup, nullptr, at(Vector3::Zero()));
  EXPECT_FALSE(e.sphere.has_value());
  EXPECT_FALSE(e.nearest_pose.has_value());
  EXPECT_FALSE(e.predicted_reachable);
  EXPECT_THAT(class_histogram(map), ElementsAre(0U, 0U, 0U, 0U, 0U));
}

TEST(MapLookup, ResolutionMustBePositive) {
  ReachabilityMap map = three_spheres();
  map.resolution_m = 0.0;
  EXPECT_THAT([&] { (void)MapLookup(map); },
              ThrowsMessage<Error>(HasSubstr("map resolution must be > 0, got 0")));
  map.resolution_m = -0.1;
  EXPECT_THAT([&] { (void)MapLookup(map); },
              ThrowsMessage<Error>(HasSubstr("map resolution must be > 0, got -0.1")));
}

TEST(MapLookup, HistogramCountsTheColourClasses) {
  ReachabilityMap map = three_spheres();                    // D = 10, 50, 90
  map.spheres.push_back(sphere(Vector3(0, 0.1, 0), 10));    // D = 20: the first yellow
  map.spheres.push_back(sphere(Vector3(0, 0.2, 0), 0, 0));  // nothing sampled: D = 0
  EXPECT_THAT(class_histogram(map), ElementsAre(2U, 1U, 1U, 0U, 1U));
}

}  // namespace
}  // namespace reuleaux
