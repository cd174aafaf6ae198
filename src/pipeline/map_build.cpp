// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/map_build.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/io/atomic_file.hpp"
#include "reuleaux/io/checkpoint_file.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"
#include "reuleaux/robot/body_filter.hpp"
#include "reuleaux/robot/ik_numeric.hpp"
#include "reuleaux/robot/reach.hpp"

#include <chrono>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace reuleaux::pipeline {
namespace {

std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// Everything the chunk results depend on; a checkpoint resumes only into the same.
std::string fingerprint(const Arm& arm, const MapBuildRequest& request, const BuildPlan& plan) {
  std::ostringstream s;
  const KinematicChain& chain = arm.chain();
  s << "urdf_sha256=" << arm.robot().urdf_sha256 << ";base=" << chain.base_link()
    << ";tip=" << chain.tip_link() << ";tool=";
  const Pose& T = chain.tool_offset();
  for (Eigen::Index i = 0; i < 3; ++i) {
    for (Eigen::Index j = 0; j < 4; ++j) {
      s << exact(T.matrix()(i, j)) << ',';
    }
  }
  for (const auto& [joint, value] : arm.robot().chain_options.fixed_joint_positions) {
    s << ";joint " << joint << '=' << exact(value);
  }
  s << ";solver=" << arm.solver().name() << '(' << arm.solver_spec()
    << ");collision=" << arm.collision();
  if (arm.solver().name() == "numeric") {
    s << ";ik_budget=" << request.numeric_ik_budget;
  }
  if (arm.self_collision() != nullptr) {
    s << ";skipped_pairs=";
    for (const AcmEntry& e : arm.allowed_collisions().disabled) {
      s << e.link1 << '-' << e.link2 << ',';
    }
  }
  s << ";resolution=" << exact(plan.sphere_radius_m) << ";region=" << plan.region
    << ";voxels=" << plan.centres.size() << ";excluded=" << plan.excluded
    << ";sampling=" << to_string(plan.sampling) << ";chunk=" << plan.chunk_voxels
    << ";all_solutions=" << (request.store_all_solutions ? 1 : 0) << ";version=" << kToolVersion;
  return s.str();
}

/// The solver the build runs: the arm's, or for a numeric one a copy with the request's
/// iteration budget (kept in `own`).
const IkSolver& build_solver(const Arm& arm, const MapBuildRequest& request,
                             std::unique_ptr<IkSolver>& own) {
  const NumericIkOptions& numeric = arm.options().ik_options.numeric;
  if (arm.solver().name() != "numeric" || request.numeric_ik_budget == numeric.iteration_budget) {
    return arm.solver();
  }
  NumericIkOptions options = numeric;
  options.iteration_budget = request.numeric_ik_budget;
  own = make_numeric_solver(arm.chain(), options);
  return *own;
}

std::vector<std::size_t> done_chunks(const BuildState& state) {
  std::vector<std::size_t> done;
  for (std::size_t c = 0; c < state.done.size(); ++c) {
    if (state.done[c] != 0) {
      done.push_back(c);
    }
  }
  return done;
}

PlanOptions plan_options(const Arm& arm, const MapBuildRequest& request,
                         std::shared_ptr<const RobotBodyFilter>& filter) {
  PlanOptions o;
  o.resolution_m = request.resolution_m;
  o.radius_m = request.radius_m;
  o.shape = request.shape;
  o.reuleaux_lattice = request.reuleaux_lattice;
  o.sampling = parse_sampling(request.sampling);
  o.chunk_voxels = request.chunk_voxels;
  if (request.chunk_voxels == 0) {
    throw Error("voxels per chunk must be >= 1, got 0");
  }
  o.max_memory_bytes = request.max_memory_bytes;
  if (request.body_filter && arm.collision_model() != nullptr) {
    filter = std::make_shared<const RobotBodyFilter>(arm.robot().model, *arm.collision_model(),
                                                     arm.chain());
    if (!filter->links().empty()) {
      o.exclude_voxel = [filter](const Vector3& p_base) { return filter->contains(p_base); };
    }
  }
  return o;
}

/// The plan of a request: the default workspace from the tool's sampled reach (a safe bound,
/// tighter than the chain's structural reach_radius(), the sum of its offsets), which also
/// bounds the voxels that can hold reachable poses in the memory estimate.
BuildPlan plan_of(const Arm& arm, const MapBuildRequest& request,
                  std::shared_ptr<const RobotBodyFilter>& filter, double& reach_m) {
  if (request.numeric_ik_budget < 1) {
    throw Error("map build: the numeric IK budget must be >= 1 iteration, not " +
                std::to_string(request.numeric_ik_budget));
  }
  PlanOptions options = plan_options(arm, request, filter);
  reach_m = workspace_reach(arm.chain());
  return make_build_plan(options, reach_m, arm.chain().dof());
}

BuildOptions build_options(const Arm& arm, const MapBuildRequest& request) {
  BuildOptions options;
  options.threads = request.threads;
  options.store_all_solutions = request.store_all_solutions;
  options.validator = arm.self_collision();
  options.checkpoint_interval_s = request.checkpoint_interval_s;
  return options;
}

MapBuildPlanSummary summarise(const Arm& arm, const IkSolver& solver,
                              const MapBuildRequest& request, const BuildPlan& plan, double reach_m,
                              const BuildState& state, const ProcessLayout& processes) {
  MapBuildPlanSummary s;
  s.voxels = plan.centres.size();
  s.excluded_voxels = plan.excluded;
  s.poses_per_voxel = plan.offsets.rotation.size();
  s.poses = static_cast<std::uint64_t>(s.voxels) * s.poses_per_voxel;
  s.estimated_bytes = plan.estimated_bytes;
  s.region = plan.region;
  s.radius_m = plan.radius_m;
  s.reach_m = request.radius_m > 0.0 ? 0.0 : reach_m;
  s.resolution_m = plan.sphere_radius_m;
  s.solver = std::string(arm.solver().name());
  s.collision = arm.collision();
  s.chunks_total = plan.chunk_count();
  s.chunks_done = state.done_count();
  s.processes = processes;
  for (std::size_t c = 0; c < plan.chunk_count(); ++c) {
    if (state.done[c] == 0) {
      s.poses_to_do += (plan.chunk_end(c) - plan.chunk_begin(c)) * s.poses_per_voxel;
    }
  }
  if (request.estimate_poses > 0) {
    const BuildTimeSample sample = time_build_sample(
        arm.chain(), solver, plan, state, build_options(arm, request), request.estimate_poses);
    std::size_t threads = 0;
    for (const std::size_t t : processes.threads) {
      threads += t;
    }
    s.timed_poses = sample.poses;
    s.estimated_seconds = sample.seconds_per_pose() * static_cast<double>(sample.poses_to_do) /
                          static_cast<double>(std::max<std::size_t>(threads, 1));
  }
  return s;
}

}  // namespace

