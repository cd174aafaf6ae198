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
  bool record = false;
};

void print_rate(const char* name, double rate, const Interval& ci) {
  std::cout << "  " << std::left << std::setw(16) << name << std::right << rate << "  [" << ci.lower
            << ", " << ci.upper << "]\n";
}

void print_set(const char* title, const ConfusionCounts& c) {
  std::cout << title << " (" << c.total() << " poses):\n  confusion:      TP " << c.true_positive
            << "  FP " << c.false_positive << "  TN " << c.true_negative << "  FN "
            << c.false_negative << '\n';
  print_rate("accuracy:", c.accuracy(), c.accuracy_interval());
  print_rate("precision:", c.precision(), c.precision_interval());
  print_rate("recall:", c.recall(), c.recall_interval());
  print_rate("false pos rate:", c.false_positive_rate(), c.false_positive_rate_interval());
}

int run_evaluate(const EvaluateArgs& args) {
  ReachabilityMap map = io::load_map(args.file);
  const RobotSetup setup = setup_robot_for_map(args.robot, map, args.ik, args.no_collision);
  EvaluationOptions options;
  options.samples = args.samples;
  options.fk_samples = args.samples;
  options.seed = args.seed;
  options.threads = args.threads;
  options.validator = setup.validator.get();
  const auto t0 = std::chrono::steady_clock::now();
  const EvaluationResult r = evaluate_map(map, *setup.chain, *setup.solver, options);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << std::fixed << std::setprecision(4) << "positions:      [" << r.box_min.transpose()
            << "] .. [" << r.box_max.transpose() << "] m\n"
            << "exact answer:   IK " << setup.solver->name() << ", collision " << setup.collision
            << "\nintervals:      Wilson 95 %\n";
  print_set("uniform poses (positions uniform in the box, orientations uniform)", r.uniform);
  print_set("fk poses (forward kinematics of random in-limit configurations)",
            r.forward_kinematics);
  std::cout << "time:           " << std::setprecision(2) << s << " s\n";
  if (args.record) {
    map.metadata.evaluations = evaluation_records(
        r, args.seed, "ik=" + std::string(setup.solver->name()) + ",collision=" + setup.collision);
    io::save_map(map, args.file);
    std::cout << "recorded in:    " << args.file << '\n';
  }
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
  sub->add_option("--samples", args->samples, "Random poses per set (uniform and fk)")
      ->capture_default_str();
  sub->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  sub->add_option("--threads", args->threads, "Worker threads (0: all cores)");
  sub->add_flag("--record", args->record,
                "Record the evaluation in the map file (shown by map info)");
  sub->callback([&run, args] { run = [args] { return run_evaluate(*args); }; });
}

}  // namespace reuleaux::cli
