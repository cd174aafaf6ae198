// SPDX-License-Identifier: BSD-3-Clause
// reuleaux ik: every IK solution of one tool pose (a debugging aid).

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "batch.hpp"
#include "commands.hpp"
#include "format.hpp"
#include "json.hpp"
#include "option_checks.hpp"
#include "options.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

namespace reuleaux::cli {
namespace {

struct IkArgs {
  RobotArgs robot;
  std::vector<double> pose;  ///< x y z qx qy qz qw
  BatchArgs batch;           ///< --poses instead of --pose
  std::string solver = "auto";
  std::size_t max_solutions = 16;
  bool json = false;
  bool all_solutions = false;  ///< --poses: a row per solution instead of the first one
};

std::shared_ptr<const pipeline::Arm> ik_arm(const IkArgs& args) {
  pipeline::ArmOptions options;
  options.ik = args.solver;
  options.self_collision = false;
  options.ik_options.numeric.max_solutions = args.max_solutions;  // a numeric search stops here
  auto arm = pipeline::make_arm(robot_request(args.robot), options);
  print_warnings(arm->robot().warnings);
  return arm;
}

// Every pose of --poses: solved or not, how many solutions, and the first one (with
// --all-solutions every one, a row each) with its FK error.
int run_ik_batch(const IkArgs& args) {
  const PoseBatch input = read_pose_batch(args.batch.poses);
  const auto arm = ik_arm(args);
  const KinematicChain& chain = arm->chain();
  const IkSolver& solver = arm->solver();
  AnswerTable table;
  table.columns = {"index", "name", "solved", "solutions", "status"};
  if (args.all_solutions) {
    table.columns.emplace_back("solution");
  }
  for (const std::string& joint : chain.joint_names()) {
    table.columns.push_back("q_" + joint);
  }
  table.columns.emplace_back("fk_error_m");
  // The rows of each pose (one, or one per solution), joined in input order after the loop.
  std::vector<std::vector<std::vector<Json>>> rows(input.poses.size());
  const ParallelOptions parallel{.threads = args.batch.threads, .chunk = 16};
  struct Workspace {
    std::unique_ptr<IkWorkspace> ik;
    std::unique_ptr<KinematicsWorkspace> fk;
    IkResult result;
  };
  std::vector<Workspace> workspaces(parallel_worker_count(input.poses.size(), parallel));
  std::atomic<std::size_t> solved{0};
  parallel_for(input.poses.size(), parallel, [&](std::size_t worker, std::size_t i) {
    Workspace& w = workspaces[worker];
    if (!w.ik) {
      w.ik = solver.make_workspace();
      w.fk = std::make_unique<KinematicsWorkspace>(chain);
    }
    solver.solve(input.poses[i], *w.ik, w.result);
    const std::vector<Json> head{Json(i), Json(input.names[i]), Json(w.result.count > 0),
                                 Json(w.result.count),
                                 Json(std::string(to_string(w.result.status)))};
    const std::size_t shown =
        args.all_solutions ? w.result.count : std::min<std::size_t>(1, w.result.count);
    for (std::size_t k = 0; k < shown; ++k) {
      std::vector<Json> row = head;
      if (args.all_solutions) {
        row.emplace_back(k);
      }
      const JointVector q = w.result.solution(k);
      for (Eigen::Index j = 0; j < q.size(); ++j) {
        row.emplace_back(q[j]);
      }
      const Pose T = forward_kinematics(chain, q, *w.fk);
      row.emplace_back((T.translation() - input.poses[i].translation()).norm());
      rows[i].push_back(std::move(row));
    }
    if (shown == 0) {
      std::vector<Json> row = head;
      row.resize(table.columns.size(), Json(nullptr));
      rows[i].push_back(std::move(row));
    } else {
      solved.fetch_add(1, std::memory_order_relaxed);
    }
  });
  for (std::vector<std::vector<Json>>& pose_rows : rows) {
    for (std::vector<Json>& row : pose_rows) {
      table.rows.push_back(std::move(row));
    }
  }
  write_answers(table, args.batch.output);
  if (!args.batch.output.empty()) {
    std::cout << "wrote " << args.batch.output << ": " << count(input.poses.size(), "pose") << ", "
              << solved.load() << " solved";
    if (args.all_solutions) {
      std::cout << ", "
                << count(table.rows.size() - (input.poses.size() - solved.load()), "solution");
    }
    std::cout << " (IK " << solver.name() << ", no collision check)\n";
  }
  return kExitOk;
}

int run_ik(const IkArgs& args) {
  if (args.all_solutions && args.batch.poses.empty()) {
    throw Error("--all-solutions is for --poses (--pose prints every solution)");
  }
  if (start_batch(args.batch, args.pose, "ik", {args.robot.urdf})) {
    return run_ik_batch(args);
  }
  const Pose target = pose_option(args.pose, "--pose");
  const auto arm = ik_arm(args);
  const KinematicChain& chain = arm->chain();
  const IkSolver& solver = arm->solver();
  const std::unique_ptr<IkWorkspace> ws = solver.make_workspace();
  IkResult result;
  solver.solve(target, *ws, result);
  const int status = result.count == 0 ? kExitNoAnswer : kExitOk;

  KinematicsWorkspace fk(chain);
  Json solutions = Json::array();
  std::vector<std::pair<double, double>> errors;
  for (std::size_t k = 0; k < result.count; ++k) {
    const Pose T = forward_kinematics(chain, result.solution(k), fk);
    errors.emplace_back((T.translation() - target.translation()).norm(),
                        Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle());
  }
  if (args.json) {
    Json j;
    j["chain"] = {
        {"base_link", chain.base_link()}, {"tip_link", chain.tip_link()}, {"dof", chain.dof()}};
    j["solver"] = {{"name", std::string(solver.name())},
                   {"exhaustive", solver.exhaustive()},
                   {"closed_form", solver.closed_form()}};
    j["pose"] = pose_json(target);
    j["status"] = std::string(to_string(result.status));
    j["solved"] = result.count > 0;
    j["joint_names"] = chain.joint_names();
    for (std::size_t k = 0; k < result.count; ++k) {
      solutions.push_back({{"q", vector_json(result.solution(k))},
                           {"fk_error_m", errors[k].first},
                           {"fk_error_rad", errors[k].second}});
    }
    j["solutions"] = solutions;
    std::cout << j.dump(2) << '\n';
    return status;
  }

  std::cout << "chain:     " << chain.base_link() << " -> " << chain.tip_link() << " ("
            << chain.dof() << " DOF)\n"
            << "solver:    " << solver.name()
            << (solver.exhaustive()
                    ? " (all solutions)"
                    : (solver.closed_form() ? " (closed form over sampled free joints)"
                                            : " (numeric search)"))
            << '\n'
            << "status:    " << to_string(result.status) << ", " << count(result.count, "solution")
            << '\n';
  if (result.count == 0) {
    return status;
  }
  std::cout << "joints:   ";
  for (const std::string& name : chain.joint_names()) {
    std::cout << ' ' << name;
  }
  std::cout << '\n';
  for (std::size_t k = 0; k < result.count; ++k) {
    std::printf("%3zu ", k + 1);
    for (Eigen::Index i = 0; i < result.solution(k).size(); ++i) {
      std::printf(" %9.5f", result.solution(k)[i] + 0.0);
    }
    std::printf("   |FK - target| = %.1e m, %.1e rad\n", errors[k].first, errors[k].second);
  }
  return status;
}

}  // namespace

void add_ik_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub =
      app.add_subcommand("ik", "Print every IK solution of a tool pose (exit 2: no solution)");
  add_robot_options(*sub, args->robot, RobotPositional::Allowed);
  CLI::Option* pose =
      sub->add_option("--pose", args->pose,
                      "Tool pose in the chain's base frame: x y z qx qy qz qw (m, unit quaternion)")
          ->expected(7);
  add_batch_options(*sub, args->batch, pose);
  sub->add_flag("--all-solutions", args->all_solutions,
                "With --poses: one row per solution (column 'solution'), not only the first");
  sub->add_option("--ik", args->solver,
                  "IK solver: auto, ur, opw, shoulder[:N], numeric or ikfast:LIBRARY");
  sub->add_option("--max-solutions", args->max_solutions,
                  "Distinct solutions a numeric search looks for before it stops")
      ->check(count_in(1, 100'000));
  sub->add_flag("--json", args->json, "Print JSON (schema in docs/json.md)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_ik(*args); }; });
}

}  // namespace reuleaux::cli
