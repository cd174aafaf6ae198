// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The reachability map and the inverse reachability map as plain data (paper sections III-IV).
///
/// A map is a set of spheres (one per workspace voxel, radius = resolution) and, for each sphere,
/// the reachable poses found on it. Sphere s holds poses [first_pose, first_pose + pose_count) of
/// `poses`. The reachability index of a sphere is D = 100 * R / N (paper eq. 1), R reachable poses
/// out of N sampled. For a forward map (kind Reachability) a pose is the tool frame in the chain's
/// base frame; for an inverse map (kind InverseReachability) it is the chain's base frame in the
/// tool frame (T^-1), and the spheres bin those inverted positions.

#include "reuleaux/core/confusion_counts.hpp"
#include "reuleaux/core/types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace reuleaux {

enum class MapKind { Reachability, InverseReachability };

/// One reachable pose of a map.
struct MapPose {
  std::uint32_t sphere = 0;  ///< index into ReachabilityMap::spheres
  std::uint32_t sample = 0;  ///< index of the pose among its sphere's samples (forward map)
  Vector3 position = Vector3::Zero();                               ///< m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit quaternion
  std::uint16_t solution_count = 0;  ///< valid IK solutions (within limits, collision-free)
  float manipulability = 0.0F;       ///< of the best stored solution (Yoshikawa)

  [[nodiscard]] Pose pose() const {
    Pose T = Pose::Identity();
    T.linear() = orientation.toRotationMatrix();
    T.translation() = position;
    return T;
  }
};

struct MapSphere {
  Vector3 centre = Vector3::Zero();  ///< m, in the map's frame
  std::uint32_t sampled = 0;         ///< N: poses sampled on this sphere
  std::uint32_t reachable = 0;       ///< R: poses found reachable
  std::uint64_t first_pose = 0;      ///< index into ReachabilityMap::poses
  std::uint32_t pose_count = 0;      ///< poses stored for this sphere

  /// D = 100 R / N in percent (0 when nothing was sampled). Inverse maps may exceed 100, as
  /// in the original tool (its count is taken over the forward map's N).
  [[nodiscard]] double reachability_index() const noexcept {
    return sampled == 0 ? 0.0 : 100.0 * static_cast<double>(reachable) / sampled;
  }
};

/// The outcome of evaluating a map against exact IK on one set of random poses (see
/// analysis/map_evaluation.hpp), as recorded in the map's file.
struct MapEvaluationRecord {
  std::string pose_set;  ///< "uniform" or "fk" (forward kinematics of random configurations)
  ConfusionCounts counts;
  std::uint64_t seed = 0;  ///< the evaluation's random seed
  std::string exact;       ///< how the exact answer was computed, e.g. "ik=opw,collision=none"

  friend bool operator==(const MapEvaluationRecord&, const MapEvaluationRecord&) = default;
};

/// What produced a map; stored in its file.
struct MapMetadata {
  std::string robot_name;
  std::string urdf_sha256;
  std::string base_link;
  std::string tip_link;
  Pose T_tip_tool = Pose::Identity();
  std::vector<std::string> joint_names;
  std::string sampling;   ///< e.g. "reuleaux50" or "fibonacci:N=64,rotations=1"
  std::string solver;     ///< IK solver name
  std::string collision;  ///< e.g. "self", "none"
  std::string tool_version;
  /// The sampled workspace, e.g. "cube:half_width=1,lattice=centred" (empty when unknown).
  std::string region;
  std::uint64_t voxels_sampled = 0;  ///< voxels whose spheres were sampled (0 when unknown)
  /// The processes and threads that built the map, e.g. "ranks: 2, threads: 4" (empty when
  /// unknown). The only metadata that differs between builds of the same map.
  std::string process_layout;
  /// Evaluations against exact IK recorded with the map (empty when it was not evaluated).
  std::vector<MapEvaluationRecord> evaluations;
};

struct ReachabilityMap {
  MapKind kind = MapKind::Reachability;
  double resolution_m = 0.0;  ///< voxel edge length = sphere radius
  std::vector<MapSphere> spheres;
  std::vector<MapPose> poses;
  /// Optional: one joint solution per pose, dof x poses.size() (empty when not stored). For a
  /// map built here it is the valid solution of highest manipulability.
  Eigen::MatrixXd joint_solutions;
  /// Optional: every valid solution of every pose, dof x total (empty when not stored). Pose p's
  /// solutions are columns [all_solution_first[p], all_solution_first[p + 1]);
  /// all_solution_first has poses.size() + 1 entries when present.
  Eigen::MatrixXd all_solutions;
  std::vector<std::uint64_t> all_solution_first;
  MapMetadata metadata;
};

/// The paper's colour classes of the reachability index, in increasing reachability.
enum class ReachabilityClass { Red, Yellow, Green, SkyBlue, Blue };

/// Class of an index D in percent: red < 20 <= yellow < 40 <= green < 60 <= sky blue < 80 <= blue.
[[nodiscard]] constexpr ReachabilityClass classify(double d_percent) noexcept {
  if (d_percent < 20.0) {
    return ReachabilityClass::Red;
  }
  if (d_percent < 40.0) {
    return ReachabilityClass::Yellow;
  }
  if (d_percent < 60.0) {
    return ReachabilityClass::Green;
  }
  if (d_percent < 80.0) {
    return ReachabilityClass::SkyBlue;
  }
  return ReachabilityClass::Blue;
}

}  // namespace reuleaux