MapMetadata map_metadata(const Arm& arm) {
  const KinematicChain& chain = arm.chain();
  MapMetadata m;
  m.robot_name = arm.robot().model.name();
  m.urdf_sha256 = arm.robot().urdf_sha256;
  m.base_link = chain.base_link();
  m.tip_link = chain.tip_link();
  m.T_tip_tool = chain.tool_offset();
  m.joint_names = chain.joint_names();
  m.solver = std::string(arm.solver().name());
  m.collision = arm.collision();
  m.tool_version = kToolVersion;
  return m;
}

MapBuildPlanSummary estimate_map_build(const Arm& arm, const MapBuildRequest& request) {
  std::shared_ptr<const RobotBodyFilter> filter;
  double reach_m = 0.0;
  const BuildPlan plan = plan_of(arm, request, filter, reach_m);
  const ParallelOptions loop{.threads = request.threads};
  const std::size_t threads = parallel_worker_count(std::numeric_limits<std::size_t>::max(), loop);
  std::unique_ptr<IkSolver> own_solver;
  return summarise(arm, build_solver(arm, request, own_solver), request, plan, reach_m,
                   make_build_state(plan), ProcessLayout{1, {threads}});
}

std::filesystem::path checkpoint_path(const std::filesystem::path& output) {
  std::filesystem::path p = output;
  p += ".checkpoint";
  return p;
}

