// SPDX-License-Identifier: BSD-3-Clause
#include "map_common.hpp"

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/map_build.hpp"
#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/io/checkpoint_file.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/io/sha256.hpp"
#include "reuleaux/robot/body_filter.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include "collision_setup.hpp"
#include "option_checks.hpp"
#include "progress.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace reuleaux::cli {

void add_map_build_options(CLI::App& app, MapBuildArgs& args) {
  add_robot_options(app, args.robot);
  app.add_option("--resolution", args.resolution_m, "Voxel edge = sphere radius (m)")
      ->capture_default_str();
  app.add_option("--radius", args.radius_m,
                 "Half-width of the workspace cube or radius of the ball around the base (m); "
                 "default: the chain's reach + one voxel")
      ->check(finite_in(0.0, 1000.0));
  app.add_flag("--ball", args.ball, "Sample a ball of --radius instead of a cube");
  app.add_option("--grid", args.grid,
                 "centred: voxel centres at multiples of the resolution; reuleaux: the original "
                 "tool's lattice from -radius")
      ->check(CLI::IsMember({"centred", "reuleaux"}))
      ->capture_default_str();
  add_solver_options(app, args.ik, args.no_collision);
  app.add_option("--samples", args.samples,
                 "Poses per sphere: reuleaux50 or fibonacci:N[,rotations=K]")
      ->capture_default_str();
  app.add_option("--threads", args.threads, "Worker threads (0: all cores)")
      ->check(count_in(0, 4096))
      ->capture_default_str();
  app.add_flag("--resume", args.resume, "Continue from the output's checkpoint");
  app.add_flag("--all-solutions", args.all_solutions, "Store every valid IK solution per pose");
  app.add_option("--max-memory", args.max_memory_gib,
                 "Refuse builds estimated to need more memory than this (GiB)")
      ->check(finite_in(1e-6, 1e6))
      ->capture_default_str();
  app.add_option("--checkpoint-every", args.checkpoint_interval_s, "Seconds between checkpoints")
      ->check(finite_in(0.001, 1e9))
      ->capture_default_str();
  app.add_option("--chunk", args.chunk_voxels, "Voxels per unit of work")
      ->check(count_in(1, 1'000'000))
      ->capture_default_str();
}

void add_solver_options(CLI::App& app, std::string& ik, bool& no_collision) {
  app.add_option("--ik", ik, "IK solver: auto, ur, opw, numeric or ikfast:LIBRARY")
      ->capture_default_str();
  app.add_flag("--no-collision", no_collision, "Do not check self-collision");
}

namespace {

/// The self-collision checker together with the collision model it refers to.
class OwningSelfCollision final : public StateValidator {
 public:
  OwningSelfCollision(CollisionSetup setup, const KinematicChain& chain)
      : setup_(std::move(setup)), checker_(*setup_.model, chain, setup_.acm) {}

  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override {
    return checker_.make_workspace();
  }
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override {
    return checker_.is_valid(q, ws);
  }

 private:
  CollisionSetup setup_;
  SelfCollisionChecker checker_;
};

}  // namespace

std::unique_ptr<StateValidator> make_collision_validator(const LoadedRobot& robot,
                                                         const KinematicChain& chain) {
  return std::make_unique<OwningSelfCollision>(make_collision_setup(robot, robot.acm_file), chain);
}

std::function<bool(const Vector3&)> make_body_voxel_filter(const LoadedRobot& robot,
                                                           const KinematicChain& chain) {
  struct Holder {
    CollisionSetup setup;
    std::unique_ptr<RobotBodyFilter> filter;
  };
  auto holder = std::make_shared<Holder>();
  holder->setup = make_collision_setup(robot, robot.acm_file);
  holder->filter = std::make_unique<RobotBodyFilter>(robot.model, *holder->setup.model, chain);
  if (holder->filter->links().empty()) {
    return {};  // nothing outside the arm to filter
  }
  return [holder](const Vector3& p_base) { return holder->filter->contains(p_base); };
}

RobotSetup load_robot_setup(const RobotArgs& args) {
  RobotSetup s;
  s.robot = std::make_unique<LoadedRobot>(load_robot(args));
  for (const std::string& w : s.robot->warnings) {
    std::cerr << "warning: " << w << '\n';
  }
  s.chain = std::make_unique<KinematicChain>(s.robot->model, s.robot->chain_options);
  s.urdf_sha256 = io::file_sha256(args.urdf);
  return s;
}

