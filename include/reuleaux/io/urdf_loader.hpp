// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading a robot description (URDF) into a RobotModel.

#include "reuleaux/robot/robot_model.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux::io {

struct UrdfLoadOptions {
  /// Folders searched for `package://NAME/...` mesh URIs: a folder is used when it is itself
  /// named NAME or holds a sub-folder NAME (the ROS_PACKAGE_PATH convention). Searched in order.
  std::vector<std::filesystem::path> package_paths;
  /// When true, a missing visual mesh is an error as a missing collision mesh always is; when
  /// false it is recorded in UrdfLoadResult::warnings and the visual is dropped.
  bool require_visual_meshes = false;
};

struct UrdfLoadResult {
  RobotModel model;
  std::vector<std::string> warnings;
};

/// Reads and validates a URDF file. Mesh URIs (`package://`, `file://`, relative to the file's
/// folder, or absolute) are resolved and must exist. Throws reuleaux::Error naming the file, the
/// item and the value: unreadable or malformed file, a revolute or prismatic joint without
/// limits, a negative primitive size, a missing mesh, an unknown joint type.
[[nodiscard]] UrdfLoadResult load_urdf(const std::filesystem::path& file,
                                       const UrdfLoadOptions& options = {});

/// As load_urdf, from XML text; `source` names it in messages and relative mesh paths are taken
/// from `base_dir`.
[[nodiscard]] UrdfLoadResult parse_urdf(std::string_view xml, const std::string& source,
                                        const std::filesystem::path& base_dir,
                                        const UrdfLoadOptions& options = {});

/// Resolves a mesh URI as load_urdf does. Throws reuleaux::Error when it does not resolve to an
/// existing file; `context` prefixes the message (file and item).
[[nodiscard]] std::filesystem::path resolve_mesh_uri(std::string_view uri,
                                                     const std::filesystem::path& base_dir,
                                                     const UrdfLoadOptions& options,
                                                     const std::string& context);

/// Splits a path list such as ROS_PACKAGE_PATH ("a:b:c") into folders, skipping empty entries.
[[nodiscard]] std::vector<std::filesystem::path> split_path_list(std::string_view list);

}  // namespace reuleaux::io
