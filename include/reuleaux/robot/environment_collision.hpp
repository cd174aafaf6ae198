// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Robot-versus-scene collision checks and clearance, with the chain's base at any pose in the
/// world (for base placement), and a checker combining them with the self-collision check.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/scene.hpp"
#include "reuleaux/robot/self_collision.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace reuleaux {

struct EnvironmentOptions {
  /// Exact answers from the meshes, or conservative ones from the convex pieces of robot and
  /// scene meshes. Clearance with ConvexPieces is a lower bound.
  MeshTest mesh_test = MeshTest::Exact;
  /// Bounding spheres, oriented boxes and convex pieces before the exact test.
  bool use_bounding_volumes = true;
  /// Where the chain's base stands in the world frame for is_valid().
  Pose T_world_base = Pose::Identity();
};

/// The smallest distance between the robot and the scene.
struct Clearance {
  double distance_m = std::numeric_limits<double>::infinity();  ///< 0 when in contact
  std::size_t link = 0;    ///< robot link (RobotModel::links() index) of the closest pair
  std::size_t object = 0;  ///< scene object (Scene::objects index) of the closest pair
};

class EnvironmentChecker final : public StateValidator {
 public:
  /// `model` must outlive the checker; the chain and the scene are copied. Every robot link
  /// with collision geometry is tested against every object. Throws reuleaux::Error naming the
  /// scene file and the object when an object's frame is not a robot link, or is a link that
  /// moves with the chain.
  EnvironmentChecker(const CollisionModel& model, const KinematicChain& chain, const Scene& scene,
                     const EnvironmentOptions& options = {});
  EnvironmentChecker(CollisionModel&&, const KinematicChain&, const Scene&,
                     const EnvironmentOptions& = {}) = delete;
  ~EnvironmentChecker() override;

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override;
  /// Free of the scene with the base at options.T_world_base.
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override;
  /// True when the robot at q, its base at T_world_base, touches a scene object.
  [[nodiscard]] bool in_collision(const Eigen::Ref<const JointVector>& q, const Pose& T_world_base,
                                  ValidityWorkspace& ws) const;
  /// The closest robot link / scene object pair (distance 0 when in collision; infinite for an
  /// empty scene).
  [[nodiscard]] Clearance clearance(const Eigen::Ref<const JointVector>& q,
                                    const Pose& T_world_base, ValidityWorkspace& ws) const;

 private:
  struct Data;
  const CollisionModel& model_;
  KinematicChain chain_;
  EnvironmentOptions options_;
  std::unique_ptr<Data> data_;
};

/// Self-collision and scene collision together.
class CollisionChecker final : public StateValidator {
 public:
  /// See SelfCollisionChecker and EnvironmentChecker; `model` must outlive the checker.
  CollisionChecker(const CollisionModel& model, const KinematicChain& chain,
                   const AllowedCollisionMatrix& acm, const Scene& scene,
                   const SelfCollisionOptions& self_options = {},
                   const EnvironmentOptions& environment_options = {});
  CollisionChecker(CollisionModel&&, const KinematicChain&, const AllowedCollisionMatrix&,
                   const Scene&, const SelfCollisionOptions& = {},
                   const EnvironmentOptions& = {}) = delete;

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override;
  /// Free of self-collision and of the scene, base at environment_options.T_world_base.
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override;
  /// Free of self-collision and of the scene with the base at T_world_base.
  [[nodiscard]] bool is_valid_at(const Eigen::Ref<const JointVector>& q, const Pose& T_world_base,
                                 ValidityWorkspace& ws) const;
  [[nodiscard]] const SelfCollisionChecker& self() const noexcept { return self_; }
  [[nodiscard]] const EnvironmentChecker& environment() const noexcept { return environment_; }

 private:
  SelfCollisionChecker self_;
  EnvironmentChecker environment_;
};

}  // namespace reuleaux
