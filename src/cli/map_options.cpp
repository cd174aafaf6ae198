// SPDX-License-Identifier: BSD-3-Clause
#include "map_options.hpp"

#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include "format.hpp"
#include "option_checks.hpp"
#include "progress.hpp"

#include <array>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace reuleaux::cli {

void add_map_build_options(CLI::App& app, MapBuildArgs& args) {
  add_robot_options(app, args.robot, RobotPositional::Allowed);
  app.add_option("--resolution", args.resolution_m, "Voxel edge = sphere radius (m)");
  app.add_option("--radius", args.radius_m,
                 "Half-width of the workspace cube or radius of the ball around the base (m); "
                 "0: the tool's reach (sampled, with a safety margin) + one voxel")
      ->check(finite_in(0.0, 1000.0));
  app.add_flag("--ball", args.ball, "Sample a ball of --radius instead of a cube");
  app.add_option("--grid", args.grid,
                 "centred: voxel centres at multiples of the resolution; reuleaux: the original "
                 "tool's lattice from -radius")
      ->check(CLI::IsMember({"centred", "reuleaux"}));
  add_solver_options(app, args.solver);
  app.add_option("--samples", args.samples,
                 "Poses per sphere: reuleaux50 or fibonacci:N[,rotations=K]");
  app.add_option("--threads", args.threads, "Worker threads (0: all cores)")
      ->check(count_in(0, 4096));
  app.add_flag("--resume", args.resume, "Continue from the output's checkpoint");
  app.add_flag("--all-solutions", args.all_solutions, "Store every valid IK solution per pose");
  app.add_option("--max-memory", args.max_memory_gib,
                 "Refuse builds estimated to need more memory than this (GiB)")
      ->check(finite_in(1e-6, 1e6));
  app.add_option("--checkpoint-every", args.checkpoint_interval_s, "Seconds between checkpoints")
      ->check(finite_in(0.001, 1e9));
  app.add_option("--chunk", args.chunk_voxels, "Voxels per unit of work")
      ->check(count_in(1, 1'000'000));
  app.add_option("--ik-budget", args.ik_budget,
                 "Numeric IK: iterations per pose (a pose that needs more counts as unreachable; "
                 "'reuleaux ik' and evaluations use 2000)")
      ->check(count_in(1, 1'000'000));
}

namespace {

/// 1234 as "1234", 1.22e6 as "1.22 M".
std::string large_count(std::uint64_t n) {
  return n < 100000 ? std::to_string(n) : format_number(static_cast<double>(n) / 1e6, 3) + " M";
}

/// 4.1 s, 8.5 min, 3.2 h.
std::string duration_text(double s) {
  if (s < 60.0) {
    return format_number(s, 2) + " s";
  }
  if (s < 7200.0) {
    return format_number(s / 60.0, 2) + " min";
  }
  return format_number(s / 3600.0, 2) + " h";
}

}  // namespace

std::string work_text(const pipeline::MapBuildPlanSummary& s, bool all_solutions) {
  std::size_t threads = 0;
  for (const std::size_t t : s.processes.threads) {
    threads += t;
  }
  std::ostringstream out;
  out << "work: " << count(s.voxels, "voxel") << " x " << count(s.poses_per_voxel, "pose") << " = "
      << large_count(s.poses) << " poses";
  if (s.poses_to_do < s.poses) {
    out << " (" << large_count(s.poses_to_do) << " to do)";
  }
  if (s.timed_poses > 0) {
    out << ", about " << duration_text(s.estimated_seconds) << " on " << count(threads, "thread");
  }
  out << ", at most " << format_number(static_cast<double>(s.estimated_bytes) / 1048576.0, 3)
      << " MiB";
  if (all_solutions) {
    out << " and all solutions";
  }
  return out.str();
}

