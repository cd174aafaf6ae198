// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Triangle meshes as plain data, and the meshes of a robot's collision geometry. Loading them
/// from files is io's job (reuleaux/io/mesh_loader.hpp); everything here is std + Eigen.

#include "reuleaux/core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace reuleaux {

/// A triangle mesh in its own frame (m), scale already applied.
struct TriangleMesh {
  std::string source;  ///< the file it was read from, for messages
  std::vector<Vector3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices
};

/// Axis-aligned bounding box of a mesh's vertices (min, max); both zero for an empty mesh.
struct MeshBounds {
  Vector3 min = Vector3::Zero();
  Vector3 max = Vector3::Zero();
};

[[nodiscard]] MeshBounds bounds(const TriangleMesh& mesh) noexcept;

/// Marks a geometry that is not a mesh in RobotMeshes::index.
inline constexpr std::size_t kNoMesh = std::numeric_limits<std::size_t>::max();

/// The triangle meshes of a robot's collision geometry: each distinct file + scale once.
/// `index[l][k]` is the entry of `meshes` used by the k-th collision geometry of link l
/// (RobotModel::links() order), or kNoMesh for a box, cylinder or sphere.
struct RobotMeshes {
  std::vector<TriangleMesh> meshes;
  std::vector<std::vector<std::size_t>> index;
};

}  // namespace reuleaux
