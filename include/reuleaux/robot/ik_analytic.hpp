// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Types shared by the closed-form (analytic) IK families, UR and OPW.

#include <array>
#include <cstddef>

namespace reuleaux {

/// Default slack of the closed forms' domains (see ur_inverse, opw_inverse).
inline constexpr double kAnalyticDomainSlack = 1e-10;
/// A branch is near-singular when the sine of its shoulder, elbow or wrist angle (or, for OPW,
/// the wrist centre's distance in m from the shoulder singularity) is below this.
inline constexpr double kNearSingular = 1e-3;

/// Raw output of a closed-form 6R solver: up to 8 joint vectors in the robot's joint
/// convention (sign corrections and offsets applied), neither wrapped into a range nor
/// filtered by joint limits.
struct AnalyticSolutions {
  static constexpr std::size_t kMaxSolutions = 8;
  std::array<std::array<double, 6>, kMaxSolutions> q{};
  /// True where the solution came from a clamped, singular or near-singular branch (a square
  /// root or arc cosine argument rounded onto its domain, a wrist singularity where one of the
  /// coupled angles was chosen, or a sine below kNearSingular). Callers should check such
  /// solutions with forward kinematics.
  std::array<bool, kMaxSolutions> degenerate{};
  std::size_t count = 0;
  /// False when no arm branch reaches the wrist point at all (the target is out of reach
  /// regardless of orientation and joint limits).
  bool reachable = false;
};

}  // namespace reuleaux