RobotSetup setup_robot(const RobotArgs& args, const std::string& ik, bool no_collision) {
  RobotSetup s = load_robot_setup(args);
  add_solver(s, ik, no_collision);
  return s;
}

void add_solver(RobotSetup& s, const std::string& ik, bool no_collision) {
  s.solver = make_ik_solver(*s.chain, ik);
  s.solver_spec = ik;
  s.collision = "none";
  if (!no_collision) {
    s.validator = make_collision_validator(*s.robot, *s.chain);
    s.collision = "self";
  }
}

RobotSetup setup_robot_for_map(RobotArgs args, const ReachabilityMap& map, const std::string& ik,
                               bool no_collision) {
  const MapMetadata& m = map.metadata;
  if (args.base.empty() && args.group.empty() && !m.base_link.empty()) {
    args.base = m.base_link;
  }
  if (args.tip.empty() && args.group.empty() && !m.tip_link.empty()) {
    args.tip = m.tip_link;
  }
  RobotSetup s = setup_robot(args, ik, no_collision);
  if (args.tool.empty() && !m.T_tip_tool.isApprox(Pose::Identity())) {
    ChainOptions options = s.robot->chain_options;
    options.T_tip_tool = m.T_tip_tool;
    s.chain = std::make_unique<KinematicChain>(s.robot->model, options);
    s.solver = make_ik_solver(*s.chain, ik);
    if (s.validator) {
      s.validator = make_collision_validator(*s.robot, *s.chain);
    }
  }
  if (!m.urdf_sha256.empty() && m.urdf_sha256 != s.urdf_sha256) {
    std::cerr << "warning: " << args.urdf
              << " is not the robot description the map was made from (SHA-256 differs)\n";
  }
  return s;
}

std::filesystem::path checkpoint_path(const std::filesystem::path& output) {
  std::filesystem::path p = output;
  p += ".checkpoint";
  return p;
}

namespace {

std::string exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// Everything the chunk results depend on; a checkpoint resumes only into the same.
std::string fingerprint(const MapBuildArgs& args, const RobotSetup& setup, const BuildPlan& plan) {
  std::ostringstream s;
  const KinematicChain& chain = *setup.chain;
  s << "urdf_sha256=" << setup.urdf_sha256 << ";base=" << chain.base_link()
    << ";tip=" << chain.tip_link() << ";tool=";
  const Pose& T = chain.tool_offset();
  for (Eigen::Index i = 0; i < 3; ++i) {
    for (Eigen::Index j = 0; j < 4; ++j) {
      s << exact(T.matrix()(i, j)) << ',';
    }
  }
  for (const auto& [joint, value] : setup.robot->chain_options.fixed_joint_positions) {
    s << ";joint " << joint << '=' << exact(value);
  }
  s << ";solver=" << setup.solver->name() << '(' << args.ik << ");collision=" << setup.collision
    << ";resolution=" << exact(plan.sphere_radius_m) << ";region=" << plan.region
    << ";voxels=" << plan.centres.size() << ";excluded=" << plan.excluded
    << ";sampling=" << to_string(plan.sampling) << ";chunk=" << plan.chunk_voxels
    << ";all_solutions=" << (args.all_solutions ? 1 : 0) << ";version=" << kToolVersion;
  return s.str();
}

constexpr std::array<const char*, 5> kClassNames{"red      (D < 20)", "yellow   (20 <= D < 40)",
                                                 "green    (40 <= D < 60)",
                                                 "sky blue (60 <= D < 80)", "blue     (D >= 80)"};

std::vector<std::size_t> done_chunks(const BuildState& state) {
  std::vector<std::size_t> done;
  for (std::size_t c = 0; c < state.done.size(); ++c) {
    if (state.done[c] != 0) {
      done.push_back(c);
    }
  }
  return done;
}

}  // namespace

