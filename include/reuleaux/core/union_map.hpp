// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The union map (paper section V, eq. 4-5): every task pose composed with every pose of an
/// inverse reachability map gives a candidate base pose,
///   T_world_base = T_world_task * T_tool_armbase * T_armbase_base,
/// where T_tool_armbase is an inverse-map pose (the chain base in the tool frame) and
/// T_armbase_base places the frame being positioned (identity for the arm base itself, the inverse
/// of the arm mount transform for a whole robot). Candidates are binned into the voxels of a grid
/// laid around the tasks (their bounding box grown by the inverse map's extent), not around the
/// world origin, so tasks anywhere in the world keep all their candidates.
///
/// Voxels are ranked by how many distinct tasks contributed candidates to them (a voxel reached
/// from every task is a base from which every task is likely reachable), then by the number of
/// candidates. The place-base index of a voxel is 100 (n - n_min) / (n_max - n_min) over the
/// candidate counts n of all occupied voxels (paper eq. 3, as the original tool computes it).

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace reuleaux {

/// Where candidate bases may lie. Every bound is inclusive; the default allows everything.
struct BaseRegion {
  /// Lower corner of the allowed base positions, m, world frame.
  Vector3 lower = Vector3::Constant(-std::numeric_limits<double>::infinity());
  /// Upper corner of the allowed base positions, m, world frame.
  Vector3 upper = Vector3::Constant(std::numeric_limits<double>::infinity());
  /// Allowed yaw of the base (heading of its x axis projected on the world xy plane), rad.
  /// The range wraps: min > max means [min, pi] u [-pi, max].
  double yaw_min_rad = -std::numbers::pi;
  double yaw_max_rad = std::numbers::pi;

  /// True when the yaw range is the whole circle.
  [[nodiscard]] bool full_yaw() const noexcept {
    return yaw_max_rad - yaw_min_rad >= 2.0 * std::numbers::pi - 1e-12;
  }
  /// True when the position bounds leave out some position (a finite corner coordinate).
  [[nodiscard]] bool bounded() const noexcept {
    return (lower.array() > -std::numeric_limits<double>::max()).any() ||
           (upper.array() < std::numeric_limits<double>::max()).any();
  }
  /// True when `yaw_rad` (any value; wrapped to (-pi, pi]) lies in the yaw range.
  [[nodiscard]] bool contains_yaw(double yaw_rad) const noexcept;
  /// True when `p` lies inside the position bounds.
  [[nodiscard]] bool contains(const Vector3& p) const noexcept {
    return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
  }
};

/// Keeps only candidates that stand upright on a floor plane (a ground robot, paper's
/// VerticalRobotModel): the union map becomes a 2-D slice at the floor height.
struct FloorConstraint {
  bool enabled = false;
  double z_m = 0.0;  ///< floor height in the world frame, m
  /// How far a candidate base may lie from the floor, m; 0 means half the union map resolution.
  double tolerance_m = 0.0;
  /// How far the candidate's z axis may tilt from the world z axis, rad. The default (about
  /// 20 deg) exceeds half the 36 deg spacing of the 50-pose sampling, so that a sampled map
  /// still yields floor candidates; the bases returned are upright and validated exactly.
  double tilt_tolerance_rad = 0.35;
};

struct UnionMapOptions {
  /// Voxel edge of the union map, m; 0 means the inverse map's resolution.
  double resolution_m = 0.0;
  /// How many of the best voxels to keep (the paper's m).
  std::size_t keep_voxels = 50;
  /// The placed frame in the chain's base frame (eq. 5's T_armbase_robotbase); identity to
  /// place the arm base itself.
  Pose T_armbase_base = Pose::Identity();
  BaseRegion region;
  FloorConstraint floor;
  /// Worker threads; 0 means std::thread::hardware_concurrency(). Results do not depend on it.
  std::size_t threads = 0;
  /// Refuse grids larger than this many voxels (the grid is dense); split far-apart tasks or
  /// choose a coarser resolution instead.
  std::size_t max_grid_voxels = std::size_t{1} << 25;
  /// Refuse more candidate bases than this (tasks x inverse-map poses): the work is linear in
  /// it (about 10^8 a second per core), so the limit bounds the time before any is spent.
  double max_candidates = 2e10;
  /// Also collect each kept voxel's candidates and tasks (what a placement searches); false
  /// gives the voxels' cells, centres, counts and place-base indices only, in one pass.
  bool collect_candidates = true;
  /// Memory (bytes) for keeping every candidate's voxel between the two passes when a base
  /// region or yaw range makes the keys costly to compute; otherwise, or when the keys need
  /// more, the second pass computes them again (same result).
  std::size_t key_memory_bytes = std::size_t{1} << 27;
  /// Also list every occupied voxel in UnionMap::cells (what a picture of the union map draws),
  /// from the same pass.
  bool list_cells = false;
  /// The task of each pose (non-decreasing), when several poses stand for one task (its
  /// allowed tool orientations, core/tool_freedom.hpp): voxels count distinct tasks and
  /// candidates name the task. Empty: every pose is its own task.
  std::vector<std::uint32_t> task_of;
};

/// One candidate base in a kept voxel.
struct UnionCandidate {
  std::uint32_t task = 0;              ///< index into the task poses
  std::uint32_t irm_pose = 0;          ///< index into the inverse map's poses
  Vector3 position = Vector3::Zero();  ///< m, world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world frame

  [[nodiscard]] Pose pose() const {
    Pose T = Pose::Identity();
    T.linear() = orientation.toRotationMatrix();
    T.translation() = position;
    return T;
  }
};

struct UnionVoxel {
  Eigen::Vector3i index = Eigen::Vector3i::Zero();  ///< cell in the union map's grid
  Vector3 centre = Vector3::Zero();                 ///< m, world frame
  std::size_t candidate_count = 0;                  ///< n: candidates in the voxel
  double place_base_index = 0.0;                    ///< 100 (n - n_min) / (n_max - n_min)
  std::vector<std::uint32_t>
      tasks;  ///< tasks with candidates here, ascending (with collect_candidates)
  std::vector<UnionCandidate> candidates;  ///< ordered by task, then inverse-map pose (ditto)
};

/// One occupied voxel of the union map, without its candidates.
struct UnionCell {
  Eigen::Vector3i index = Eigen::Vector3i::Zero();  ///< cell in the union map's grid
  Vector3 centre = Vector3::Zero();                 ///< m, world frame
  std::size_t candidate_count = 0;                  ///< n: candidates in the voxel
  std::size_t task_count = 0;                       ///< tasks with candidates in the voxel
  double place_base_index = 0.0;                    ///< 100 (n - n_min) / (n_max - n_min)
};

struct UnionMap {
  Vector3 origin = Vector3::Zero();  ///< m: corner of cell (0, 0, 0)
  double resolution_m = 0.0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();  ///< cells per axis
  std::size_t task_count = 0;
  std::size_t candidate_count = 0;  ///< candidates that passed the region and floor filters
  std::size_t occupied_voxels = 0;
  std::size_t min_count = 0;  ///< n_min over the occupied voxels
  std::size_t max_count = 0;  ///< n_max over the occupied voxels
  /// The kept voxels, best first: most tasks, then most candidates, then lowest cell.
  std::vector<UnionVoxel> voxels;
  /// With UnionMapOptions::list_cells: every occupied voxel, in ascending cell order (x fastest).
  std::vector<UnionCell> cells;

  /// Centre of cell `index`, m, world frame.
  [[nodiscard]] Vector3 centre(const Eigen::Vector3i& index) const noexcept {
    return origin + (index.cast<double>().array() + 0.5).matrix() * resolution_m;
  }
};

/// An inverse map's poses composed with the placed frame, T_tool_base = T_tool_armbase *
/// T_armbase_base, in the layout the union map reads. Computing it is a pass over the map that
/// every union map of that map and mount would repeat: prepare it once to build many (the
/// viewer's live placement builds one per task drag).
struct UnionMapSource {
  const ReachabilityMap* irm = nullptr;  ///< the map it was made from (identity check only)
  Pose T_armbase_base = Pose::Identity();
  double resolution_m = 0.0;  ///< the inverse map's
  /// The placed frame's position in the tool frame (m) and its z axis, one array per coordinate
  /// (x, y, z): the union map reads them several poses at a time.
  std::array<std::vector<double>, 3> position;
  std::array<std::vector<double>, 3> z_axis;
  std::vector<Vector3> x_axis;                  ///< its x axis in the tool frame
  std::vector<Eigen::Quaterniond> orientation;  ///< its orientation in the tool frame
  double extent = 0.0;                          ///< max |position|, m

  /// The number of poses.
  [[nodiscard]] std::size_t size() const noexcept { return orientation.size(); }
  /// Pose j's position.
  [[nodiscard]] Vector3 position_of(std::size_t j) const noexcept {
    return {position[0][j], position[1][j], position[2][j]};
  }
};

/// Prepares `irm` (an inverse reachability map with poses; see build_union_map for the errors)
/// for union maps that place the frame at `T_armbase_base` in the chain's base frame. The
/// source refers to `irm` only to recognise it.
[[nodiscard]] UnionMapSource prepare_union_source(const ReachabilityMap& irm,
                                                  const Pose& T_armbase_base);

/// Bytes per candidate key the union map keeps between its passes for a grid of `grid_voxels`:
/// 2 below 65,535 voxels, 4 otherwise.
[[nodiscard]] std::size_t union_key_bytes(std::size_t grid_voxels) noexcept;

/// The union map from a prepared source: the same as build_union_map(tasks, irm, options) for
/// the map and mount it was prepared from. Throws reuleaux::Error when options.T_armbase_base
/// is not the source's mount.
[[nodiscard]] UnionMap build_union_map(const std::vector<Pose>& T_world_tasks,
                                       const UnionMapSource& source,
                                       const UnionMapOptions& options);

/// Builds the union map of the task poses `T_world_tasks` and the inverse map `irm`.
/// Throws reuleaux::Error when the map is not an inverse reachability map, has no poses, when
/// there are no tasks, when a resolution is not positive, when the constraints leave no room for
/// a grid, or when the grid would exceed `max_grid_voxels`. A task set that produces no
/// candidate is a valid result with no voxels.
[[nodiscard]] UnionMap build_union_map(const std::vector<Pose>& T_world_tasks,
                                       const ReachabilityMap& irm, const UnionMapOptions& options);

/// Yaw of a pose: heading of its x axis projected on the world xy plane, rad in (-pi, pi].
[[nodiscard]] double yaw_of(const Eigen::Matrix3d& R_world_frame) noexcept;

}  // namespace reuleaux
