// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Closed-form IK of the Universal Robots family: six revolute joints, axes 2, 3 and 4 parallel,
/// axis 1 perpendicular to and intersecting axis 2, axis 5 perpendicular to and intersecting
/// axis 4, axis 6 perpendicular to and intersecting axis 5 (UR3/5/10/16, e-Series and clones).
///
/// The model ("UR model frame" m, flange frame f), with model angles t_i = s_i q_i - o_i:
///   T_m_f = Rz(t1) Tz(d1) Rx(e1) Ry(t2) Tx(a2) Ry(t3) Tx(a3) Ry(t4) Ty(d4) Rx(e4) Rz(t5) Tz(d5)
///           Rx(e5) Ry(t6) Ty(d6)
/// The tilts e1, e4, e5 are the deviations of the three right angles from pi/2: zero on an ideal
/// UR, about 1e-10 rad in descriptions that round pi/2 to 1.570796327, 3.7e-6 rad with 1.5708.
/// The closed form includes them, so such descriptions are solved exactly, without iterative
/// refinement; the extraction accepts tilts up to 1e-4 rad.
/// The lengths have the meaning of the published UR DH parameters (d1 shoulder height, a2 upper
/// arm, a3 forearm, d4 shoulder-to-wrist lateral offset, d5 and d6 the wrist offsets); the
/// extraction below makes a2, a3 >= 0 and d1, d4, d5, d6 >= 0 where the geometry allows, so
/// the signs can differ from a DH table whose zero pose points the other way.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_analytic.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include <array>
#include <memory>

namespace reuleaux {

/// Lengths (m) of the UR model, joint offsets (rad) and sign corrections: the model angle of
/// joint i is t_i = sign_corrections[i] * q_i - offsets[i] (the opw_kinematics convention).
struct UrParameters {
  double d1 = 0.0;
  double a2 = 0.0;
  double a3 = 0.0;
  double d4 = 0.0;
  double d5 = 0.0;
  double d6 = 0.0;
  /// Deviation (rad) from a right angle between axis 1 and the parallel axes 2-4.
  double tilt1 = 0.0;
  /// Deviation (rad) from a right angle between the parallel axes and axis 5.
  double tilt4 = 0.0;
  /// Deviation (rad) from a right angle between axes 5 and 6.
  double tilt5 = 0.0;
  std::array<double, 6> offsets{};
  std::array<int, 6> sign_corrections{1, 1, 1, 1, 1, 1};
};

/// A chain expressed through the UR model: T_base_tool(q) = T_base_model * ur_forward(q) *
/// T_flange_tool.
struct UrModel {
  UrParameters parameters;
  Pose T_base_model = Pose::Identity();   ///< model frame in the chain's base frame
  Pose T_flange_tool = Pose::Identity();  ///< the chain's tool frame in the model flange frame
  /// Largest difference (m or rad) between the chain's forward kinematics and the model's over
  /// the configurations checked at extraction (rounding in the URDF shows up here).
  double fit_error = 0.0;
};

/// Result of fitting the UR model to a chain.
struct UrExtraction {
  AnalyticFit fit;
  UrModel model;  ///< meaningful only when fit.fits
};

/// Identifies the UR structure from the chain's joint axes at q = 0 and computes the parameters,
/// offsets and the base and tool corrections; then checks that the model reproduces the chain's
/// forward kinematics to 1e-9 (m and rad) at several configurations. Never throws for a chain
/// that does not fit: fit.reason says why.
[[nodiscard]] UrExtraction extract_ur_model(const KinematicChain& chain);

/// Flange pose in the UR model frame for joint values q (robot convention).
[[nodiscard]] Pose ur_forward(const UrParameters& p, const std::array<double, 6>& q) noexcept;

/// All closed-form solutions (up to 8) for the flange pose `T_model_flange` in the model frame.
/// `T_model_flange.linear()` must be a rotation. Solutions are not filtered by limits. Branches
/// whose square-root or arc-cosine arguments miss their domain by at most `domain_slack` are
/// kept, rounded onto the domain and flagged degenerate.
void ur_inverse(const UrParameters& p, const Pose& T_model_flange, AnalyticSolutions& out,
                double domain_slack = kAnalyticDomainSlack) noexcept;

/// Whether the chain has the UR structure, and why not.
[[nodiscard]] AnalyticFit check_ur_fit(const KinematicChain& chain);

/// The closed-form solver; throws reuleaux::Error with check_ur_fit's reason when it does not
/// fit. Solutions are every closed-form branch within the limits with their 2 pi equivalents;
/// each satisfies the chain's forward kinematics (checked where a branch was degenerate, and
/// refined by Newton steps when the chain fits only to rounding). Status: Solved, NoSolution,
/// or OutOfReach when no arm branch reaches the wrist point.
[[nodiscard]] std::unique_ptr<IkSolver> make_ur_solver(const KinematicChain& chain);

}  // namespace reuleaux
