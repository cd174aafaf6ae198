// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A check of a joint configuration beyond its joint limits (self-collision, collision with the
/// environment, ...). Built once and immutable; `is_valid` is const and thread-safe given one
/// ValidityWorkspace per thread, made by the same checker.

#include "reuleaux/core/types.hpp"

#include <memory>

namespace reuleaux {

class KinematicChain;
struct KinematicsWorkspace;

/// Per-thread scratch of a StateValidator; each validator defines its own.
class ValidityWorkspace {
 public:
  ValidityWorkspace() = default;
  ValidityWorkspace(const ValidityWorkspace&) = delete;
  ValidityWorkspace& operator=(const ValidityWorkspace&) = delete;
  ValidityWorkspace(ValidityWorkspace&&) = delete;
  ValidityWorkspace& operator=(ValidityWorkspace&&) = delete;
  virtual ~ValidityWorkspace() = default;
};

class StateValidator {
 public:
  StateValidator() = default;
  StateValidator(const StateValidator&) = delete;
  StateValidator& operator=(const StateValidator&) = delete;
  StateValidator(StateValidator&&) = delete;
  StateValidator& operator=(StateValidator&&) = delete;
  virtual ~StateValidator() = default;

  [[nodiscard]] virtual std::unique_ptr<ValidityWorkspace> make_workspace() const = 0;
  /// True when the chain configuration q (ordered as the chain's joint_names()) is acceptable,
  /// e.g. free of collisions. `ws` must come from this validator's make_workspace().
  [[nodiscard]] virtual bool is_valid(const Eigen::Ref<const JointVector>& q,
                                      ValidityWorkspace& ws) const = 0;
  /// The forward kinematics of `chain_of_check()` that the last is_valid() call on `ws`
  /// computed for its configuration (joint frames and tool pose), so that a caller need not
  /// compute them again; null when this validator does not compute them.
  [[nodiscard]] virtual const KinematicsWorkspace* checked_kinematics(
      const ValidityWorkspace& /*ws*/) const noexcept {
    return nullptr;
  }
  /// The chain of checked_kinematics() (null with it).
  [[nodiscard]] virtual const KinematicChain* chain_of_check() const noexcept { return nullptr; }
};

}  // namespace reuleaux
