// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/reachability_builder.hpp"

#include "reuleaux/core/chunk_result_codec.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace reuleaux {

PoseEvaluator::PoseEvaluator(const KinematicChain& chain, const IkSolver& solver,
                             const StateValidator* validator)
    : chain_(&chain),
      solver_(&solver),
      validator_(validator),
      validator_kinematics_(validator != nullptr && validator->chain_of_check() != nullptr &&
                            same_kinematics(*validator->chain_of_check(), chain)),
      ik_ws_(solver.make_workspace()),
      validity_ws_(validator != nullptr ? validator->make_workspace() : nullptr),
      fk_ws_(chain),
      J_(6, static_cast<Eigen::Index>(chain.dof())) {
  result_.reset(chain.dof());
  if (validator != nullptr) {
    // A search that stops at its first solution goes on past colliding ones (a redundant arm
    // may reach the pose with another configuration of its self-motion).
    result_.accept = [validator, ws = validity_ws_.get()](const Eigen::Ref<const JointVector>& q) {
      return validator->is_valid(q, *ws);
    };
  }
  valid_.reserve(16);
  classes_.reserve(16);
}

namespace {

/// True when a and b are the same physical configuration: revolute joints equal modulo 2 pi.
bool same_configuration(const KinematicChain& chain, const Eigen::Ref<const JointVector>& a,
                        const Eigen::Ref<const JointVector>& b) noexcept {
  constexpr double kTol = 1e-9;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double d = a[i] - b[i];
    const bool prismatic = chain.joints()[static_cast<std::size_t>(i)].type == JointType::Prismatic;
    if (std::abs(prismatic ? d : std::remainder(d, 2.0 * std::numbers::pi)) > kTol) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::size_t PoseEvaluator::evaluate(const Pose& T_base_tool) {
  result_.reset(chain_->dof());
  solver_->solve(T_base_tool, *ik_ws_, result_);
  valid_.clear();
  classes_.clear();
  std::size_t valid_count = 0;
  best_ = 0;
  best_manipulability_ = 0.0;
  for (std::size_t k = 0; k < result_.count; ++k) {
    const auto q = result_.solution(k);
    // Solutions q + 2 pi k of wide-range joints are one physical configuration: collision and
    // manipulability are computed once per configuration, every equivalent still counts.
    const SolutionClass* known = nullptr;
    for (const SolutionClass& c : classes_) {
      if (same_configuration(*chain_, q, result_.solution(c.representative))) {
        known = &c;
        break;
      }
    }
    if (known == nullptr) {
      SolutionClass c{k, true, 0.0};
      if (validator_ != nullptr && !validator_->is_valid(q, *validity_ws_)) {
        c.valid = false;
      } else {
        // The validator's kinematics of q when it computed them for this chain.
        const KinematicsWorkspace* fk =
            validator_kinematics_ ? validator_->checked_kinematics(*validity_ws_) : nullptr;
        if (fk == nullptr) {
          forward_kinematics(*chain_, q, fk_ws_);
          fk = &fk_ws_;
        }
        jacobian(*chain_, *fk, J_);
        // sqrt(det(J J^T)) vanishes identically for fewer than 6 joints; there the measure of
        // the joint-space volume, sqrt(det(J^T J)), is the meaningful one.
        if (chain_->dof() >= 6) {
          c.manipulability = manipulability(J_);
        } else {
          // Fixed capacity: no allocation per pose.
          const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> JtJ =
              J_.transpose() * J_;
          c.manipulability = std::sqrt(std::max(0.0, JtJ.determinant()));
        }
      }
      classes_.push_back(c);
      known = &classes_.back();
    }
    if (!known->valid) {
      continue;
    }
    // Ties within rounding (a wrist flip's twin has the same manipulability) go to the first
    // in the solver's order, so that the choice does not hang on the last bits of arithmetic.
    if (valid_.empty() || known->manipulability > best_manipulability_ * (1.0 + 1e-9)) {
      best_ = valid_.size();
      best_manipulability_ = known->manipulability;
    }
    valid_.push_back(k);
    // Without expansion, each returned configuration stands for all its 2 pi equivalents.
    valid_count += result_.expand_equivalents ? 1U : count_equivalents(*chain_, q);
  }
  return valid_count;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool cancelled(const BuildOptions& options) {
  return options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed);
}

/// Voxel centres farther than this from the base origin hold no reachable pose: the reach
/// radius bounds the tool's distance from the base origin (the slack covers rounding in the
/// bound).
double beyond_reach(const KinematicChain& chain, const BuildPlan& plan) noexcept {
  return chain.reach_radius() * (1.0 + 1e-12) + 1e-9 + plan.sphere_radius_m;
}

void check_state(const BuildPlan& plan, const BuildState& state) {
  const std::size_t chunks = plan.chunk_count();
  if (state.chunks.size() != chunks || state.done.size() != chunks) {
    throw Error("build state has " + std::to_string(state.chunks.size()) +
                " chunks but the plan has " + std::to_string(chunks));
  }
}

/// Computes chunk c into `out`; false when cancelled midway (out is then incomplete).
bool compute_chunk(const KinematicChain& chain, const BuildPlan& plan, std::size_t c,
                   const BuildOptions& options, PoseEvaluator& evaluator, ChunkResult& out,
                   std::atomic<std::uint64_t>& poses) {
  const std::size_t begin = plan.chunk_begin(c);
  const std::size_t end = plan.chunk_end(c);
  const std::size_t samples = plan.offsets.rotation.size();
  const std::size_t dof = chain.dof();
  const double r = plan.sphere_radius_m;
  const double beyond = beyond_reach(chain, plan);
  out.clear();
  out.reachable.assign(end - begin, 0);
  Pose T = Pose::Identity();
  for (std::size_t v = begin; v < end; ++v) {
    if (cancelled(options)) {
      return false;
    }
    const Vector3& centre = plan.centres[v];
    if (centre.norm() > beyond) {
      poses.fetch_add(samples, std::memory_order_relaxed);
      continue;
    }
    std::uint32_t reachable = 0;
    for (std::size_t k = 0; k < samples; ++k) {
      T.linear() = plan.offsets.rotation[k];
      T.translation() = centre + r * plan.offsets.direction[k];
      const std::size_t n = evaluator.evaluate(T);
      if (n == 0) {
        continue;
      }
      const auto stored = std::min<std::size_t>(n, std::numeric_limits<std::uint16_t>::max());
      const auto held = std::min(stored, evaluator.valid_configurations());
      out.poses.push_back({static_cast<std::uint32_t>(v), static_cast<std::uint32_t>(k),
                           static_cast<std::uint16_t>(stored),
                           static_cast<float>(evaluator.best_manipulability())});
      const auto best = evaluator.valid_solution(evaluator.best_index());
      for (std::size_t j = 0; j < dof; ++j) {
        out.joints.push_back(best[static_cast<Eigen::Index>(j)]);
      }
      if (options.store_all_solutions) {
        for (std::size_t s = 0; s < held; ++s) {
          const auto q = evaluator.valid_solution(s);
          for (std::size_t j = 0; j < dof; ++j) {
            out.all_joints.push_back(q[static_cast<Eigen::Index>(j)]);
          }
        }
      }
      ++reachable;
    }
    out.reachable[v - begin] = reachable;
    poses.fetch_add(samples, std::memory_order_relaxed);
  }
  return true;
}

}  // namespace

BuildStatus run_build(const KinematicChain& chain, const IkSolver& solver, const BuildPlan& plan,
                      BuildState& state, const BuildOptions& options) {
  const std::size_t chunks = plan.chunk_count();
  check_state(plan, state);
  if (solver.dof() != chain.dof()) {
    throw Error("IK solver '" + std::string(solver.name()) + "' has " +
                std::to_string(solver.dof()) + " joints but the chain has " +
                std::to_string(chain.dof()));
  }
  const Clock::time_point t0 = Clock::now();
  std::vector<std::size_t> pending;
  std::vector<std::size_t> done_list;
  BuildProgress progress;
  progress.chunks_total = chunks;
  progress.voxels_total = plan.centres.size();
  const std::size_t samples = plan.offsets.rotation.size();
  progress.poses_total = progress.voxels_total * samples;
  for (std::size_t c = 0; c < chunks; ++c) {
    if (state.done[c] != 0) {
      done_list.push_back(c);
      progress.voxels_done += plan.chunk_end(c) - plan.chunk_begin(c);
    } else {
      pending.push_back(c);
    }
  }
  progress.chunks_done = done_list.size();
  progress.poses_done = progress.voxels_done * samples;

  std::atomic<std::uint64_t> poses{0};
  std::mutex mutex;  // guards done_list and state.done while the workers run

  // The calling thread reports progress and checkpoints while the workers run.
  std::size_t reported = done_list.size();
  Clock::time_point last_progress = t0;
  Clock::time_point last_checkpoint = t0;
  std::vector<std::size_t> snapshot;
  const auto account = [&] {  // with `mutex` held or the workers stopped
    for (; reported < done_list.size(); ++reported) {
      const std::size_t c = done_list[reported];
      progress.voxels_done += plan.chunk_end(c) - plan.chunk_begin(c);
    }
    progress.chunks_done = done_list.size();
    progress.poses_done = progress.voxels_done * samples;
  };
  ParallelOptions loop;
  loop.threads = options.threads;
  loop.cancel = options.cancel;
  loop.poll_interval_s =
      std::clamp(std::min(options.progress_interval_s, options.checkpoint_interval_s), 0.005, 1.0);
  loop.poll = [&] {
    {
      const std::lock_guard lock(mutex);
      account();
      if (options.on_checkpoint &&
          seconds_since(last_checkpoint) >= options.checkpoint_interval_s) {
        snapshot = done_list;
      } else {
        snapshot.clear();
      }
    }
    progress.poses_this_run = poses.load(std::memory_order_relaxed);
    progress.elapsed_s = seconds_since(t0);
    if (options.on_progress && seconds_since(last_progress) >= options.progress_interval_s) {
      options.on_progress(progress);
      last_progress = Clock::now();
    }
    if (!snapshot.empty()) {
      options.on_checkpoint(snapshot);
      last_checkpoint = Clock::now();
    }
  };
  // Slot c belongs to the one thread that computed or received chunk c until it is marked done.
  const auto store = [&](std::size_t c, ChunkResult&& result) {
    state.chunks[c] = std::move(result);
    const std::lock_guard lock(mutex);
    state.done[c] = 1;
    done_list.push_back(c);
  };
  // Each worker's evaluator, made by the worker itself on its first chunk.
  std::vector<std::optional<PoseEvaluator>> evaluators(
      parallel_worker_count(chunk_loop_items(pending.size(), chunks, options.distributor), loop));
  const auto evaluator_of = [&](std::size_t w) -> PoseEvaluator& {
    std::optional<PoseEvaluator>& evaluator = evaluators[w];
    if (!evaluator) {
      evaluator.emplace(chain, solver, options.validator);
      // Storing every solution needs them enumerated; otherwise count 2 pi equivalents only.
      evaluator->set_expand_equivalents(options.store_all_solutions);
    }
    return *evaluator;
  };
  // In a shared build, poses are counted when a chunk is stored, wherever it was computed, so
  // that the root's progress covers every process.
  const bool shared = options.distributor != nullptr;
  std::atomic<std::uint64_t> local_poses{0};
  run_chunks(
      pending, chunks, loop, options.distributor, chunk_result_codec(),
      [&](std::size_t w, std::size_t c, ChunkResult& result) {
        // A chunk cancelled midway returns false and stays to do.
        return compute_chunk(chain, plan, c, options, evaluator_of(w), result,
                             shared ? local_poses : poses);
      },
      [&](std::size_t c, ChunkResult&& result) {
        if (shared) {
          poses.fetch_add((plan.chunk_end(c) - plan.chunk_begin(c)) * samples,
                          std::memory_order_relaxed);
        }
        store(c, std::move(result));
      });
  account();
  progress.poses_this_run = poses.load();
  progress.elapsed_s = seconds_since(t0);
  if (options.on_progress) {
    options.on_progress(progress);
  }
  if (options.distributor != nullptr) {
    // Only the root holds the results; finish() returned once every chunk was done.
    return cancelled(options) ? BuildStatus::Cancelled : BuildStatus::Complete;
  }
  return state.complete() ? BuildStatus::Complete : BuildStatus::Cancelled;
}

BuildTimeSample time_build_sample(const KinematicChain& chain, const IkSolver& solver,
                                  const BuildPlan& plan, const BuildState& state,
                                  const BuildOptions& options, std::size_t poses) {
  check_state(plan, state);
  const std::uint64_t samples = plan.offsets.rotation.size();
  // The voxels still to do, as ranges of plan.centres.
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  BuildTimeSample sample;
  for (std::size_t c = 0; c < plan.chunk_count(); ++c) {
    if (state.done[c] == 0) {
      ranges.emplace_back(plan.chunk_begin(c), plan.chunk_end(c));
      sample.poses_to_do += (plan.chunk_end(c) - plan.chunk_begin(c)) * samples;
    }
  }
  const std::uint64_t n = std::min<std::uint64_t>(poses, sample.poses_to_do);
  if (n == 0) {
    return sample;
  }
  PoseEvaluator evaluator(chain, solver, options.validator);
  evaluator.set_expand_equivalents(options.store_all_solutions);
  const double beyond = beyond_reach(chain, plan);
  const double r = plan.sphere_radius_m;
  Pose T = Pose::Identity();
  std::size_t range = 0;
  std::uint64_t range_first = 0;  // the index (among the poses to do) of the range's first pose
  const Clock::time_point t0 = Clock::now();
  for (std::uint64_t k = 0; k < n; ++k) {
    // The middle pose of the k-th of n equal parts of the poses to do.
    const auto at = static_cast<std::uint64_t>((static_cast<double>(k) + 0.5) *
                                               static_cast<double>(sample.poses_to_do) /
                                               static_cast<double>(n));
    while ((ranges[range].second - ranges[range].first) * samples <= at - range_first) {
      range_first += (ranges[range].second - ranges[range].first) * samples;
      ++range;
    }
    const std::uint64_t in_range = at - range_first;
    const Vector3& centre = plan.centres[ranges[range].first + in_range / samples];
    const std::size_t s = in_range % samples;
    if (centre.norm() > beyond) {
      continue;  // run_build skips these too
    }
    T.linear() = plan.offsets.rotation[s];
    T.translation() = centre + r * plan.offsets.direction[s];
    static_cast<void>(evaluator.evaluate(T));
  }
  sample.seconds = seconds_since(t0);
  sample.poses = static_cast<std::size_t>(n);
  return sample;
}

}  // namespace reuleaux