MapBuildResult build_reachability_map(const Arm& arm, const MapBuildRequest& request,
                                      const MapBuildHooks& hooks) {
  const KinematicChain& chain = arm.chain();
  std::shared_ptr<const RobotBodyFilter> filter;
  double reach_m = 0.0;
  const BuildPlan plan = plan_of(arm, request, filter, reach_m);
  WorkDistributor* const distributor = hooks.distributor;
  // Only the root of a shared build touches the files.
  const bool root = distributor == nullptr || distributor->is_root();
  if (root && !request.output.empty()) {
    io::check_writable(request.output);
  }
  const auto note = [&](const std::string& text) {
    if (hooks.on_note) {
      hooks.on_note(text);
    }
  };

  MapBuildResult result;
  result.checkpoint = !root                         ? std::filesystem::path{}
                      : !request.checkpoint.empty() ? request.checkpoint
                      : request.output.empty()      ? std::filesystem::path{}
                                                    : checkpoint_path(request.output);
  const std::string print = fingerprint(arm, request, plan);
  ParallelOptions loop;
  loop.threads = request.threads;
  const std::size_t threads = parallel_worker_count(std::numeric_limits<std::size_t>::max(), loop);
  result.processes =
      distributor != nullptr ? distributor->agree(print, threads) : ProcessLayout{1, {threads}};
  BuildState state = make_build_state(plan);
  std::error_code ec;
  if (!result.checkpoint.empty() && std::filesystem::exists(result.checkpoint, ec)) {
    if (!request.resume) {
      throw Error(result.checkpoint.string() +
                  ": a checkpoint of an unfinished build exists; continue it with --resume or "
                  "remove it");
    }
    io::load_checkpoint(result.checkpoint, plan, state, print, chain.dof());
    note("resuming: " + std::to_string(state.done_count()) + " of " +
         std::to_string(plan.chunk_count()) + " chunks already done");
  } else if (request.resume) {
    note("no checkpoint " + result.checkpoint.string() + "; starting from scratch");
  }

  result.chunks_total = plan.chunk_count();
  std::unique_ptr<IkSolver> own_solver;
  const IkSolver& solver = build_solver(arm, request, own_solver);
  if (hooks.on_start) {
    // Only the root says what the build will do; the others start on their share meanwhile.
    MapBuildRequest said = request;
    if (!root) {
      said.estimate_poses = 0;
    }
    hooks.on_start(summarise(arm, solver, said, plan, reach_m, state, result.processes));
  }
  BuildOptions options = build_options(arm, request);
  options.cancel = hooks.cancel;
  options.on_progress = hooks.on_progress;
  options.distributor = distributor;
  if (!result.checkpoint.empty()) {
    options.on_checkpoint = [&](std::span<const std::size_t> done) {
      io::save_checkpoint(result.checkpoint, plan, state, done, print, chain.dof());
    };
  }
  const auto t0 = std::chrono::steady_clock::now();
  result.status = run_build(chain, solver, plan, state, options);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.poses_sampled =
      static_cast<std::uint64_t>(plan.centres.size()) * plan.offsets.rotation.size();
  if (result.status == BuildStatus::Cancelled) {
    const std::vector<std::size_t> done = done_chunks(state);
    result.chunks_done = done.size();
    for (const std::size_t c : done) {
      result.poses_done += (plan.chunk_end(c) - plan.chunk_begin(c)) * plan.offsets.rotation.size();
    }
    if (!result.checkpoint.empty()) {
      io::save_checkpoint(result.checkpoint, plan, state, done, print, chain.dof());
    }
    return result;
  }
  result.chunks_done = plan.chunk_count();
  result.poses_done = result.poses_sampled;
  if (!root) {
    return result;
  }

  MapMetadata m = map_metadata(arm);
  m.process_layout = to_string(result.processes);
  result.map = assemble_map(plan, state, chain.dof(), m);
  if (request.evaluate_poses > 0) {
    const auto t1 = std::chrono::steady_clock::now();
    result.evaluation = evaluate_accuracy(
        arm, *result.map,
        evaluation_options(request.evaluate_poses, request.evaluation_seed, request.threads));
    result.evaluation_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    result.map->metadata.evaluations =
        evaluation_records(*result.evaluation, request.evaluation_seed, exact_answer(arm));
  }
  if (!request.output.empty()) {
    io::save_map(*result.map, request.output, request.threads);
  }
  if (!result.checkpoint.empty()) {
    std::filesystem::remove(result.checkpoint, ec);
    // A checkpoint write killed before any checkpoint existed leaves only its temporary.
    io::remove_stale_temporaries(result.checkpoint);
  }
  return result;
}

}  // namespace reuleaux::pipeline
