// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading obstacle scenes.
///
/// A scene file is YAML:
/// @code
/// objects:
///   - name: table
///     type: box                 # box | cylinder | sphere | mesh | urdf
///     size: [1.2, 0.8, 0.04]    # box: full edge lengths (m)
///     pose:
///       position: [0.8, 0, 0.7]
///       orientation: [0, 0, 0, 1]   # quaternion x y z w; or rpy: [r, p, y] (rad)
///     frame: world              # optional: the chain base frame when absent
///   - {name: post, type: cylinder, radius: 0.05, length: 1.0, pose: {position: [0.5, 0.5, 0.5]}}
///   - {name: ball, type: sphere, radius: 0.1}
///   - {name: bin, type: mesh, filename: bin.stl, scale: [0.001, 0.001, 0.001]}
///   - {name: shelf, type: urdf, filename: shelf.urdf}   # every link's collision geometry
/// @endcode
/// Relative file names are taken from the scene file's folder. A `urdf` entry adds one object
/// per collision geometry of the URDF (named "<entry>/<link>"), its links at their default
/// joint positions, its root link at the entry's pose.

#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/scene.hpp"

#include <filesystem>
#include <string>

namespace reuleaux::io {

/// Reads a scene file. When `model` is given, every object's `frame` must be "world" or one of
/// its links. Throws reuleaux::Error naming the file and the object: malformed YAML, unknown
/// type or frame, a missing or non-positive size, a missing or unreadable mesh.
[[nodiscard]] Scene load_scene(const std::filesystem::path& file,
                               const RobotModel* model = nullptr);

/// As load_scene, from YAML text; `source` names it in messages and relative files are taken
/// from `base_dir`.
[[nodiscard]] Scene parse_scene(const std::string& yaml, const std::string& source,
                                const std::filesystem::path& base_dir,
                                const RobotModel* model = nullptr);

/// A scene made of a URDF's fixed objects: one object per collision geometry (named
/// "<link>"), links at their default joint positions in the URDF root frame, given in `frame`.
[[nodiscard]] Scene load_scene_urdf(const std::filesystem::path& file,
                                    const std::string& frame = kWorldFrame);

}  // namespace reuleaux::io
