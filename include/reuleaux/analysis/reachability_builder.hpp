// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Building a reachability map (paper section III): for every voxel of a BuildPlan and every
/// pose sampled on its sphere, all IK solutions within the joint limits, filtered by an optional
/// StateValidator (e.g. self-collision); a pose is reachable when at least one solution remains.
/// Each reachable pose records its number of valid solutions and the valid solution of highest
/// manipulability (Yoshikawa's sqrt(det(J J^T)); sqrt(det(J^T J)) for chains of fewer than six
/// joints, where the former is always 0) with that manipulability.
///
/// Parallel and deterministic: worker threads take chunks of voxels from a shared counter and
/// write each chunk's result into its own slot, so the result is bit-identical for any thread
/// count. Poses whose sphere lies entirely beyond the chain's reach radius (an upper bound on the
/// tool's distance from the base origin) are unreachable without asking the solver.

#include "reuleaux/core/chunk_distributor.hpp"
#include "reuleaux/core/map_build.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace reuleaux {

/// Where a build is; passed to BuildOptions::on_progress.
struct BuildProgress {
  std::size_t chunks_done = 0;  ///< including chunks done before a resume
  std::size_t chunks_total = 0;
  std::uint64_t voxels_done = 0;
  std::uint64_t voxels_total = 0;
  std::uint64_t poses_done = 0;      ///< poses of the chunks done (voxels_done x poses per voxel)
  std::uint64_t poses_total = 0;     ///< poses of the plan (voxels_total x poses per voxel)
  std::uint64_t poses_this_run = 0;  ///< poses evaluated since run_build started
  double elapsed_s = 0.0;            ///< since run_build started
};

struct BuildOptions {
  std::size_t threads = 0;  ///< worker threads; 0: std::thread::hardware_concurrency()
  /// Also keep every valid solution of every reachable pose (memory: dof doubles each).
  bool store_all_solutions = false;
  /// Optional check of each IK solution beyond the joint limits (e.g. self-collision). Must
  /// outlive the call; one ValidityWorkspace per worker thread is made from it.
  const StateValidator* validator = nullptr;
  /// Optional: when it becomes true the build stops soon, leaving finished chunks in the state
  /// (a chunk interrupted midway is discarded).
  const std::atomic<bool>* cancel = nullptr;
  /// Optional: called from the calling thread after chunks complete (at most every
  /// progress_interval_s, and once at the end).
  std::function<void(const BuildProgress&)> on_progress;
  double progress_interval_s = 0.1;
  /// Optional: called from the calling thread every checkpoint_interval_s with the indices of all
  /// chunks done so far; the callback may read state.chunks[c] for exactly those c (other chunks
  /// are being written by the workers), e.g. to write a checkpoint file.
  std::function<void(std::span<const std::size_t> done_chunks)> on_checkpoint;
  double checkpoint_interval_s = 60.0;
  /// Optional: shares the build with other processes (see run_chunks). The chunks then come from
  /// distributor->next() instead of the state's pending list and the other processes send their
  /// results to the root; on the root the state ends up complete, elsewhere it stays empty.
  /// Progress and checkpoints then count chunks done by every process. Must outlive the call.
  ChunkDistributor* distributor = nullptr;
};

enum class BuildStatus { Complete, Cancelled };

/// Computes every chunk of `plan` not yet done in `state` (which must come from
/// make_build_state(plan), possibly filled by an earlier run or a checkpoint), or with
/// options.distributor this process's share of them. `solver` must be built for `chain`. Returns
/// Cancelled when options.cancel stopped it before the end. Throws
/// reuleaux::Error when the state does not match the plan; an exception thrown by the solver or
/// validator in a worker stops the build and is rethrown here.
[[nodiscard]] BuildStatus run_build(const KinematicChain& chain, const IkSolver& solver,
                                    const BuildPlan& plan, BuildState& state,
                                    const BuildOptions& options = {});

/// A timed sample of a build's work, for an estimate of its time before it starts.
struct BuildTimeSample {
  std::size_t poses = 0;  ///< poses solved (and checked) in the sample
  double seconds = 0.0;   ///< their time on the calling thread
  /// Poses of the chunks not yet done, which the sample was spread over.
  std::uint64_t poses_to_do = 0;

  /// seconds / poses (0 for an empty sample).
  [[nodiscard]] double seconds_per_pose() const noexcept {
    return poses == 0 ? 0.0 : seconds / static_cast<double>(poses);
  }
};

/// Solves and times up to `poses` poses of the chunks of `plan` not yet done in `state`, spread
/// evenly over them in plan order (every (to do / poses)-th pose, so the sample is the same for
/// the same plan and state), each exactly as run_build with `options` would (IK, the validator,
/// all solutions when stored; a voxel beyond the chain's reach costs nothing), on the calling
/// thread. The time of the whole build on T threads is then about
/// seconds_per_pose() * poses_to_do / T. Throws as run_build does for a state that does not
/// match the plan.
[[nodiscard]] BuildTimeSample time_build_sample(const KinematicChain& chain, const IkSolver& solver,
                                                const BuildPlan& plan, const BuildState& state,
                                                const BuildOptions& options, std::size_t poses);

/// The exact answer for one pose: IK, then the validator (when given). One per thread; it owns the
/// solver's and validator's workspaces, so evaluating a pose does not allocate once warmed up.
class PoseEvaluator {
 public:
  /// `solver` must be built for `chain`; both (and `validator`, when not null) must outlive the
  /// evaluator.
  PoseEvaluator(const KinematicChain& chain, const IkSolver& solver,
                const StateValidator* validator);

  /// Solves for the tool pose `T_base_tool` (chain base frame) and returns the number of valid
  /// solutions. Deterministic.
  std::size_t evaluate(const Pose& T_base_tool);
  /// When false (faster), the solver returns one joint vector per physical configuration and
  /// evaluate() counts each one's 2 pi equivalents within the limits; valid_solution() then
  /// ranges over valid_configurations() representatives. Default true.
  void set_expand_equivalents(bool expand) noexcept { result_.expand_equivalents = expand; }
  /// Valid joint vectors held after evaluate() (all solutions, or one per configuration).
  [[nodiscard]] std::size_t valid_configurations() const noexcept { return valid_.size(); }

  /// Valid solution k < the last evaluate()'s count.
  [[nodiscard]] auto valid_solution(std::size_t k) const { return result_.solution(valid_[k]); }
  /// Index (for valid_solution) of the valid solution of highest manipulability (of solutions
  /// within a relative 1e-9 of each other, the first in the solver's order); 0 when none.
  [[nodiscard]] std::size_t best_index() const noexcept { return best_; }
  [[nodiscard]] double best_manipulability() const noexcept { return best_manipulability_; }
  /// The solver's status for the last pose.
  [[nodiscard]] IkStatus status() const noexcept { return result_.status; }

 private:
  const KinematicChain* chain_;
  const IkSolver* solver_;
  const StateValidator* validator_;
  /// Whether the validator's kinematics of a checked configuration serve this chain.
  bool validator_kinematics_ = false;
  std::unique_ptr<IkWorkspace> ik_ws_;
  std::unique_ptr<ValidityWorkspace> validity_ws_;
  KinematicsWorkspace fk_ws_;
  IkResult result_;
  Jacobian J_;
  std::vector<std::size_t> valid_;
  /// Distinct physical configurations among the solutions of the current pose.
  struct SolutionClass {
    std::size_t representative;  ///< index into result_
    bool valid;
    double manipulability;
  };
  std::vector<SolutionClass> classes_;
  std::size_t best_ = 0;
  double best_manipulability_ = 0.0;
};

}  // namespace reuleaux
