// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// What a reachability map says about an arbitrary tool pose.
///
/// A forward map samples, for every voxel centre c of its lattice and every sample k of its
/// scheme, the pose (c + r d_k, R_k) (see sphere_sampling.hpp; r = the map's resolution). Such
/// a pose lies one sphere radius from its own centre, along its approach axis, usually inside a
/// neighbouring voxel, so the voxel that contains a query position is not the one whose samples
/// describe it. The estimate for a tool pose T (position p, orientation R) is the answer of the
/// nearest sample of the whole map:
///
///   distance(T, sample (c, k))^2 = |p - (c + r d_k)|^2 + (r * angle(R, R_k))^2,
///
/// i.e. positions in metres and orientations as the arc (m) that the rotation angle sweeps on the
/// sphere of radius r (a rotation by angle a about the centre moves a sample by r a). For each
/// sample k the nearest centre is the lattice point nearest to p - r d_k (for Reuleaux50
/// p + r * the tool's x-axis, for Fibonacci p + r * the tool's z-axis when R = R_k), so the
/// search visits one centre per sample and is exact over all centres. The map predicts T
/// reachable when that nearest sample was found reachable, i.e. is stored in the sphere of its
/// centre. A sample whose centre has no sphere (not reachable, or outside the sampled region) is
/// unreachable.
///
/// Without the sampling offsets (a file whose sampling is unknown) or for an inverse map, whose
/// poses are not on sphere surfaces, the estimate is the nearest stored pose in the same distance
/// among the spheres of the 3 x 3 x 3 voxels around p, and T is predicted reachable when that
/// distance is at most r.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/sphere_sampling.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace reuleaux {

/// O(1) lookup of the sphere of a voxel and of a sample's stored pose. Keeps a reference to the
/// map, which must outlive it and stay unchanged.
class MapLookup {
 public:
  /// Throws reuleaux::Error when the map's resolution is not > 0.
  explicit MapLookup(const ReachabilityMap& map);

  /// Index of the sphere whose voxel holds p, if any.
  [[nodiscard]] std::optional<std::uint32_t> sphere_at(const Vector3& p) const;
  /// The centre of the lattice voxel that holds p (also where the map has no sphere). Returns p
  /// for a map without spheres.
  [[nodiscard]] Vector3 lattice_centre(const Vector3& p) const noexcept;
  /// The index into map.poses of the pose of sample `sample` stored in sphere `sphere`, if that
  /// sample was found reachable.
  [[nodiscard]] std::optional<std::uint64_t> stored_pose(std::uint32_t sphere,
                                                         std::uint32_t sample) const;

 private:
  const ReachabilityMap* map_;
  std::optional<VoxelGrid> grid_;
  std::unordered_map<std::size_t, std::uint32_t> sphere_of_voxel_;
  /// Pose indices of each sphere's range, ordered by sample (for binary search).
  std::vector<std::uint64_t> by_sample_;
};

struct MapEstimate {
  /// The sphere of the nearest sample's centre, when the map has one there.
  std::optional<std::uint32_t> sphere;
  Vector3 centre = Vector3::Zero();  ///< the nearest sample's centre (m)
  double reachability_index = 0.0;   ///< D of `sphere` (0 without a sphere)
  /// The nearest sample (index into the sampling's offsets; unset without offsets), its
  /// position distance (m) and rotation angle (rad) from the query, and the combined distance
  /// of the file comment (m).
  std::optional<std::uint32_t> nearest_sample;
  double nearest_position_m = 0.0;
  double nearest_angle_rad = 0.0;
  double nearest_distance_m = 0.0;
  /// The nearest reachable pose stored in `sphere` (index into map.poses; for the fallback of
  /// the file comment the nearest among the 27 voxels) and its rotation angle (rad).
  std::optional<std::uint64_t> nearest_pose;
  double nearest_pose_angle_rad = 0.0;
  bool predicted_reachable = false;
};

/// The map's estimate for `T` (see the file comment). `offsets` are the map's sampling offsets
/// (nullptr when the sampling is unknown).
[[nodiscard]] MapEstimate estimate_pose(const ReachabilityMap& map, const MapLookup& lookup,
                                        const SphereOffsets* offsets, const Pose& T);

/// The combined distance of the file comment (m) between a pose at `p` with orientation `q` and
/// one at `p_ref` with orientation `q_ref`, orientations weighted by `radius_m`.
[[nodiscard]] double pose_distance(const Vector3& p, const Eigen::Quaterniond& q,
                                   const Vector3& p_ref, const Eigen::Quaterniond& q_ref,
                                   double radius_m) noexcept;

/// Counts of the spheres of each colour class (Red, Yellow, Green, SkyBlue, Blue).
[[nodiscard]] std::vector<std::size_t> class_histogram(const ReachabilityMap& map);

}  // namespace reuleaux
