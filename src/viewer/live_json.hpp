// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The JSON of the interactive placement endpoints (viewer/live_placement.hpp): requests read
/// and checked, results written.
///
/// Requests (every field checked; an error names the field and the value):
///
///     POST /api/evaluate  {"base": POSE, "tasks": [TASK...]}
///     POST /api/place     {"tasks": [TASK...], "method": "pca" | "grasp-reachability" |
///                          "ik-solution" | "vertical", "n": 1..20 (default 3),
///                          "floor_z": m (default 0, vertical only), "refine": bool
///                          (default true: the local refinement of `reuleaux place`)}
///     POST /api/report    {"base": POSE, "tasks": [TASK...]}
///
/// with POSE = {"position": [x, y, z], "orientation_xyzw": [x, y, z, w]} (a unit quaternion)
/// and TASK = POSE plus an optional "name"; 1 to kMaxLiveTasks tasks, world frame.
///
/// Answers: BASE = {"pose": POSE (the placed frame), "root_pose": POSE (the robot's root link),
/// "yaw_rad", "reached", "task_count", "score", "total_solutions", "tasks": [{"name",
/// "reached", "solution_count", "branch_count", "quality", "solutions": [[q...]...]}]}.
/// /api/evaluate answers BASE plus "joint_names" and "elapsed_ms"; /api/place answers
/// {"method", "bases": [BASE...] (best first), "union": {"resolution_m", "count", "d_max",
/// "voxels": [x, y, z, D, ...]} (every occupied voxel, D = place-base index), "joint_names",
/// "elapsed_ms"}; /api/report answers the placement result `reuleaux place --method user`
/// writes (pipeline/placement_report.hpp). Errors: {"error": message}.

#include "reuleaux/analysis/base_evaluation.hpp"
#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/core/types.hpp"
#include "reuleaux/core/union_map.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace reuleaux::viewer {

inline constexpr std::size_t kMaxLiveTasks = 200;
inline constexpr std::size_t kMaxLiveBases = 20;
inline constexpr std::size_t kMaxTaskNameLength = 200;

struct LiveTasks {
  std::vector<Pose> T_world_tasks;
  std::vector<std::string> names;
};

struct EvaluateRequest {
  Pose T_world_base = Pose::Identity();
  LiveTasks tasks;
};

struct PlaceRequest {
  LiveTasks tasks;
  PlacementMethod method = PlacementMethod::Pca;
  std::size_t n = 3;
  double floor_z_m = 0.0;
  bool refine = true;
};

/// Parses `body` as a JSON object; throws reuleaux::Error ("request: not valid JSON: ...").
[[nodiscard]] nlohmann::json parse_request(const std::string& body);

/// Throw reuleaux::Error naming the field and the value on a malformed request.
[[nodiscard]] EvaluateRequest read_evaluate_request(const nlohmann::json& in);
[[nodiscard]] PlaceRequest read_place_request(const nlohmann::json& in);

/// A base's evaluation for the page: `T_placed_root` is the robot's root link in the placed
/// frame.
[[nodiscard]] nlohmann::json base_to_json(const BaseEvaluation& base, const Pose& T_placed_root,
                                          const std::vector<std::string>& task_names);

/// Every occupied voxel of a search's union map (PlacementOptions::union_cells) as flat x y z D
/// numbers.
[[nodiscard]] nlohmann::json union_to_json(const UnionMapSummary& map);

}  // namespace reuleaux::viewer