std::optional<ReachabilityMap> build_map(const MapBuildArgs& args, const std::string& output,
                                         bool write, pipeline::WorkDistributor* distributor) {
  require_positive("--max-memory", args.max_memory_gib);
  io::check_output_is_not_input(output, {args.robot.urdf, args.robot.srdf, args.robot.acm});
  pipeline::MapBuildRequest request;
  request.resolution_m = args.resolution_m;
  request.radius_m = args.radius_m;
  request.shape = args.ball ? RegionShape::Ball : RegionShape::Cube;
  request.reuleaux_lattice = args.grid == "reuleaux";
  request.sampling = args.samples;
  request.chunk_voxels = args.chunk_voxels;
  request.max_memory_bytes = static_cast<std::uint64_t>(
      args.max_memory_gib * static_cast<double>(std::uint64_t{1} << 30U));
  request.threads = args.threads;
  request.store_all_solutions = args.all_solutions;
  if (write) {
    request.output = output;
  } else {
    request.checkpoint = pipeline::checkpoint_path(output);
  }
  request.resume = args.resume;
  request.checkpoint_interval_s = args.checkpoint_interval_s;
  request.evaluate_poses = args.evaluate;
  request.numeric_ik_budget = args.ik_budget;

  pipeline::ArmOptions arm_opts = arm_options(args.solver);
  arm_opts.body_filter_model = true;  // the robot-body voxel filter needs it...
  arm_opts.convex_pieces = false;     // ...but not the checkers' convex pieces
  const auto arm = pipeline::make_arm(robot_request(args.robot), arm_opts);
  print_arm_notes(*arm);

  // Only the root of a shared build reports; the launcher stops a shared build.
  const bool root = distributor == nullptr || distributor->is_root();
  std::optional<InterruptGuard> interrupt;
  ProgressBar bar(root, progress_interval_from_environment());
  pipeline::MapBuildHooks hooks;
  hooks.distributor = distributor;
  if (distributor == nullptr) {
    hooks.cancel = &interrupt.emplace().flag();
  }
  if (root) {
    hooks.on_note = [](const std::string& note) { std::cerr << note << '\n'; };
    hooks.on_start = [&args](const pipeline::MapBuildPlanSummary& s) {
      std::cout << to_string(s.processes) << std::endl;
      std::cerr << "map: " << count(s.voxels, "voxel") << " x " << count(s.poses_per_voxel, "pose")
                << " (" << s.region;
      if (s.reach_m > 0.0) {
        std::cerr << ": the tool's reach " << format_number(s.reach_m, 3)
                  << " m with a safety margin, plus one voxel";
      }
      std::cerr << "; resolution " << format_number(s.resolution_m) << " m), IK " << s.solver
                << ", collision " << s.collision << '\n'
                << work_text(s, args.all_solutions) << '\n';
    };
    hooks.on_progress = [&](const BuildProgress& p) { bar.update(p); };
  }
  const pipeline::MapBuildResult result = pipeline::build_reachability_map(*arm, request, hooks);
  bar.finish();
  if (!root) {
    return std::nullopt;
  }
  if (result.status == BuildStatus::Cancelled) {
    std::cerr << "interrupted: " << result.poses_done << " of " << result.poses_sampled
              << " poses (" << result.chunks_done << " of " << result.chunks_total
              << " chunks) done, saved to " << result.checkpoint.string()
              << "; run the same command with --resume to continue\n";
    return std::nullopt;
  }
  const ReachabilityMap& map = *result.map;
  const double sampled = static_cast<double>(result.poses_sampled);
  std::cerr << "built in " << format_fixed(result.seconds, 2) << " s ("
            << format_fixed(sampled / std::max(result.seconds, 1e-9), 0)
            << " poses/s): " << count(map.spheres.size(), "reachable sphere") << ", "
            << map.poses.size() << " reachable poses of " << result.poses_sampled << '\n';
  if (result.evaluation) {
    std::cerr << "evaluated in " << format_fixed(result.evaluation_seconds, 2) << " s on "
              << result.evaluation->uniform.total() << " uniform and "
              << result.evaluation->forward_kinematics.total() << " fk poses\n";
  }
  return result.map;
}

namespace {

void print_rate(const char* name, double rate, const Interval& ci) {
  std::cout << "  " << std::left << std::setw(16) << name << std::right << format_fixed(rate, 4)
            << "  [" << format_fixed(ci.lower, 4) << ", " << format_fixed(ci.upper, 4) << "]\n";
}

}  // namespace

void print_evaluation_set(const std::string& title, const ConfusionCounts& c) {
  std::cout << title << " (" << count(c.total(), "pose") << "):\n  confusion:      TP "
            << c.true_positive << "  FP " << c.false_positive << "  TN " << c.true_negative
            << "  FN " << c.false_negative << '\n';
  print_rate("accuracy:", c.accuracy(), c.accuracy_interval());
  print_rate("precision:", c.precision(), c.precision_interval());
  print_rate("recall:", c.recall(), c.recall_interval());
  print_rate("false pos rate:", c.false_positive_rate(), c.false_positive_rate_interval());
}

std::string evaluation_set_title(const std::string& pose_set) {
  if (pose_set == "uniform") {
    return "uniform poses (positions uniform in the box, orientations uniform)";
  }
  if (pose_set == "fk") {
    return "fk poses (forward kinematics of random in-limit configurations)";
  }
  return pose_set + " poses";
}

namespace {

constexpr std::array<const char*, 5> kClassNames{"red      (D < 20)", "yellow   (20 <= D < 40)",
                                                 "green    (40 <= D < 60)",
                                                 "sky blue (60 <= D < 80)", "blue     (D >= 80)"};

}  // namespace

std::string histogram_text(const ReachabilityMap& map) {
  const std::vector<std::size_t> counts = class_histogram(map);
  std::ostringstream s;
  const double total = static_cast<double>(std::max<std::size_t>(map.spheres.size(), 1));
  for (std::size_t c = 0; c < counts.size(); ++c) {
    s << "  " << std::left << std::setw(24) << kClassNames[c] << std::right << std::setw(9)
      << counts[c] << "  " << format_fixed(100.0 * static_cast<double>(counts[c]) / total, 1)
      << "%\n";
  }
  return s.str();
}

void print_recorded_evaluations(const std::vector<MapEvaluationRecord>& records) {
  if (records.empty()) {
    return;
  }
  std::cout << "evaluation against exact IK (" << records.front().exact
            << "; Wilson 95 % intervals), recorded in the file:\n";
  for (const MapEvaluationRecord& r : records) {
    print_evaluation_set(evaluation_set_title(r.pose_set), r.counts);
  }
  for (const std::string& w : evaluation_warnings(records)) {
    std::cerr << "warning: " << w << '\n';
  }
}

}  // namespace reuleaux::cli
