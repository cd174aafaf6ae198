// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading triangle meshes (STL binary or ASCII, COLLADA .dae, Wavefront .obj, and the other
/// formats Assimp reads) for collision geometry.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/mesh.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>

namespace reuleaux::io {

/// Reads every triangle of every mesh in `file`, node transforms applied, then scales the
/// vertices by `scale` (per axis). COLLADA files keep their unit (`<unit meter=...>`) but not
/// their up axis: like ROS tools, vertices stay in the file's own axes. Throws reuleaux::Error
/// starting with `context` (e.g. "robot.urdf: link 'forearm' collision") and naming the file
/// when the file is missing, unreadable, not a mesh Assimp can read, or holds no triangles.
[[nodiscard]] TriangleMesh load_mesh(const std::filesystem::path& file, const Vector3& scale,
                                     const std::string& context);

/// Loads each distinct (file, scale) once. Lives as long as one model build: there is no
/// process-wide cache.
class MeshCache {
 public:
  /// The index of the mesh in `meshes()`, loading it on first use (see load_mesh).
  [[nodiscard]] std::size_t load(const std::filesystem::path& file, const Vector3& scale,
                                 const std::string& context);
  [[nodiscard]] const std::vector<TriangleMesh>& meshes() const noexcept { return meshes_; }
  /// Hands the loaded meshes over; the cache is empty afterwards.
  [[nodiscard]] std::vector<TriangleMesh> release() noexcept;

 private:
  std::map<std::tuple<std::string, double, double, double>, std::size_t> known_;
  std::vector<TriangleMesh> meshes_;
};

/// The meshes of every link's collision geometry, each distinct file + scale read once. Throws
/// reuleaux::Error naming the robot's file, the link and the mesh file (see load_mesh).
[[nodiscard]] RobotMeshes load_collision_meshes(const RobotModel& model);

}  // namespace reuleaux::io
