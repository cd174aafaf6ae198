// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Automatic allowed-collision analysis, as robot setup tools (MoveIt's Setup Assistant) run
/// it: every movable joint of the whole robot is sampled uniformly within its limits and each
/// link pair is classified as
///  - "Adjacent": rigidly joined, or joined by one moving joint (see adjacent_links_matrix);
///  - "Default": in collision at the default configuration (RobotModel::default_positions());
///  - "Always": in collision in at least `always_fraction` of the first `always_samples` samples;
///  - "Never": in collision in none of the `samples` samples.
/// Pairs already disabled in the matrix given as a start (e.g. from an SRDF) are not analysed.
/// "Never" is a statistical statement: more samples make it safer.

#include "reuleaux/core/chunk_distributor.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <cstdint>

namespace reuleaux {

struct CollisionAnalysisOptions {
  std::size_t samples = 10000;        ///< random configurations for "Never"
  std::size_t always_samples = 1000;  ///< configurations for "Always" (at most `samples`)
  double always_fraction = 0.95;      ///< share of those in collision to call a pair "Always"
  std::uint64_t seed = 1;             ///< the random configurations depend only on it
  std::size_t threads = 0;            ///< 0: the hardware's concurrency
  /// Exact mesh tests, or the conservative convex pieces (faster; fewer pairs found "Never").
  MeshTest mesh_test = MeshTest::Exact;
  /// Optional: shares the sampled configurations with other processes, which must analyse the
  /// same robot with the same options (see run_chunks); the result is the root's (elsewhere only
  /// the adjacent and default pairs are filled in). Must outlive the call.
  ChunkDistributor* distributor = nullptr;
};

struct CollisionAnalysisResult {
  AllowedCollisionMatrix acm;  ///< the start matrix plus every pair the analysis disabled
  std::size_t adjacent = 0;    ///< pairs disabled for each reason by this analysis
  std::size_t default_state = 0;
  std::size_t always = 0;
  std::size_t never = 0;
  std::size_t checked = 0;  ///< pairs left enabled
};

/// Runs the analysis. The result does not depend on `threads` (nor on the processes sharing it).
/// Throws reuleaux::Error when `start` was made for another robot or the options are out of range.
[[nodiscard]] CollisionAnalysisResult analyse_self_collisions(
    const RobotModel& model, const CollisionModel& collision, const AllowedCollisionMatrix& start,
    const CollisionAnalysisOptions& options = {});

}  // namespace reuleaux
