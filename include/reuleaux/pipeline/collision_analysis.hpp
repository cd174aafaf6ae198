// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The allowed-collision matrix of a robot, as `reuleaux collision analyse` computes and writes
/// it: the SRDF's pairs taken as given, then adjacent links and the pairs that sampled
/// configurations show always, by default or never in collision.

#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/collision_analysis.hpp"

#include <filesystem>

namespace reuleaux::pipeline {

struct CollisionAnalysisRun {
  CollisionAnalysisResult result;
  std::size_t srdf_pairs = 0;  ///< pairs disabled by the SRDF before the analysis
};

/// Analyses the robot's self-collisions and, when `output` is not empty, writes the matrix
/// there (YAML, read back with --acm). Throws reuleaux::Error on missing meshes, invalid options
/// or an unwritable output.
[[nodiscard]] CollisionAnalysisRun analyse_collisions(const Robot& robot,
                                                      const CollisionAnalysisOptions& options,
                                                      const std::filesystem::path& output);

}  // namespace reuleaux::pipeline
