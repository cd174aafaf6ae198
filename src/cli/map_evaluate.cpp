// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map evaluate: a map's predictions against exact IK on random poses.

#include "reuleaux/io/map_file.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"

#include "format.hpp"
#include "json.hpp"
#include "map_commands.hpp"
#include "map_options.hpp"

#include <chrono>
#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct EvaluateArgs {
  std::string file;
  RobotArgs robot;
  SolverArgs solver;
  std::size_t samples = 100000;
  std::uint64_t seed = 1;
  std::size_t threads = 0;
  bool json = false;
};

int run_evaluate(const EvaluateArgs& args) {
  const ReachabilityMap map = io::load_map(args.file);
  std::vector<std::string> notes;
  const auto arm = pipeline::make_arm_for_map(robot_request(args.robot), map.metadata,
                                              arm_options(args.solver), notes);
  print_warnings(arm->robot().warnings);
  print_warnings(notes);
  MapEvaluationOptions options;
  options.samples = args.samples;
  options.seed = args.seed;
  options.threads = args.threads;
  const auto t0 = std::chrono::steady_clock::now();
  const EvaluationResult r = pipeline::evaluate_accuracy(*arm, map, options);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.json) {
    Json j;
    j["file"] = args.file;
    j["samples"] = r.total();
    j["seed"] = args.seed;
    j["box_min"] = {r.box_min.x(), r.box_min.y(), r.box_min.z()};
    j["box_max"] = {r.box_max.x(), r.box_max.y(), r.box_max.z()};
    j["solver"] = std::string(arm->solver().name());
    j["collision"] = arm->collision();
    j["true_positive"] = r.true_positive;
    j["false_positive"] = r.false_positive;
    j["true_negative"] = r.true_negative;
    j["false_negative"] = r.false_negative;
    j["accuracy"] = r.accuracy();
    j["precision"] = r.precision();
    j["recall"] = r.recall();
    j["false_positive_rate"] = r.false_positive_rate();
    j["seconds"] = s;
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }
  const auto box = [](const Vector3& v) {
    return format_number(v.x(), 4) + " " + format_number(v.y(), 4) + " " + format_number(v.z(), 4);
  };
  std::cout << "samples:        " << r.total() << " random poses, positions in [" << box(r.box_min)
            << "] .. [" << box(r.box_max) << "] m, orientations uniform\n"
            << "exact answer:   IK " << arm->solver().name() << ", collision " << arm->collision()
            << "\nconfusion:      TP " << r.true_positive << "  FP " << r.false_positive << "  TN "
            << r.true_negative << "  FN " << r.false_negative
            << "\naccuracy:       " << format_fixed(r.accuracy(), 4)
            << "\nprecision:      " << format_fixed(r.precision(), 4)
            << "\nrecall:         " << format_fixed(r.recall(), 4)
            << "\nfalse pos rate: " << format_fixed(r.false_positive_rate(), 4)
            << "\ntime:           " << format_fixed(s, 2) << " s\n";
  return kExitOk;
}

}  // namespace

void add_map_evaluate(CLI::App& map, Action& run) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* sub = map.add_subcommand(
      "evaluate", "Accuracy, precision, recall and false-positive rate of a map against exact IK");
  sub->add_option("file", args->file, "Reachability map (HDF5)")->required();
  add_robot_options(*sub, args->robot, RobotPositional::Allowed);
  add_solver_options(*sub, args->solver);
  sub->add_option("--samples", args->samples, "Random poses")->check(CLI::PositiveNumber);
  sub->add_option("--seed", args->seed, "Random seed");
  sub->add_option("--threads", args->threads, "Worker threads (0: all cores)");
  sub->add_flag("--json", args->json, "Print JSON (schema in docs/json.md)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_evaluate(*args); }; });
}

}  // namespace reuleaux::cli
