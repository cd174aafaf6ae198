// SPDX-License-Identifier: BSD-3-Clause
// reuleaux ik: every IK solution of one tool pose (a debugging aid).

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "commands.hpp"
#include "option_checks.hpp"
#include "robot_args.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace reuleaux::cli {
namespace {

struct IkArgs {
  RobotArgs robot;
  std::vector<double> pose;  ///< x y z qx qy qz qw
  std::string solver = "auto";
  std::size_t max_solutions = 16;
};

Pose pose_from_args(const std::vector<double>& v) {
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  for (double x : v) {
    if (!std::isfinite(x)) {
      throw Error("--pose: every value must be a finite number");
    }
  }
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    throw Error("--pose: quaternion (" + std::to_string(v[3]) + ", " + std::to_string(v[4]) + ", " +
                std::to_string(v[5]) + ", " + std::to_string(v[6]) + ") has norm " +
                std::to_string(norm) + ", expected 1 (x y z qx qy qz qw)");
  }
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Vector3(v[0], v[1], v[2]);
  return T;
}

int run_ik(const IkArgs& args) {
  const LoadedRobot robot = load_robot(args.robot);
  const KinematicChain chain(robot.model, robot.chain_options);
  const Pose target = pose_from_args(args.pose);
  IkSolverOptions options;
  options.numeric.max_solutions = args.max_solutions;  // a numeric search stops after this many
  const std::unique_ptr<IkSolver> solver = make_ik_solver(chain, args.solver, options);
  const std::unique_ptr<IkWorkspace> ws = solver->make_workspace();
  IkResult result;
  solver->solve(target, *ws, result);

  std::cout << "chain:     " << chain.base_link() << " -> " << chain.tip_link() << " ("
            << chain.dof() << " DOF)\n"
            << "solver:    " << solver->name()
            << (solver->exhaustive() ? " (all solutions)" : " (numeric search)") << '\n'
            << "status:    " << to_string(result.status) << ", " << result.count
            << " solution(s)\n";
  if (result.count == 0) {
    return 0;  // unreachable is an answer, not an error
  }
  std::cout << "joints:   ";
  for (const std::string& name : chain.joint_names()) {
    std::cout << ' ' << name;
  }
  std::cout << '\n';
  KinematicsWorkspace fk(chain);
  for (std::size_t k = 0; k < result.count; ++k) {
    const Pose T = forward_kinematics(chain, result.solution(k), fk);
    const double dp = (T.translation() - target.translation()).norm();
    const double dr = Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle();
    std::printf("%3zu ", k + 1);
    for (Eigen::Index i = 0; i < result.solution(k).size(); ++i) {
      std::printf(" %9.5f", result.solution(k)[i]);
    }
    std::printf("   |FK - target| = %.1e m, %.1e rad\n", dp, dr);
  }
  return 0;
}

}  // namespace

void add_ik_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<IkArgs>();
  CLI::App* sub = app.add_subcommand("ik", "Print every IK solution of a tool pose");
  add_robot_options(*sub, args->robot);
  sub->add_option("--pose", args->pose,
                  "Tool pose in the chain's base frame: x y z qx qy qz qw (m, unit quaternion)")
      ->expected(7)
      ->required();
  sub->add_option("--ik", args->solver, "IK solver: auto, ur, opw, numeric or ikfast:LIBRARY");
  sub->add_option("--max-solutions", args->max_solutions,
                  "Distinct solutions a numeric search looks for before it stops")
      ->check(count_in(1, 100'000));
  sub->callback([&run, args] { run = [args] { return run_ik(*args); }; });
}

}  // namespace reuleaux::cli
