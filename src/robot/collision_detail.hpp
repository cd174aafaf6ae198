// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Query structures shared by the collision model, the checkers and the collision analysis. FCL
// types live here, never in public headers.

#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/mesh.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include "mesh_interior.hpp"
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace reuleaux::detail {

/// A convex volume with its bounding sphere and box (frames relative to its part).
struct ConvexPiece {
  std::shared_ptr<const fcl::CollisionGeometryd> shape;
  Vector3 sphere_centre = Vector3::Zero();
  double sphere_radius = 0.0;
  Pose T_part_box = Pose::Identity();
  Vector3 box_half = Vector3::Zero();
};

/// One piece of geometry (a primitive or a mesh) of a link or of a scene object.
struct CollisionPart {
  ShapeType type = ShapeType::Box;
  Vector3 size = Vector3::Zero();  ///< as Geometry::size
  std::size_t mesh = kNoMesh;      ///< into the owner's mesh list
  Pose T_owner_part = Pose::Identity();
  /// Oriented bounding box: its frame in the part frame and its half edge lengths.
  Pose T_part_box = Pose::Identity();
  Vector3 box_half = Vector3::Zero();
  /// Bounding sphere in the part frame.
  Vector3 sphere_centre = Vector3::Zero();
  double sphere_radius = 0.0;
  /// The exact shape: an FCL primitive, or the mesh as a bounding volume hierarchy.
  std::shared_ptr<const fcl::CollisionGeometryd> exact;
  /// Convex volumes covering the part: the primitive itself, or the convex pieces of a mesh
  /// (empty for a mesh when they were not built).
  std::vector<ConvexPiece> pieces;
  /// Spheres inside the part's solid (part frame): the largest inscribed sphere of a primitive,
  /// several for a closed mesh (built with the pieces), none for an open mesh.
  std::vector<InnerSphere> inner;
  /// Cells entirely inside a closed mesh's solid (part frame; empty for primitives and open
  /// meshes), and points of the part (mesh vertices, a primitive's corners) that probe the
  /// other part's cells.
  InteriorGrid interior;
  std::vector<Vector3> probes;
};

/// All parts of one link (or scene object), with a sphere enclosing them in the owner's frame.
struct CollisionBody {
  std::vector<CollisionPart> parts;
  Vector3 sphere_centre = Vector3::Zero();
  double sphere_radius = 0.0;
  [[nodiscard]] bool empty() const noexcept { return parts.empty(); }
};

struct CollisionModelData {
  std::string source;
  std::vector<std::string> link_names;
  std::vector<CollisionBody> links;  ///< indexed like RobotModel::links()
  std::vector<TriangleMesh> meshes;
  bool hulls = false;
};

struct PieceOptions {
  bool build = true;
  int max_split_levels = 3;
  double split_volume_fraction = 0.97;
  std::size_t inner_spheres = 12;
  std::size_t inner_sphere_grid = 500;
  std::size_t interior_cells = 32768;
  std::size_t probes = 64;
};

/// Builds a part from a geometry description; `mesh` must be given for meshes (its index
/// stored as `mesh_index`). A mesh's convex pieces are built when asked and qhull succeeds.
[[nodiscard]] CollisionPart make_part(const Geometry& geometry, const TriangleMesh* mesh,
                                      std::size_t mesh_index, const PieceOptions& pieces);

/// Sets the body's bounding sphere from its parts.
void finish_body(CollisionBody& body);

/// What the narrow phase may use.
struct PairTest {
  /// The convex pieces decide (conservative); otherwise they only rule pairs out and the
  /// meshes decide.
  bool pieces_decide = false;
  /// Bounding spheres, boxes, convex pieces and inner spheres before the exact test.
  bool use_prefilters = true;
};

/// What the cheap tests tell about a pair.
enum class Contact {
  Apart,    ///< bounding volumes or convex pieces are disjoint
  Certain,  ///< the solids overlap (inner spheres meet, or primitives' exact shapes touch)
  Unsure,   ///< only the exact test can tell
};

[[nodiscard]] inline PairTest pair_test(MeshTest mesh_test, bool bounding_volumes) noexcept {
  return {mesh_test == MeshTest::ConvexPieces, bounding_volumes};
}

/// Per-thread FCL request/result.
struct NarrowPhase {
  NarrowPhase();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  std::vector<std::pair<std::size_t, std::size_t>> unsure_parts;  ///< bodies_collide's scratch
};

/// True when the two oriented boxes (frames in a common frame, half edge lengths) overlap.
[[nodiscard]] bool boxes_overlap(const Pose& T_a, const Vector3& half_a, const Pose& T_b,
                                 const Vector3& half_b) noexcept;

/// The cheap tests alone, with T_a and T_b the parts' own frames in a common frame.
[[nodiscard]] Contact screen_parts(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                                   const Pose& T_b, const PairTest& test, NarrowPhase& np);

/// The cheap tests alone, over every pair of parts of the two bodies (owners' frames). When
/// `unsure` is given, the part pairs (indices into a.parts, b.parts) left Unsure are appended.
[[nodiscard]] Contact screen_bodies(
    const CollisionBody& a, const Pose& T_a, const CollisionBody& b, const Pose& T_b,
    const PairTest& test, NarrowPhase& np,
    std::vector<std::pair<std::size_t, std::size_t>>* unsure = nullptr);

/// The exact test of the part pairs `parts` (indices into a.parts and b.parts, as screen_bodies
/// lists the Unsure ones), owners' frames: true when one of them collides.
[[nodiscard]] bool part_pairs_collide(const CollisionBody& a, const Pose& T_a,
                                      const CollisionBody& b, const Pose& T_b,
                                      std::span<const std::pair<std::size_t, std::size_t>> parts,
                                      NarrowPhase& np);

/// True when the bodies collide, with T_a and T_b the owners' frames in a common frame.
[[nodiscard]] bool bodies_collide(const CollisionBody& a, const Pose& T_a, const CollisionBody& b,
                                  const Pose& T_b, const PairTest& test, NarrowPhase& np);

/// Distance between two parts (m, 0 when they touch or overlap), on the exact shapes or, when
/// `pieces` is set, on the convex pieces (a lower bound).
[[nodiscard]] double parts_distance(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                                    const Pose& T_b, bool pieces, NarrowPhase& np);

}  // namespace reuleaux::detail
