// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map evaluate: a map's predictions against exact IK on random poses.

#include "reuleaux/analysis/map_evaluation.hpp"
#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"
#include "map_common.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct EvaluateArgs {
  std::string file;
  RobotArgs robot;
  std::string ik = "auto";
  bool no_collision = false;
  std::size_t samples = 100000;
  std::uint64_t seed = 1;
  std::size_t threads = 0;
};

int run_evaluate(const EvaluateArgs& args) {
  const ReachabilityMap map = io::load_map(args.file);
  const RobotSetup setup = setup_robot_for_map(args.robot, map, args.ik, args.no_collision);
  MapEvaluationOptions options;
  options.samples = args.samples;
  options.seed = args.seed;
  options.threads = args.threads;
  options.validator = setup.validator.get();
  const auto t0 = std::chrono::steady_clock::now();
  const EvaluationResult r = evaluate_map(map, *setup.chain, *setup.solver, options);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << std::fixed << std::setprecision(4) << "samples:        " << r.total()
            << " random poses, positions in [" << r.box_min.transpose() << "] .. ["
            << r.box_max.transpose() << "] m, orientations uniform\n"
            << "exact answer:   IK " << setup.solver->name() << ", collision " << setup.collision
            << "\nconfusion:      TP " << r.true_positive << "  FP " << r.false_positive << "  TN "
            << r.true_negative << "  FN " << r.false_negative
            << "\naccuracy:       " << r.accuracy() << "\nprecision:      " << r.precision()
            << "\nrecall:         " << r.recall() << "\nfalse pos rate: " << r.false_positive_rate()
            << "\ntime:           " << std::setprecision(2) << s << " s\n";
  return 0;
}

}  // namespace

void add_map_evaluate(CLI::App& map, Action& run) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* sub = map.add_subcommand(
      "evaluate", "Accuracy, precision, recall and false-positive rate of a map against exact IK");
  sub->add_option("file", args->file, "Reachability map (HDF5)")->required();
  sub->add_option("robot", args->robot.urdf, "Robot description (URDF)")->required();
  add_chain_options(*sub, args->robot);
  add_solver_options(*sub, args->ik, args->no_collision);
  sub->add_option("--samples", args->samples, "Random poses")->capture_default_str();
  sub->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  sub->add_option("--threads", args->threads, "Worker threads (0: all cores)");
  sub->callback([&run, args] { run = [args] { return run_evaluate(*args); }; });
}

}  // namespace reuleaux::cli
