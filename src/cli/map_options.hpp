// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Pieces shared by the `reuleaux map ...` subcommands: the build options, a build with progress
// on the terminal and clean interruption, and the D histogram text.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/pipeline/map_build.hpp"

#include "options.hpp"
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace reuleaux::cli {

/// Options of a map build (`map create`, `map capability ROBOT.urdf`).
struct MapBuildArgs {
  RobotArgs robot;
  SolverArgs solver;
  double resolution_m = 0.08;
  double radius_m = 0.0;
  bool ball = false;
  std::string grid = "centred";
  std::string samples = "reuleaux50";
  std::size_t threads = 0;
  bool resume = false;
  bool all_solutions = false;
  double max_memory_gib = 8.0;
  double checkpoint_interval_s = 30.0;
  std::size_t chunk_voxels = 32;
  int ik_budget = pipeline::MapBuildRequest{}.numeric_ik_budget;  ///< numeric IK, per pose
  /// Evaluate the new map on this many uniform and fk poses before it is written (map create
  /// --evaluate; 0: no evaluation).
  std::size_t evaluate = 0;
};

/// Adds the robot (positional or --robot), the chain, solver and build options to `app`.
void add_map_build_options(CLI::App& app, MapBuildArgs& args);

/// Builds the map described by `args` and writes it to `output` (unless `write` is false: the
/// caller writes something derived from it), with a progress bar on a terminal and Ctrl-C
/// leaving a checkpoint next to `output`. Prints "ranks: N, threads: T" on standard output.
/// Returns nothing when interrupted. With `distributor`, the build is shared with the other
/// processes of a job: only the root gets the map, and Ctrl-C is left to the launcher (a killed
/// job resumes from its last checkpoint).
[[nodiscard]] std::optional<ReachabilityMap> build_map(
    const MapBuildArgs& args, const std::string& output, bool write = true,
    pipeline::WorkDistributor* distributor = nullptr);

/// "work: 24389 voxels x 50 poses = 1.22 M poses, about 4.1 s on 2 threads, at most 112 MiB".
[[nodiscard]] std::string work_text(const pipeline::MapBuildPlanSummary& summary,
                                    bool all_solutions);

/// Prints one pose set of an evaluation on stdout: its confusion counts, accuracy, precision,
/// recall and false-positive rate with their Wilson 95 % intervals, under `title`.
void print_evaluation_set(const std::string& title, const ConfusionCounts& counts);

/// The title of a recorded pose set ("uniform" or "fk") in print_evaluation_set.
[[nodiscard]] std::string evaluation_set_title(const std::string& pose_set);

/// "red (D < 20)  12  3.1%" lines of the D histogram of a map.
[[nodiscard]] std::string histogram_text(const ReachabilityMap& map);

/// The evaluations recorded in a new map (one block per pose set) and a warning for each set
/// whose precision or recall is below 0.9; nothing when there are none.
void print_recorded_evaluations(const std::vector<MapEvaluationRecord>& records);

}  // namespace reuleaux::cli
