// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Numeric IK for any chain.

#include "reuleaux/robot/ik.hpp"

#include <cstdint>
#include <memory>

namespace reuleaux {

struct NumericIkOptions {
  std::uint64_t seed = 0;  ///< seeds the deterministic restarts
};

[[nodiscard]] std::unique_ptr<IkSolver> make_numeric_solver(const KinematicChain& chain,
                                                            const NumericIkOptions& options = {});

}  // namespace reuleaux
