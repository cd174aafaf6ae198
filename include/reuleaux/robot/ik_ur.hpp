// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Closed-form IK of the Universal Robots family (three parallel middle axes).

#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include <memory>

namespace reuleaux {

/// Whether the chain has the UR structure, and why not.
[[nodiscard]] AnalyticFit check_ur_fit(const KinematicChain& chain);

/// The closed-form solver; throws reuleaux::Error with check_ur_fit's reason when it does not fit.
[[nodiscard]] std::unique_ptr<IkSolver> make_ur_solver(const KinematicChain& chain);

}  // namespace reuleaux
