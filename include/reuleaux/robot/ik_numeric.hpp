// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Numeric IK for any serial chain (any number of revolute, continuous and prismatic joints).
///
/// Damped least squares (Levenberg-Marquardt) on the 6-D pose error, with the rotation error
/// taken as the so(3) logarithm of R_target R(q)^T, weighted against the position error by a
/// length (`rotation_weight_m`). Every step is projected back into the joint limits (continuous
/// joints wrap to [-pi, pi]); a joint that sits at a limit and that a step would push further
/// out is held there and the step is solved again for the other joints (an active set), so
/// poses whose configurations have joints at their limits converge as well as interior ones.
/// When an attempt stalls (at a limit, a singularity or a local minimum) the solver restarts
/// from the next seed of a deterministic sequence: the mid-range configuration first, then
/// uniform random configurations drawn from `seed`. Converged configurations are de-duplicated
/// (append_solution) and the search stops once `max_solutions` distinct solutions are found or
/// the iteration budget is spent.
///
/// The budget counts iterations, not wall-clock time, so a query gives the same answer on any
/// machine and under any load. A target farther from the first joint's axis point than the
/// chain can reach is rejected at once (IkStatus::OutOfReach); the reach bound is computed at
/// construction by sampling the forward kinematics and refining the farthest samples, and never
/// exceeds the chain's structural bound. When no attempt converges the status is
/// IkStatus::NotConverged: the pose may still be reachable.

#include "reuleaux/robot/ik.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>

namespace reuleaux {

struct NumericIkOptions {
  std::uint64_t seed = 0;  ///< seeds the deterministic restarts
  /// A configuration is a solution when its tool position is within this distance (m) of the
  /// target...
  double position_tolerance_m = 1e-6;
  /// ...and its tool orientation within this angle (rad).
  double orientation_tolerance_rad = 1e-6;
  /// Length (m) that converts rotation error (rad) into the cost: 1 rad of rotation error
  /// weighs as much as this many metres of position error. 0 picks one from the chain: a
  /// quarter of its reach bound, at least 0.1 m.
  double rotation_weight_m = 0.0;
  /// Largest number of distinct solutions returned (their 2 pi equivalents count). The search
  /// stops as soon as this many are found; raise it to explore a redundant arm's self-motion
  /// or a 6-DOF arm's several branches.
  std::size_t max_solutions = 1;
  /// Iterations of one attempt before it restarts from the next seed.
  int max_iterations_per_attempt = 60;
  /// Largest number of attempts (seeds) per query.
  int max_attempts = 500;
  /// Iterations over all attempts of one query (each iteration is one forward kinematics
  /// evaluation); the deterministic time budget.
  int iteration_budget = 2000;
  /// Initial Levenberg-Marquardt damping, relative to the largest diagonal entry of J^T W J.
  double initial_damping = 1e-3;
  /// An attempt stalls, and restarts, when ten accepted steps in a row each reduce the cost
  /// by less than this fraction.
  double stall_ratio = 0.05;
  /// Largest joint step (rad or m) per iteration; longer steps are scaled down.
  double max_step = 0.75;
  /// Two converged configurations closer than this (max-norm, rad or m; revolute joints
  /// compared modulo 2 pi) are the same solution.
  double distinct_tolerance = 1e-4;
  /// Forward-kinematics samples drawn at construction to bound the reach (0: use only the
  /// structural bound, the sum of the chain's offsets).
  int reach_samples = 4000;
  /// Relative safety margin added to the sampled reach bound.
  double reach_margin = 0.02;
};

/// A numeric solver for `chain` (copied; the solver does not refer to it afterwards).
/// Throws reuleaux::Error naming the option and its value when an option is out of range
/// (tolerances, weight and margin must be >= 0 and tolerances > 0; counts >= 1, except
/// reach_samples >= 0).
[[nodiscard]] std::unique_ptr<IkSolver> make_numeric_solver(const KinematicChain& chain,
                                                            const NumericIkOptions& options = {});

/// The reach bound used by numeric solvers of `chain`: the largest distance (m) from the first
/// joint's origin (in the base frame, at q = 0) to the tool position, over all joint
/// positions within limits, bounded from above. Positions farther than this are OutOfReach.
[[nodiscard]] double numeric_reach_bound(const KinematicChain& chain,
                                         const NumericIkOptions& options = {});

}  // namespace reuleaux