std::optional<ReachabilityMap> build_map(const MapBuildArgs& args, RobotSetup& setup,
                                         const std::filesystem::path& output) {
  const KinematicChain& chain = *setup.chain;
  PlanOptions plan_options;
  plan_options.resolution_m = args.resolution_m;
  plan_options.radius_m = args.radius_m;
  plan_options.shape = args.ball ? RegionShape::Ball : RegionShape::Cube;
  plan_options.reuleaux_lattice = args.grid == "reuleaux";
  plan_options.sampling = parse_sampling(args.samples);
  plan_options.chunk_voxels = args.chunk_voxels;
  plan_options.exclude_voxel = make_body_voxel_filter(*setup.robot, chain);
  if (!(args.max_memory_gib > 0.0)) {
    throw Error("--max-memory must be > 0 GiB");
  }
  plan_options.max_memory_bytes = static_cast<std::uint64_t>(
      args.max_memory_gib * static_cast<double>(std::uint64_t{1} << 30U));
  const BuildPlan plan = make_build_plan(plan_options, chain.reach_radius(), chain.dof());
  io::check_writable(output);
  if (!setup.solver) {
    add_solver(setup, args.ik, args.no_collision);
  }

  const std::filesystem::path checkpoint = checkpoint_path(output);
  const std::string print = fingerprint(args, setup, plan);
  BuildState state = make_build_state(plan);
  std::error_code ec;
  if (std::filesystem::exists(checkpoint, ec)) {
    if (!args.resume) {
      throw Error(checkpoint.string() +
                  ": a checkpoint of an unfinished build exists; continue it with --resume or "
                  "remove it");
    }
    io::load_checkpoint(checkpoint, plan, state, print, chain.dof());
    std::cerr << "resuming: " << state.done_count() << " of " << plan.chunk_count()
              << " chunks already done\n";
  } else if (args.resume) {
    std::cerr << "warning: no checkpoint " << checkpoint.string() << "; starting from scratch\n";
  }

  std::cerr << "map: " << plan.centres.size() << " voxels x " << plan.offsets.rotation.size()
            << " poses (" << plan.region << ", resolution " << plan.sphere_radius_m << " m), IK "
            << setup.solver->name() << ", collision " << setup.collision << '\n';
  const InterruptGuard interrupt;
  ProgressBar bar(true);
  BuildOptions options;
  options.threads = args.threads;
  options.store_all_solutions = args.all_solutions;
  options.validator = setup.validator.get();
  options.cancel = &interrupt.flag();
  options.on_progress = [&](const BuildProgress& p) { bar.update(p); };
  options.checkpoint_interval_s = args.checkpoint_interval_s;
  options.on_checkpoint = [&](std::span<const std::size_t> done) {
    io::save_checkpoint(checkpoint, plan, state, done, print, chain.dof());
  };
  const auto t0 = std::chrono::steady_clock::now();
  const BuildStatus status = run_build(chain, *setup.solver, plan, state, options);
  bar.finish();
  if (status == BuildStatus::Cancelled) {
    const std::vector<std::size_t> done = done_chunks(state);
    io::save_checkpoint(checkpoint, plan, state, done, print, chain.dof());
    std::cerr << "interrupted: " << done.size() << " of " << plan.chunk_count()
              << " chunks done, saved to " << checkpoint.string()
              << "; run the same command with --resume to continue\n";
    return std::nullopt;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  MapMetadata m;
  m.robot_name = setup.robot->model.name();
  m.urdf_sha256 = setup.urdf_sha256;
  m.base_link = chain.base_link();
  m.tip_link = chain.tip_link();
  m.T_tip_tool = chain.tool_offset();
  m.joint_names = chain.joint_names();
  m.solver = std::string(setup.solver->name());
  m.collision = setup.collision;
  m.tool_version = kToolVersion;
  ReachabilityMap map = assemble_map(plan, state, chain.dof(), m);
  const double sampled =
      static_cast<double>(plan.centres.size()) * static_cast<double>(plan.offsets.rotation.size());
  std::cerr << "built in " << std::fixed << std::setprecision(2) << seconds << " s ("
            << std::setprecision(0) << sampled / std::max(seconds, 1e-9)
            << " poses/s): " << map.spheres.size() << " reachable spheres, " << map.poses.size()
            << " reachable poses of " << sampled << '\n'
            << std::defaultfloat << std::setprecision(6);
  return map;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = io::partial_path(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error(path.string() +
                  ": cannot create the file (does its folder exist and is it "
                  "writable?)");
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Error(path.string() + ": cannot write the file (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(path.string() + ": cannot move the finished file into place");
  }
}

std::string histogram_text(const ReachabilityMap& map) {
  const std::vector<std::size_t> counts = class_histogram(map);
  std::ostringstream s;
  const double total = static_cast<double>(std::max<std::size_t>(map.spheres.size(), 1));
  for (std::size_t c = 0; c < counts.size(); ++c) {
    s << "  " << std::left << std::setw(24) << kClassNames[c] << std::right << std::setw(9)
      << counts[c] << "  " << std::fixed << std::setprecision(1)
      << 100.0 * static_cast<double>(counts[c]) / total << "%\n"
      << std::defaultfloat << std::setprecision(6);
  }
  return s.str();
}

}  // namespace reuleaux::cli
