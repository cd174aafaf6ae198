// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// IK from a shared library built from an IKFast-generated solver (its standard C API).

#include "reuleaux/robot/ik.hpp"

#include <filesystem>
#include <memory>

namespace reuleaux {

[[nodiscard]] std::unique_ptr<IkSolver> make_ikfast_solver(const KinematicChain& chain,
                                                           const std::filesystem::path& library);

}  // namespace reuleaux
