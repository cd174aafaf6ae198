// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// IK from a shared library built from an IKFast-generated solver (OpenRAVE's ikfast.py output
/// compiled with IKFAST_CLIBRARY and IKFAST_NO_MAIN), loaded at run time through its standard
/// C API: ComputeIk, ComputeFk, GetNumFreeParameters, GetFreeParameters (or GetFreeIndices),
/// GetNumJoints, GetIkRealSize, GetIkFastVersion, GetIkType.
///
/// Frames: the library must solve for the same base -> tip links as the chain (the IKFast
/// "manipulator" generated with the chain's base link and tip link). The chain's tool offset is
/// applied here: a tool target is turned into a tip target before ComputeIk. At construction
/// the library's ComputeFk is compared with the chain's forward kinematics, so a library built
/// for other frames or another robot is refused with a message.
///
/// Supported: 6-D transform solvers (IkType Transform6D) with IkReal = double, in both solution
/// layouts IKFast has used (version 61 and the 0x1000004x versions). Free parameters (chains
/// with more than six joints) are sampled on an even grid within their limits; solutions that
/// IKFast reports with free joints of their own (aligned axes) are sampled the same way.

#include "reuleaux/robot/ik.hpp"

#include <filesystem>
#include <memory>

namespace reuleaux {

struct IkfastOptions {
  /// Values per free parameter, evenly spaced over its limits (both ends included when > 1);
  /// also the number of values tried for a solution's own free joints.
  int free_joint_samples = 16;
  /// Solutions whose tool pose (by the chain's forward kinematics) misses the target by more
  /// than this (m, and rad) are dropped; also the tolerance of the construction-time FK check.
  double tolerance = 1e-6;
};

/// An IkSolver for `chain` that calls the IKFast solver in `library`. Throws reuleaux::Error
/// naming the file (and the symbol or value) when the file is missing, is not a loadable shared
/// library, lacks a required symbol, has a joint count other than chain.dof(), uses another
/// real type or IK type, or computes forward kinematics that differ from the chain's.
/// exhaustive() is true when the library has no free parameters; then an empty answer has
/// status NoSolution, else NotConverged.
[[nodiscard]] std::unique_ptr<IkSolver> make_ikfast_solver(const KinematicChain& chain,
                                                           const std::filesystem::path& library,
                                                           const IkfastOptions& options = {});

}  // namespace reuleaux
