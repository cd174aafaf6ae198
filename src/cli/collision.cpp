// SPDX-License-Identifier: BSD-3-Clause
// reuleaux collision analyse: the allowed-collision matrix of a robot, written as YAML.

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/robot/collision_analysis.hpp"

#include "commands.hpp"
#include "option_checks.hpp"
#include "robot_args.hpp"

#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct AnalyseArgs {
  RobotArgs robot;
  std::string output;
  std::size_t samples = 10000;
  std::uint64_t seed = 1;
  std::size_t threads = 0;
  bool hulls = false;
};

int run_analyse(const AnalyseArgs& args) {
  const LoadedRobot robot = load_robot(args.robot);
  for (const std::string& w : robot.warnings) {
    std::cerr << "warning: " << w << '\n';
  }
  const RobotModel& model = robot.model;
  const CollisionModel collision(model, io::load_collision_meshes(model));
  AllowedCollisionMatrix start;
  start.link_count = model.links().size();
  if (robot.srdf) {
    apply_srdf(start, *robot.srdf, model);
  }
  CollisionAnalysisOptions options;
  options.samples = args.samples;
  options.always_samples = std::min<std::size_t>(1000, args.samples);
  options.seed = args.seed;
  options.threads = args.threads;
  options.mesh_test = args.hulls ? MeshTest::ConvexPieces : MeshTest::Exact;
  const CollisionAnalysisResult result = analyse_self_collisions(model, collision, start, options);
  io::save_acm(args.output, result.acm, model, {args.samples, args.seed});

  std::cout << model.name() << ": " << result.acm.disabled.size() << " pairs disabled ("
            << start.disabled.size() << " from the SRDF, " << result.adjacent << " adjacent, "
            << result.default_state << " in collision by default, " << result.always
            << " always in collision, " << result.never << " never in collision in " << args.samples
            << " samples), " << result.checked << " pairs checked\n"
            << "written: " << args.output << '\n';
  return 0;
}

}  // namespace

void add_collision_command(CLI::App& app, Action& run) {
  CLI::App* sub = app.add_subcommand("collision", "Self-collision tools");
  sub->require_subcommand(1);
  auto args = std::make_shared<AnalyseArgs>();
  CLI::App* analyse = sub->add_subcommand(
      "analyse",
      "Find the link pairs that need no collision check (adjacent, never or always "
      "colliding) and write them as an allowed-collision file");
  analyse->alias("analyze");
  analyse->add_option("robot", args->robot.urdf, "Robot description (URDF)")->required();
  analyse->add_option("--srdf", args->robot.srdf,
                      "Semantic description (SRDF): its collision pairs are taken as given");
  analyse->add_option("--package-path", args->robot.package_paths,
                      "Folder searched for package:// URIs (repeatable; ROS_PACKAGE_PATH is "
                      "appended)");
  analyse->add_option("-o,--output", args->output, "Allowed-collision file to write (YAML)")
      ->required();
  analyse->add_option("--samples", args->samples, "Random configurations sampled")
      ->check(count_in(1, 100'000'000));
  analyse->add_option("--seed", args->seed, "Seed of the random configurations");
  analyse->add_option("--threads", args->threads, "Threads (0: all cores)")
      ->check(count_in(0, 4096));
  analyse->add_flag(
      "--hulls", args->hulls,
      "Decide on convex pieces of the meshes instead of the meshes (faster, conservative)");
  analyse->callback([&run, args] { run = [args] { return run_analyse(*args); }; });
}

}  // namespace reuleaux::cli
