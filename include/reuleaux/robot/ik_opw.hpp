// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Closed-form IK of ortho-parallel arms with a spherical wrist (OPW: KUKA KR, ABB IRB, Fanuc,
/// Motoman MH, Staeubli ...), after Brandstoetter, Angerer and Hofbaur, "An analytical solution
/// of the inverse kinematics problem of industrial serial manipulators with an ortho-parallel
/// basis and a spherical wrist" (Austrian Robotics Workshop 2014).
///
/// The model (model frame m, flange frame f), with model angles t_i = s_i q_i - o_i, zero pose
/// pointing straight up:
///   T_m_f = Rz(t1) Txyz(a1, b, c1) Ry(t2) Tz(c2) Ry(t3) Txz(a2, c3) Rz(t4) Ry(t5) Rz(t6) Tz(c4)
/// Parameter names and conventions follow the paper and opw_kinematics.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_analytic.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include <array>
#include <memory>

namespace reuleaux {

/// Lengths (m), joint offsets (rad) and sign corrections of the OPW model: the model angle of
/// joint i is t_i = sign_corrections[i] * q_i - offsets[i].
struct OpwParameters {
  double a1 = 0.0;  ///< axis 1 to axis 2, along the arm
  double a2 = 0.0;  ///< elbow offset perpendicular to the forearm
  double b = 0.0;   ///< lateral offset along axis 2
  double c1 = 0.0;  ///< base to axis 2, along axis 1
  double c2 = 0.0;  ///< axis 2 to axis 3 (upper arm)
  double c3 = 0.0;  ///< axis 3 to the wrist centre, along the forearm
  double c4 = 0.0;  ///< wrist centre to the flange
  std::array<double, 6> offsets{};
  std::array<int, 6> sign_corrections{1, 1, 1, 1, 1, 1};
};

/// A chain expressed through the OPW model: T_base_tool(q) = T_base_model * opw_forward(q) *
/// T_flange_tool.
struct OpwModel {
  OpwParameters parameters;
  Pose T_base_model = Pose::Identity();   ///< model frame in the chain's base frame
  Pose T_flange_tool = Pose::Identity();  ///< the chain's tool frame in the model flange frame
  /// Largest difference (m or rad) between the chain's forward kinematics and the model's over
  /// the configurations checked at extraction.
  double fit_error = 0.0;
};

/// Result of fitting the OPW model to a chain.
struct OpwExtraction {
  AnalyticFit fit;
  OpwModel model;  ///< meaningful only when fit.fits
};

/// Identifies the OPW structure from the chain's joint axes at q = 0 and computes the
/// parameters, offsets and the base and tool corrections; then checks that the model reproduces
/// the chain's forward kinematics to 1e-9 (m and rad) at several configurations. The extraction
/// makes c1, c2, c3, c4 and a1 >= 0 where the geometry allows. Never throws for a chain that
/// does not fit: fit.reason says why.
[[nodiscard]] OpwExtraction extract_opw_model(const KinematicChain& chain);

/// Flange pose in the OPW model frame for joint values q (robot convention).
[[nodiscard]] Pose opw_forward(const OpwParameters& p, const std::array<double, 6>& q) noexcept;

/// All closed-form solutions (up to 8) for the flange pose `T_model_flange` in the model frame.
/// `T_model_flange.linear()` must be a rotation. Solutions are not filtered by limits. Branches
/// whose square-root or arc-cosine arguments miss their domain by at most `domain_slack` are
/// kept, rounded onto the domain and flagged degenerate.
void opw_inverse(const OpwParameters& p, const Pose& T_model_flange, AnalyticSolutions& out,
                 double domain_slack = kAnalyticDomainSlack) noexcept;

/// Whether the chain has the OPW structure, and why not.
[[nodiscard]] AnalyticFit check_opw_fit(const KinematicChain& chain);

/// The closed-form solver; throws reuleaux::Error with check_opw_fit's reason when it does not
/// fit. Solutions and statuses as for make_ur_solver.
[[nodiscard]] std::unique_ptr<IkSolver> make_opw_solver(const KinematicChain& chain);

}  // namespace reuleaux
