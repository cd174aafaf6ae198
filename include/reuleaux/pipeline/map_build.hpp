// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Building a reachability map of an arm, end to end: the plan (voxels, poses per sphere, the
/// robot-body voxel filter), IK with limits and self-collision on every pose, checkpoints and
/// resume, cancellation, progress, the map's metadata, an optional evaluation of the new map
/// against exact IK, and writing the file. Before the work starts the build says its size, a
/// bound on its memory and an estimate of its time (MapBuildPlanSummary, also available on its
/// own from estimate_map_build).

#include "reuleaux/analysis/map_evaluation.hpp"
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/map_build.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/work_distributor.hpp"

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace reuleaux::pipeline {

/// The version written into files and checkpoint fingerprints.
inline constexpr const char* kToolVersion = "reuleaux 0.1.0";

struct MapBuildRequest {
  double resolution_m = 0.08;  ///< voxel edge = sphere radius (m)
  /// Half-width of the cube, or radius of the ball, around the chain base (m); 0: the tool's
  /// reach (workspace_reach: sampled, with a safety margin) plus one voxel.
  double radius_m = 0.0;
  RegionShape shape = RegionShape::Cube;
  bool reuleaux_lattice = false;        ///< the original tool's lattice instead of centred voxels
  std::string sampling = "reuleaux50";  ///< reuleaux50 or fibonacci:N[,rotations=K]
  std::size_t chunk_voxels = 32;        ///< voxels per unit of work and of checkpointing
  /// Drop voxels inside the robot's own body outside the arm (needs the arm's collision model;
  /// skipped when the arm has none).
  bool body_filter = true;
  std::uint64_t max_memory_bytes = std::uint64_t{8} << 30U;  ///< refuse larger builds
  std::size_t threads = 0;                                   ///< 0: all cores
  bool store_all_solutions = false;  ///< every valid solution of every pose, not the best only
  /// Where the finished map is written (HDF5); empty: not written. Checked writable before the
  /// build starts.
  std::filesystem::path output;
  /// Checkpoint file; empty: `output` + ".checkpoint" when there is an output, else none.
  std::filesystem::path checkpoint;
  bool resume = false;  ///< continue from the checkpoint (an existing one is refused otherwise)
  double checkpoint_interval_s = 30.0;
  /// Poses of the timed sample behind MapBuildPlanSummary::estimated_seconds (0: no estimate).
  std::size_t estimate_poses = 300;
  /// After the build: evaluate the new map against exact IK on this many uniform and as many
  /// forward-kinematics poses (evaluate_map) and record the result in its metadata (and so in
  /// the file); 0: no evaluation. In a shared build the root evaluates alone.
  std::size_t evaluate_poses = 0;
  std::uint64_t evaluation_seed = 1;  ///< the evaluation's random seed
  /// Iterations a numeric IK solver spends on one pose of the build (its iteration_budget;
  /// closed-form solvers ignore it). Below the solver's default of 2000: most sampled poses
  /// are unreachable and spend the whole budget, while reachable ones converge within a few
  /// hundred. On the Panda's 0.08 m map 500 iterations find 99.95 % of the reachable poses
  /// 2000 find, in a quarter of the time (BENCHMARKS.md). The exact answers of the evaluation
  /// keep the arm's solver.
  int numeric_ik_budget = 500;
};

/// What a build is about to do, announced before it starts.
struct MapBuildPlanSummary {
  std::size_t voxels = 0;           ///< voxels sampled
  std::size_t excluded_voxels = 0;  ///< dropped by the body filter
  std::size_t poses_per_voxel = 0;
  /// voxels x poses_per_voxel: the poses the build samples (MapBuildResult::poses_sampled).
  std::uint64_t poses = 0;
  std::uint64_t poses_to_do = 0;  ///< of them, those not done yet (all but on a resume)
  /// An upper bound on the memory (bytes) of the build and its map (estimate_build_memory; with
  /// store_all_solutions, the solutions beyond the best one of each pose come on top).
  std::uint64_t estimated_bytes = 0;
  /// About how long the poses to do take on processes' threads (s): a timed sample of
  /// MapBuildRequest::estimate_poses of them, spread over the plan, scaled up; 0 without one.
  double estimated_seconds = 0.0;
  std::size_t timed_poses = 0;  ///< poses in that sample
  std::string region;
  double radius_m = 0.0;  ///< half-width of the cube or radius of the ball (m)
  /// The tool's reach (m) the radius came from (radius = reach + one voxel) when the request
  /// left the radius at 0; else 0.
  double reach_m = 0.0;
  double resolution_m = 0.0;
  std::string solver;     ///< solver name
  std::string collision;  ///< "self" or "none"
  std::size_t chunks_total = 0;
  std::size_t chunks_done = 0;  ///< already done (resume)
  ProcessLayout processes;      ///< the processes and threads sharing the build
};

/// Optional observers of a build, called from the calling thread, and the processes it is
/// shared with.
struct MapBuildHooks {
  std::function<void(const MapBuildPlanSummary&)> on_start;
  std::function<void(const BuildProgress&)> on_progress;
  std::function<void(const std::string&)> on_note;  ///< "resuming ...", warnings
  const std::atomic<bool>* cancel = nullptr;        ///< set to stop (a checkpoint is kept)
  /// Optional: shares the build with other processes, each calling build_reachability_map with
  /// the same request and a distributor of its own. The root alone reads and writes the
  /// checkpoint and the output and gets the map; the others compute the chunks they are given.
  /// The map is identical to a single-process build but for its process_layout.
  WorkDistributor* distributor = nullptr;
};

struct MapBuildResult {
  BuildStatus status = BuildStatus::Complete;
  /// When complete, on the root of a shared build (elsewhere the map stays empty).
  std::optional<ReachabilityMap> map;
  ProcessLayout processes;           ///< the processes and threads that shared the build
  std::filesystem::path checkpoint;  ///< where an interrupted build was saved
  std::size_t chunks_done = 0;
  std::size_t chunks_total = 0;
  std::uint64_t poses_sampled = 0;  ///< the plan's poses (voxels x poses per voxel)
  std::uint64_t poses_done = 0;     ///< of them, those in finished chunks (all when complete)
  double seconds = 0.0;             ///< of this run (the build, without the evaluation)
  /// With MapBuildRequest::evaluate_poses, on the root of a complete build: the evaluation
  /// recorded in map->metadata.evaluations.
  std::optional<EvaluationResult> evaluation;
  double evaluation_seconds = 0.0;
};

/// Builds (and, with an output, writes) the reachability map of `arm`. hooks.on_start hears the
/// plan first (with the timed estimate, which costs request.estimate_poses poses of work). An
/// interrupted build (hooks.cancel) saves a checkpoint and returns Cancelled; the output file
/// only appears when the map is complete (and evaluated, with request.evaluate_poses), and the
/// checkpoint is then removed. Throws reuleaux::Error on invalid
/// options, an unwritable output, a checkpoint of another build, or a checkpoint present without
/// `resume`.
[[nodiscard]] MapBuildResult build_reachability_map(const Arm& arm, const MapBuildRequest& request,
                                                    const MapBuildHooks& hooks = {});

/// The metadata of a map of `arm`: robot, URDF hash, chain, tool, joints, solver, collision and
/// the tool's version (the sampling, region and counts are the builder's).
[[nodiscard]] MapMetadata map_metadata(const Arm& arm);

/// What build_reachability_map(arm, request) would do, said without doing it, for one process:
/// the plan's sizes, the memory bound and the timed estimate (over the whole plan; an existing
/// checkpoint is not read). Throws reuleaux::Error on invalid options, as the build does.
[[nodiscard]] MapBuildPlanSummary estimate_map_build(const Arm& arm,
                                                     const MapBuildRequest& request);

/// The checkpoint file of an output file.
[[nodiscard]] std::filesystem::path checkpoint_path(const std::filesystem::path& output);

}  // namespace reuleaux::pipeline
