// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Self-collision check of a chain configuration. Only link pairs that are enabled in the
/// allowed-collision matrix and that move relative to each other when the chain's joints move
/// are tested: links rigidly attached to each other in the chain's base frame (e.g. a mobile
/// base and its torso when only the arm moves) never change their contact state, so they are
/// skipped. Each pair goes through bounding-sphere and oriented-box tests, then a test of the
/// convex pieces covering the meshes, and only then (unless the pieces decide) the meshes.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

namespace reuleaux {

struct SelfCollisionOptions {
  /// Exact answers from the meshes (default), or faster conservative ones from their convex
  /// pieces, which may report a pair in collision where a link is concave.
  MeshTest mesh_test = MeshTest::Exact;
  /// Bounding spheres, oriented boxes and (when the CollisionModel has them) convex pieces
  /// rule pairs out before the exact test. False: every pair goes to the exact test.
  bool use_bounding_volumes = true;
  /// Skip pairs of links that are rigid relative to each other given the chain.
  bool skip_rigid_pairs = true;
};

/// A pair of links (indices into RobotModel::links()), first < second.
using LinkIndexPair = std::pair<std::size_t, std::size_t>;

class SelfCollisionChecker final : public StateValidator {
 public:
  /// `model` must outlive the checker; the chain and the matrix are copied. Throws
  /// reuleaux::Error when the matrix or the chain was made for another robot.
  SelfCollisionChecker(const CollisionModel& model, const KinematicChain& chain,
                       const AllowedCollisionMatrix& acm, const SelfCollisionOptions& options = {});
  SelfCollisionChecker(CollisionModel&&, const KinematicChain&, const AllowedCollisionMatrix&,
                       const SelfCollisionOptions& = {}) = delete;

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override;
  /// True when no tested pair collides at q.
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override;
  /// The chain's kinematics at the configuration of the last check on `ws` (every check computes
  /// them first).
  [[nodiscard]] const KinematicsWorkspace* checked_kinematics(
      const ValidityWorkspace& ws) const noexcept override;
  [[nodiscard]] const KinematicChain* chain_of_check() const noexcept override { return &chain_; }
  /// True when some tested pair collides at q (stops at the first).
  [[nodiscard]] bool in_collision(const Eigen::Ref<const JointVector>& q,
                                  ValidityWorkspace& ws) const;
  /// Every tested pair that collides at q.
  [[nodiscard]] std::vector<LinkIndexPair> colliding_pairs(const Eigen::Ref<const JointVector>& q,
                                                           ValidityWorkspace& ws) const;
  /// The pairs this checker tests.
  [[nodiscard]] const std::vector<LinkIndexPair>& tested_pairs() const noexcept { return pairs_; }
  [[nodiscard]] const KinematicChain& chain() const noexcept { return chain_; }

 private:
  const CollisionModel& model_;
  KinematicChain chain_;
  SelfCollisionOptions options_;
  std::vector<LinkIndexPair> pairs_;
};

}  // namespace reuleaux
