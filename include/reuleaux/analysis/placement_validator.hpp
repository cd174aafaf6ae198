// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A check of the robot placed at a base pose with a joint configuration: collision with the
/// scene (the robot at that base, its arm reaching a task), self-collision, or any other
/// condition. Built once and immutable; `is_valid` is const and thread-safe given one
/// ValidityWorkspace per thread, made by the same validator.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <memory>

namespace reuleaux {

class PlacementValidator {
 public:
  PlacementValidator() = default;
  PlacementValidator(const PlacementValidator&) = delete;
  PlacementValidator& operator=(const PlacementValidator&) = delete;
  PlacementValidator(PlacementValidator&&) = delete;
  PlacementValidator& operator=(PlacementValidator&&) = delete;
  virtual ~PlacementValidator() = default;

  [[nodiscard]] virtual std::unique_ptr<ValidityWorkspace> make_workspace() const = 0;
  /// True when the robot whose placed base frame is at `T_world_base` (the frame a
  /// PlacementProblem positions: the chain base, or the robot root for a whole robot), with the
  /// chain at q (ordered as the chain's joint_names()), is acceptable. `ws` must come from this
  /// validator's make_workspace().
  [[nodiscard]] virtual bool is_valid(const Pose& T_world_base,
                                      const Eigen::Ref<const JointVector>& q,
                                      ValidityWorkspace& ws) const = 0;
};

/// A PlacementValidator from a StateValidator that does not depend on where the robot stands
/// (self-collision): the base pose is ignored. Holds a reference; `state` must outlive it.
class StatePlacementValidator final : public PlacementValidator {
 public:
  explicit StatePlacementValidator(const StateValidator& state) noexcept : state_(state) {}

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override {
    return state_.make_workspace();
  }
  [[nodiscard]] bool is_valid(const Pose& /*T_world_base*/, const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override {
    return state_.is_valid(q, ws);
  }

 private:
  const StateValidator& state_;
};

}  // namespace reuleaux
