// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Choosing an IK solver for a chain from a user's specification.

#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_ikfast.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux {

/// Whether an analytic solver family fits a chain, and if not, why.
struct AnalyticFit {
  bool fits = false;
  std::string reason;  ///< why the chain does not fit (empty when it fits)
};

/// Options passed to the solver families that take them.
struct IkSolverOptions {
  NumericIkOptions numeric;
  /// Values of joint 7 the shoulder solver sweeps (see ik_shoulder.hpp); "shoulder:N" sets it.
  int shoulder_joint7_samples = 32;
  IkfastOptions ikfast;
};

/// A solver for `chain` from a specification: "auto" (the analytic family that fits, else
/// numeric), "ur", "opw", "shoulder" or "shoulder:N" (7-DOF arms with a spherical shoulder,
/// joint 7 swept over N values), "numeric" or "ikfast:PATH" (a shared library with the IKFast C
/// API).
/// Throws reuleaux::Error when the named family does not fit the chain (with the reason) or the
/// specification is unknown.
[[nodiscard]] std::unique_ptr<IkSolver> make_ik_solver(const KinematicChain& chain,
                                                       std::string_view spec,
                                                       const IkSolverOptions& options = {});

/// The family "auto" takes for `chain`: "ur", "opw" or "numeric". (The shoulder solver is never
/// taken by itself: it misses poses reached only in a narrow window of joint 7.)
[[nodiscard]] std::string auto_family(const KinematicChain& chain);

/// The analytic families and whether each fits `chain`, for reports such as `reuleaux info`.
[[nodiscard]] std::vector<std::pair<std::string, AnalyticFit>> analytic_fits(
    const KinematicChain& chain);

}  // namespace reuleaux
