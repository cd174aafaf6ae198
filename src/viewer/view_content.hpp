// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// What `reuleaux view` shows, gathered once at start-up into the table of served resources:
///
///     /api/scene            JSON: robot, maps, tasks, scene objects, placement (see below)
///     /api/map/N            binary map N (viewer/map_encoding.hpp)
///     /robot/robot.urdf     the robot's URDF, mesh filenames replaced by /robot/mesh/K.EXT
///     /robot/mesh/K.EXT     the robot's mesh files (STL, COLLADA, OBJ, ...); a COLLADA file's
///                           image references replaced by /robot/mesh/texture/K.EXT
///     /robot/mesh/texture/K.EXT  the images the robot's COLLADA meshes name (PNG, JPEG)
///     /scene/mesh/K.EXT     mesh files of the scene's obstacles
///
/// /api/scene: {"version": 1, "robot": null | {"name", "urdf", "root_link", "base_link",
/// "tip_link", "chain_joints": [name...], "T_root_chainbase": POSE, "initial_joints": {name: q},
/// "warnings": [line...] (textures that cannot be served)}, "base_pose": POSE (the robot root in
/// the world when no base is chosen), "maps": [{"id", "url", "file", "kind":
/// "reachability"|"inverse_reachability"|"capability"| "union" (of an inverse map and the tasks,
/// world frame, D = place-base index), "count", "floats_per_item", "resolution_m", "d_min",
/// "d_max", "metadata": {...}}], "tasks": [{"name", "position", "orientation_xyzw"}], "scene": null
/// | {"source", "objects":
/// [{"name", "type": "box"|"cylinder"|"sphere"|"mesh", "size", "frame", "pose": POSE, "mesh",
/// "scale"}]}, "placement": null | {"file", "method", "place": "arm"|"root", "joint_names",
/// "bases": [BASE...], "cover": [BASE...], "uncovered_tasks"}} with POSE = {"position",
/// "orientation_xyzw"} and BASE = {"rank", "pose" (the placed frame), "root_pose" (the robot's
/// root link), "score", "reached", "task_count", "tasks": [{"name", "reached",
/// "solution_count", "quality", "solution": [q...] (the first, in joint_names order)}]}.
/// "live": null | {...} (interactive placement, viewer/live_placement.hpp: describe()).
/// Lengths in m, angles in rad, D in percent, frames as in the input files (world).

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include "viewer/resource_table.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace reuleaux::viewer {

/// The robot to show: its loaded model (mesh paths resolved) and the file it came from.
struct ViewRobot {
  std::filesystem::path urdf_file;
  RobotModel model;
  ChainOptions chain;
};

struct ViewInputs {
  std::optional<ViewRobot> robot;
  /// The robot's root link in the world frame when no placement base is selected.
  Pose T_world_root = Pose::Identity();
  /// Reachability, inverse reachability and capability map files (this project's or the
  /// original tool's).
  std::vector<std::filesystem::path> maps;
  std::filesystem::path tasks;      ///< task file (empty: the placement's tasks, if any)
  std::filesystem::path scene;      ///< obstacle scene (empty: none)
  std::filesystem::path placement;  ///< `reuleaux place` JSON result (empty: none)
  /// Which frame the placement's bases are: "arm" (the chain base) or "root" (the robot's root
  /// link); empty: "root" for the vertical method, else "arm", as `reuleaux place` does.
  std::string place;
  /// With tasks, also show the union map of each inverse map with the tasks (paper eq. 4-5).
  bool union_maps = true;
};

/// What build_view_content() loaded that a server may use further.
struct ViewLoaded {
  std::vector<ReachabilityMap> inverse_maps;  ///< the inverse maps among ViewInputs::maps
  /// The frame the placement's bases are, resolved: "arm" or "root".
  std::string place = "arm";
  /// What the page will lack, a line each (e.g. a texture image a mesh names that cannot be
  /// served); also in /api/scene as robot.warnings.
  std::vector<std::string> warnings;
};

/// Loads every input and builds the served resources. Throws reuleaux::Error naming the file,
/// the item and the value on bad input (unreadable files, a placement result of the wrong
/// shape, joint names the robot does not have). Fills `loaded` when given.
[[nodiscard]] ResourceTable build_view_content(const ViewInputs& inputs,
                                               ViewLoaded* loaded = nullptr);

/// Adds `"live": live_json` (interactive placement, a JSON object as text) to /api/scene.
void add_live_description(ResourceTable& table, const std::string& live_json);

}  // namespace reuleaux::viewer
