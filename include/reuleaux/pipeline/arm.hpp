// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// An arm ready to work with: the loaded robot, its kinematic chain, the IK solver, and (when
/// asked for) the collision model, the allowed-collision matrix and the self-collision check.
/// An Arm owns all of them, so its parts refer to each other safely; it is immutable and shared
/// (std::shared_ptr<const Arm>) by every thread and every call that uses it.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace reuleaux::pipeline {

struct ArmOptions {
  /// IK solver: "auto" (closed form when the chain fits one, else numeric), "ur", "opw",
  /// "numeric" or "ikfast:LIBRARY".
  std::string ik = "auto";
  IkSolverOptions ik_options;
  bool self_collision = true;  ///< check self-collision of IK solutions
  /// Build the collision model even without the self-collision check (for scene checks and the
  /// robot-body voxel filter). Implied by self_collision.
  bool collision_model = false;
  /// Build the collision model only where the robot-body voxel filter has bodies to test (links
  /// the chain does not move, beside its base: body_filter_links); a lone arm then loads no
  /// mesh. For map builds without the self-collision check.
  bool body_filter_model = false;
  /// Cover the collision model's meshes by convex pieces too (the checkers' fast path, see
  /// CollisionModelOptions::convex_hulls). Needed for fast self- and scene checks, not by the
  /// robot-body voxel filter, which tests the meshes themselves.
  bool convex_pieces = true;
  /// Without an SRDF or a matrix file: skip the pairs the robot's self-collision analysis finds
  /// adjacent, in collision by default, always or never in collision (automatic_acm, kept in
  /// acm_cache_dir when it is not empty), instead of checking every pair but adjacent links.
  bool automatic_acm = false;
  std::filesystem::path acm_cache_dir;
};

class Arm {
 public:
  /// Builds the chain chosen in `robot`, the solver and the collision parts. Throws
  /// reuleaux::Error (unknown solver, chain the solver does not fit, missing mesh, bad matrix
  /// file).
  Arm(std::shared_ptr<const Robot> robot, const ArmOptions& options);
  Arm(const Arm&) = delete;
  Arm& operator=(const Arm&) = delete;
  Arm(Arm&&) = delete;
  Arm& operator=(Arm&&) = delete;
  ~Arm();

  [[nodiscard]] const Robot& robot() const noexcept { return *robot_; }
  [[nodiscard]] const std::shared_ptr<const Robot>& robot_ptr() const noexcept { return robot_; }
  [[nodiscard]] const KinematicChain& chain() const noexcept { return chain_; }
  [[nodiscard]] const IkSolver& solver() const noexcept { return *solver_; }
  /// The solver as requested ("auto", ...); solver().name() says which one it is.
  [[nodiscard]] const std::string& solver_spec() const noexcept { return options_.ik; }
  [[nodiscard]] const ArmOptions& options() const noexcept { return options_; }
  /// The self-collision check, or null when it is off.
  [[nodiscard]] const SelfCollisionChecker* self_collision() const noexcept {
    return self_collision_.get();
  }
  /// The collision model, or null when it was not built.
  [[nodiscard]] const CollisionModel* collision_model() const noexcept {
    return collision_model_.get();
  }
  [[nodiscard]] const AllowedCollisionMatrix& allowed_collisions() const noexcept { return acm_; }
  /// "self" or "none", as map files record it.
  [[nodiscard]] std::string collision() const { return self_collision_ ? "self" : "none"; }
  /// For people: "self (adjacent links + SRDF pairs)", "self (matrix F)", "self (automatic
  /// matrix: ...)", "none".
  [[nodiscard]] const std::string& collision_description() const noexcept {
    return collision_description_;
  }
  /// Warnings of the automatic matrix's cache (ArmOptions::automatic_acm), for people.
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }

 private:
  std::shared_ptr<const Robot> robot_;
  ArmOptions options_;
  KinematicChain chain_;
  std::unique_ptr<IkSolver> solver_;
  std::unique_ptr<CollisionModel> collision_model_;
  AllowedCollisionMatrix acm_;
  std::string collision_description_ = "none";
  std::vector<std::string> warnings_;
  std::unique_ptr<SelfCollisionChecker> self_collision_;
};

/// Loads the robot and builds its arm.
[[nodiscard]] std::shared_ptr<const Arm> make_arm(const RobotRequest& request,
                                                  const ArmOptions& options);

/// The arm a map was built for: base, tip and tool default to the map's metadata when the
/// request does not name them. A note is added to `notes` when the robot description is not the
/// one the map was made from (its SHA-256 differs).
[[nodiscard]] std::shared_ptr<const Arm> make_arm_for_map(RobotRequest request,
                                                          const MapMetadata& map,
                                                          const ArmOptions& options,
                                                          std::vector<std::string>& notes);

}  // namespace reuleaux::pipeline
