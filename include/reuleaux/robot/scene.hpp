// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Fixed obstacles around the robot as plain data (read by io::load_scene).

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/mesh.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace reuleaux {

/// The frame name that places an object in the world frame rather than on the robot.
inline constexpr const char* kWorldFrame = "world";

struct SceneObject {
  std::string name;
  /// Shape, size and pose: `geometry.T_link_geometry` is the object in its frame. Meshes use
  /// `mesh` (into Scene::meshes); `geometry.mesh_path` names the file.
  Geometry geometry;
  std::size_t mesh = kNoMesh;
  /// Empty: the chain's base frame. kWorldFrame: the world frame, in which the chain's base
  /// stands at a pose given to each query. Otherwise the name of a robot link that does not
  /// move with the chain (the object is carried along with the base).
  std::string frame;
};

struct Scene {
  std::string source;  ///< the scene file, for messages
  std::vector<SceneObject> objects;
  std::vector<TriangleMesh> meshes;
};

}  // namespace reuleaux
