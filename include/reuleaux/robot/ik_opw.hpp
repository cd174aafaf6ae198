// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Closed-form IK of ortho-parallel arms with a spherical wrist (OPW).

#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include <memory>

namespace reuleaux {

/// Whether the chain has the OPW structure, and why not.
[[nodiscard]] AnalyticFit check_opw_fit(const KinematicChain& chain);

/// The closed-form solver; throws reuleaux::Error with check_opw_fit's reason when it does not fit.
[[nodiscard]] std::unique_ptr<IkSolver> make_opw_solver(const KinematicChain& chain);

}  // namespace reuleaux
