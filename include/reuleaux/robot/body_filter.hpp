// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The robot-body voxel filter (paper section III-B): voxel centres that lie inside the robot's
/// own bodies other than the analysed arm (a mobile base, a torso) can never hold the tool, so
/// they are dropped before any pose is sampled. The bodies are the links that the chain's
/// joints do not move, by their collision geometry; boxes, cylinders and spheres are tested
/// exactly, meshes by the parity of ray crossings (three rays, majority vote, so that a small
/// hole in a mesh does not decide alone).

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace reuleaux {

struct BodyFilterOptions {
  /// Also filter the chain's own base link and the links fixed to it (e.g. an arm's base
  /// housing). Off by default: the arm's first link is part of the arm.
  bool include_chain_base = false;
};

/// The links whose bodies a RobotBodyFilter of `chain` tests (RobotModel::links() indices,
/// ascending): links with collision geometry that the chain's joints do not move, beside the
/// chain base's rigid group unless options.include_chain_base. Known without loading a mesh.
[[nodiscard]] std::vector<std::size_t> body_filter_links(const RobotModel& model,
                                                         const KinematicChain& chain,
                                                         const BodyFilterOptions& options = {});

/// Immutable, thread-safe: `contains` may be called from any number of threads.
class RobotBodyFilter {
 public:
  /// Collects the bodies of `collision` (built from `model`) that do not move with `chain`.
  RobotBodyFilter(const RobotModel& model, const CollisionModel& collision,
                  const KinematicChain& chain, const BodyFilterOptions& options = {});

  /// True when the point (m, chain base frame) lies inside one of the bodies.
  [[nodiscard]] bool contains(const Vector3& p_base) const noexcept;
  /// contains() of every point: 1 inside, 0 outside.
  [[nodiscard]] std::vector<std::uint8_t> contains(const std::vector<Vector3>& points_base) const;
  /// The links whose bodies are tested (RobotModel::links() indices).
  [[nodiscard]] const std::vector<std::size_t>& links() const noexcept { return links_; }

 private:
  struct Shape {
    ShapeType type = ShapeType::Box;
    Vector3 size = Vector3::Zero();
    Pose T_shape_base = Pose::Identity();  ///< maps base-frame points into the shape's frame
    Vector3 box_min = Vector3::Zero();     ///< bounds in the shape's frame
    Vector3 box_max = Vector3::Zero();
    std::size_t mesh = 0;  ///< into meshes_ (meshes only)
  };
  [[nodiscard]] static bool inside_mesh(const TriangleMesh& mesh, const Vector3& p) noexcept;

  std::vector<std::size_t> links_;
  std::vector<Shape> shapes_;
  std::vector<TriangleMesh> meshes_;
};

}  // namespace reuleaux
