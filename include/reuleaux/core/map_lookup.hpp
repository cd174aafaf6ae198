// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// What a reachability map says about an arbitrary tool pose.
///
/// The estimate for a pose T (position p, orientation R) is read off the sphere whose voxel holds
/// p (voxels are cubes of the map's resolution centred on the sphere centres): its index D, and
/// the sampled pose of that sphere whose orientation is closest to R (smallest rotation angle).
/// The map predicts T reachable when that nearest sample was found reachable. A position in no
/// sphere's voxel is predicted unreachable.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/sphere_sampling.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace reuleaux {

/// O(1) lookup of the sphere whose voxel holds a point. Keeps a reference to the map.
class MapLookup {
 public:
  /// Throws reuleaux::Error when the map's resolution is not > 0.
  explicit MapLookup(const ReachabilityMap& map);

  /// Index of the sphere whose voxel holds p, if any.
  [[nodiscard]] std::optional<std::uint32_t> sphere_at(const Vector3& p) const;

 private:
  const ReachabilityMap* map_;
  std::optional<VoxelGrid> grid_;
  std::unordered_map<std::size_t, std::uint32_t> sphere_of_voxel_;
};

struct MapEstimate {
  std::optional<std::uint32_t> sphere;  ///< the sphere whose voxel holds the position
  double reachability_index = 0.0;      ///< its D (0 without a sphere)
  /// The nearest sampled orientation (index into the sampling's offsets) and its angle (rad).
  std::optional<std::uint32_t> nearest_sample;
  double nearest_angle_rad = 0.0;
  /// The nearest reachable pose stored in the sphere (index into map.poses) and its angle.
  std::optional<std::uint64_t> nearest_pose;
  double nearest_pose_angle_rad = 0.0;
  bool predicted_reachable = false;
};

/// The map's estimate for `T` (see the file comment). `offsets` are the map's sampling offsets;
/// without them (unknown sampling) the prediction is "reachable" when the nearest stored pose is
/// within `max_angle_rad` of T's orientation.
[[nodiscard]] MapEstimate estimate_pose(const ReachabilityMap& map, const MapLookup& lookup,
                                        const SphereOffsets* offsets, const Pose& T,
                                        double max_angle_rad = 0.4);

/// Counts of the spheres of each colour class (Red, Yellow, Green, SkyBlue, Blue).
[[nodiscard]] std::vector<std::size_t> class_histogram(const ReachabilityMap& map);

}  // namespace reuleaux
