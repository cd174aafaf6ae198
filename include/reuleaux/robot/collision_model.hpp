// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The collision geometry of a robot, ready for queries: one body per link (the link's boxes,
/// cylinders, spheres and meshes), each with a bounding sphere and, per piece, an oriented
/// bounding box and (for meshes) a convex hull. Built once from the RobotModel and its meshes,
/// immutable, shared by const reference across threads. The collision library it uses stays
/// behind this interface.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/mesh.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace reuleaux {

namespace detail {
struct CollisionModelData;
}  // namespace detail

struct CollisionModelOptions {
  /// Also cover every mesh by convex pieces (hulls of parts of the mesh, qhull) and, for closed
  /// meshes, find spheres and grid cells inside their solid, for the fast path of the checkers.
  bool convex_hulls = true;
  /// A mesh is split in two while that shrinks the summed hull volume to this fraction or
  /// less...
  double split_volume_fraction = 0.97;
  /// ...down to this many levels (at most 2^levels pieces per mesh; 0: one hull per mesh).
  int max_split_levels = 3;
};

/// How a pair involving meshes is decided.
enum class MeshTest {
  /// Whether the solids touch or overlap, exactly. The convex pieces (when built) rule pairs
  /// out early; for closed meshes, overlapping inner spheres or a point of one part inside an
  /// interior cell of the other settle deep contacts (also a part buried inside another, which
  /// a test of triangles alone misses); everything else is decided by the meshes' triangles.
  Exact,
  /// By the convex pieces alone: faster, conservative (a pair may be reported in collision a
  /// little before its meshes touch).
  ConvexPieces,
};

/// A sphere enclosing a link's collision geometry, in the link's frame (m).
struct BoundingSphere {
  Vector3 centre = Vector3::Zero();
  double radius_m = 0.0;
};

class CollisionModel {
 public:
  /// Builds the collision bodies of every link of `model` from its collision geometry and the
  /// meshes loaded for it (see io::load_collision_meshes). Throws reuleaux::Error naming the
  /// robot's file and the link when `meshes` does not match the model's geometry.
  CollisionModel(const RobotModel& model, const RobotMeshes& meshes,
                 const CollisionModelOptions& options = {});
  ~CollisionModel();
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  /// Number of links, as RobotModel::links().
  [[nodiscard]] std::size_t link_count() const noexcept;
  /// True when link l has collision geometry.
  [[nodiscard]] bool has_geometry(std::size_t l) const noexcept;
  [[nodiscard]] const std::string& link_name(std::size_t l) const noexcept;
  [[nodiscard]] BoundingSphere bounding_sphere(std::size_t l) const noexcept;
  /// True when the model was built with convex hulls of its meshes.
  [[nodiscard]] bool has_convex_hulls() const noexcept;
  /// The robot's description file, for messages.
  [[nodiscard]] const std::string& source() const noexcept;

  /// The query structures, for the checkers of this library.
  [[nodiscard]] const detail::CollisionModelData& data() const noexcept { return *data_; }

 private:
  std::unique_ptr<detail::CollisionModelData> data_;
};

}  // namespace reuleaux
