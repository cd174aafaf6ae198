// SPDX-License-Identifier: BSD-3-Clause
// reuleaux info: the robot's chain, joints, limits and reach.

#include "reuleaux/robot/chain_selection.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include "commands.hpp"
#include "robot_args.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>

namespace reuleaux::cli {
namespace {

std::string format(const char* fmt, double a, double b) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, a, b);
  return buffer;
}

int run_info(const RobotArgs& args) {
  const LoadedRobot robot = load_robot(args);
  for (const std::string& w : robot.warnings) {
    std::cerr << "warning: " << w << '\n';
  }
  const KinematicChain chain(robot.model, robot.chain_options);
  const RobotModel& model = robot.model;

  std::size_t movable = 0;
  std::size_t collision_shapes = 0;
  for (const Joint& j : model.joints()) {
    movable += j.type == JointType::Fixed ? 0U : 1U;
  }
  for (const Link& l : model.links()) {
    collision_shapes += l.collision.size();
  }
  std::cout << "robot:        " << model.name() << " (" << model.source() << ")\n"
            << "tree:         " << model.links().size() << " links, " << model.joints().size()
            << " joints (" << movable << " movable), " << collision_shapes
            << " collision shapes, root '" << model.links()[model.root_link()].name << "'\n"
            << "chain:        " << chain.base_link() << " -> " << chain.tip_link() << " ("
            << chain.dof() << " DOF; " << robot.chain_origin << ")\n";
  if (args.base.empty() && args.tip.empty() && args.group.empty()) {
    const auto candidates = arm_chain_candidates(model, model.link_index(chain.base_link()),
                                                 robot.srdf ? &*robot.srdf : nullptr);
    std::cout << "arm chains:   " << candidates.size() << " to tool frames below '"
              << chain.base_link() << "' (choose with --base/--tip)\n";
    for (const ArmChainCandidate& c : candidates) {
      std::cout << "  " << c.base_link << " -> " << c.tip_link << " (" << c.dof << " DOF; " << c.why
                << ")" << (c.tip_link == chain.tip_link() ? "  [default]" : "") << '\n';
    }
  }
  const Pose& tool = chain.tool_offset();
  if (tool.isApprox(Pose::Identity())) {
    std::cout << "tool offset:  none\n";
  } else {
    const Eigen::Quaterniond q(tool.linear());
    std::cout << "tool offset:  xyz " << tool.translation().transpose() << " m, quaternion xyzw "
              << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  std::cout << "reach radius: "
            << format("%.3f m (upper bound: sum of offsets along the chain)", chain.reach_radius(),
                      0.0)
            << '\n';
  std::cout << "joints:\n";
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const ChainJoint& cj = chain.joints()[i];
    const Joint& j = model.joints()[cj.model_joint];
    std::cout << "  " << i + 1 << "  " << j.name << "  " << to_string(j.type) << "  ";
    if (j.type == JointType::Prismatic) {
      std::cout << format("[%.4f, %.4f] m", cj.lower, cj.upper);
    } else {
      const double deg = 180.0 / std::numbers::pi;
      std::cout << format("[%.4f, %.4f] rad", cj.lower, cj.upper)
                << format(" = [%.1f, %.1f] deg", cj.lower * deg, cj.upper * deg);
      if (j.type == JointType::Continuous) {
        std::cout << " (continuous)";
      }
    }
    std::cout << '\n';
  }
  std::cout << "IK solvers:\n";
  std::string chosen = "numeric";
  for (const auto& [family, fit] : analytic_fits(chain)) {
    std::cout << "  " << family << ": " << (fit.fits ? "fits (closed form)" : fit.reason) << '\n';
    if (fit.fits && chosen == "numeric") {
      chosen = family;
    }
  }
  const std::string followers = followers_reason(chain);
  std::cout << "  numeric: "
            << (followers.empty() ? "fits any chain (damped least squares with restarts)"
                                  : followers)
            << "\n  --ik auto uses: " << (followers.empty() ? chosen : "none") << '\n';
  if (robot.srdf) {
    std::cout << "srdf:         " << robot.srdf->groups.size() << " groups, "
              << robot.srdf->disabled_collisions.size() << " disabled collision pairs, "
              << robot.srdf->end_effectors.size() << " end effectors\n";
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* sub = app.add_subcommand("info", "Print a robot's chain, joints, limits and reach");
  add_robot_options(*sub, *args);
  sub->callback([&run, args] { run = [args] { return run_info(*args); }; });
}

}  // namespace reuleaux::cli
