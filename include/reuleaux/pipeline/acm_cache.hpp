// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The allowed-collision matrix of a robot given without an SRDF or a matrix file: the pairs
/// `reuleaux collision analyse` disables (adjacent, in collision by default, always or never in
/// collision), computed once per robot description and kept in a cache folder, so that map
/// builds and placements do not pay for pairs that cannot collide.
///
/// The cache file is named by a SHA-256 key over what the analysis depends on: the robot
/// description's text, the bytes of every collision mesh it uses (with its scale), and the
/// analysis options. Changing any of them gives another key, never a stale matrix.

#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_analysis.hpp"
#include "reuleaux/robot/collision_model.hpp"

#include <filesystem>
#include <string>

namespace reuleaux::pipeline {

struct AutomaticAcm {
  AllowedCollisionMatrix acm;
  std::filesystem::path file;      ///< the cache file (read or written); empty when not cached
  bool from_cache = false;         ///< read from `file` rather than computed now
  std::size_t analysed_pairs = 0;  ///< pairs the analysis disabled beyond adjacent links
  double seconds = 0.0;            ///< time spent computing it (0 when read)
  /// Why the cache could not be used (unreadable or unwritable file); empty when it was.
  std::string warning;
};

/// The key of the robot's automatic matrix (64 hex digits), see the file comment.
[[nodiscard]] std::string automatic_acm_key(const Robot& robot,
                                            const CollisionAnalysisOptions& options);

/// The robot's automatic matrix: read from `cache_dir` when a file of its key is there and
/// reads back for this robot, else computed (analyse_self_collisions from adjacent links) and
/// written there atomically. An empty `cache_dir` computes without caching. A cache that
/// cannot be read or written is not an error: the matrix is computed and `warning` says why.
/// Throws reuleaux::Error as analyse_self_collisions does.
[[nodiscard]] AutomaticAcm automatic_acm(const Robot& robot, const CollisionModel& collision,
                                         const std::filesystem::path& cache_dir,
                                         const CollisionAnalysisOptions& options = {});

/// The user's cache folder for Reuleaux from the environment: $REULEAUX_CACHE_DIR, else
/// $XDG_CACHE_HOME/reuleaux, else $HOME/.cache/reuleaux; empty when none is set.
[[nodiscard]] std::filesystem::path default_cache_dir();

}  // namespace reuleaux::pipeline
