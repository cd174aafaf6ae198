// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// IK of 7-DOF arms with a spherical shoulder: the axes of joints 1, 2 and 3 meet in one point
/// (the shoulder) and the axes of joints 5 and 6 meet in another (the wrist), as on the Franka
/// Panda and the KUKA LBR iiwa. Joint 7 is the free parameter. It is swept over its limits, and
/// for each of its values the other six joints follow in closed form, from the chain's screw
/// axes at q = 0 (the subproblems of Paden and Kahan):
///   - joint 4 (the elbow) from the distance between the shoulder and the wrist, which only the
///     elbow changes;
///   - joints 5 and 6 from where they must carry the shoulder point, seen from the wrist;
///   - joints 1, 2 and 3 from the rotation about the shoulder that is left.
/// Each value of joint 7 gives up to eight solutions. The answer is as complete as the sweep is
/// fine: a pose reached only within a window of joint 7 narrower than the sweep's step can be
/// missed, so the solver is not exhaustive(), but each solve costs a fixed, small amount of
/// work (closed_form()).

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include <array>
#include <cstddef>
#include <memory>

namespace reuleaux {

/// The chain's joint axes at q = 0, as lines in its base frame.
struct ShoulderModel {
  std::array<Vector3, 7> direction{};        ///< unit directions (the joint's sign applied)
  std::array<Vector3, 7> point{};            ///< a point on each axis
  Vector3 shoulder = Vector3::Zero();        ///< where the axes of joints 1, 2 and 3 meet
  Vector3 wrist = Vector3::Zero();           ///< where the axes of joints 5 and 6 meet
  Pose T_base_tool_zero = Pose::Identity();  ///< the tool pose at q = 0
};

/// Result of fitting the model to a chain.
struct ShoulderExtraction {
  AnalyticFit fit;
  ShoulderModel model;  ///< meaningful only when fit.fits
};

/// Finds the shoulder and the wrist from the chain's axes at q = 0. Never throws for a chain
/// that does not fit: fit.reason names the joints and the distance or angle that fails.
[[nodiscard]] ShoulderExtraction extract_shoulder_model(const KinematicChain& chain);

/// Whether the chain has the structure, and why not.
[[nodiscard]] AnalyticFit check_shoulder_fit(const KinematicChain& chain);

/// Raw solutions for one value of joint 7: neither wrapped into a range nor filtered by limits.
struct ShoulderSolutions {
  static constexpr std::size_t kMaxSolutions = 8;
  std::array<std::array<double, 7>, kMaxSolutions> q{};
  std::size_t count = 0;
};

/// Joint limits (rad) that prune the closed form's branches.
struct ShoulderLimits {
  std::array<double, 7> lower{};
  std::array<double, 7> upper{};
};

/// The closed form for the tool pose `T_base_tool` with joint 7 at `q7`. With `limits`, a branch
/// is dropped as soon as one of its angles has no 2 pi equivalent within them; without, every
/// branch is kept. A subproblem whose domain is missed by at most `domain_slack` (a squared
/// length in m^2, or a cosine) is rounded onto it. The solutions are exact for the model but
/// not wrapped into a range; callers check them with forward kinematics.
void shoulder_inverse(const ShoulderModel& model, const Pose& T_base_tool, double q7,
                      ShoulderSolutions& out, const ShoulderLimits* limits = nullptr,
                      double domain_slack = 1e-10) noexcept;

/// The solver. Throws reuleaux::Error with check_shoulder_fit's reason when the chain does not
/// fit, or when `joint7_samples` < 1. Joint 7 takes `joint7_samples` values evenly spaced over
/// its limits (both ends included; one value: the middle). Each solution is checked by forward
/// kinematics (refined by Newton steps when needed) to 1e-9 m and rad. An empty answer has
/// status NotConverged: a pose may be reached between two values of joint 7.
[[nodiscard]] std::unique_ptr<IkSolver> make_shoulder_solver(const KinematicChain& chain,
                                                             int joint7_samples = 32);

}  // namespace reuleaux
