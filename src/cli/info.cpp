// SPDX-License-Identifier: BSD-3-Clause
// reuleaux info: the robot's chain, joints, limits and reach.

#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/chain_selection.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/reach.hpp"

#include "commands.hpp"
#include "format.hpp"
#include "json.hpp"
#include "options.hpp"

#include <iostream>
#include <memory>
#include <numbers>

namespace reuleaux::cli {
namespace {

struct InfoArgs {
  RobotArgs robot;
  bool json = false;
};

std::string limits_text(const ChainJoint& cj, JointType type) {
  if (type == JointType::Prismatic) {
    return "[" + format_fixed(cj.lower, 4) + ", " + format_fixed(cj.upper, 4) + "] m";
  }
  const double deg = 180.0 / std::numbers::pi;
  std::string s = "[" + format_fixed(cj.lower, 4) + ", " + format_fixed(cj.upper, 4) + "] rad = [" +
                  format_fixed(cj.lower * deg, 1) + ", " + format_fixed(cj.upper * deg, 1) +
                  "] deg";
  if (type == JointType::Continuous) {
    s += " (continuous)";
  }
  return s;
}

int run_info(const InfoArgs& args) {
  const auto robot = pipeline::load_robot(robot_request(args.robot));
  print_warnings(robot->warnings);
  const KinematicChain chain(robot->model, robot->chain_options);
  const RobotModel& model = robot->model;

  std::size_t movable = 0;
  std::size_t collision_shapes = 0;
  for (const Joint& j : model.joints()) {
    movable += j.type == JointType::Fixed ? 0U : 1U;
  }
  for (const Link& l : model.links()) {
    collision_shapes += l.collision.size();
  }
  std::string chosen = auto_family(chain);
  const auto fits = analytic_fits(chain);
  const std::string followers = followers_reason(chain);
  if (!followers.empty()) {
    chosen = "none";
  }
  // Without chain options the robot's candidate arm chains are listed, to choose from.
  const bool list_chains =
      args.robot.base.empty() && args.robot.tip.empty() && args.robot.group.empty();
  const std::vector<ArmChainCandidate> candidates =
      list_chains ? arm_chain_candidates(model, model.link_index(chain.base_link()),
                                         robot->srdf ? &*robot->srdf : nullptr)
                  : std::vector<ArmChainCandidate>{};

  if (args.json) {
    Json j;
    j["robot"] = model.name();
    j["source"] = model.source();
    j["links"] = model.links().size();
    j["joints"] = model.joints().size();
    j["movable_joints"] = movable;
    j["collision_shapes"] = collision_shapes;
    j["root_link"] = model.links()[model.root_link()].name;
    j["chain"] = {{"base_link", chain.base_link()},
                  {"tip_link", chain.tip_link()},
                  {"dof", chain.dof()},
                  {"origin", robot->chain_origin}};
    j["tool_offset"] = pose_json(chain.tool_offset());
    j["reach_radius_m"] = chain.reach_radius();
    j["workspace_reach_m"] = workspace_reach(chain);
    Json joints = Json::array();
    for (const ChainJoint& cj : chain.joints()) {
      const Joint& mj = model.joints()[cj.model_joint];
      joints.push_back({{"name", mj.name},
                        {"type", std::string(to_string(mj.type))},
                        {"lower", cj.lower},
                        {"upper", cj.upper}});
    }
    j["chain_joints"] = joints;
    Json families = Json::array();
    for (const auto& [family, fit] : fits) {
      families.push_back({{"family", family}, {"fits", fit.fits}, {"reason", fit.reason}});
    }
    j["ik"] = {{"analytic", families},
               {"numeric", followers.empty() ? Json("fits") : Json(followers)},
               {"auto", chosen}};
    Json arm_chains = Json::array();
    for (const ArmChainCandidate& c : candidates) {
      arm_chains.push_back({{"base_link", c.base_link},
                            {"tip_link", c.tip_link},
                            {"dof", c.dof},
                            {"why", c.why},
                            {"default", c.tip_link == chain.tip_link()}});
    }
    j["arm_chains"] = list_chains ? arm_chains : Json(nullptr);
    if (robot->srdf) {
      j["srdf"] = {{"groups", robot->srdf->groups.size()},
                   {"disabled_collision_pairs", robot->srdf->disabled_collisions.size()},
                   {"end_effectors", robot->srdf->end_effectors.size()}};
    } else {
      j["srdf"] = nullptr;
    }
    j["warnings"] = robot->warnings;
    std::cout << j.dump(2) << '\n';
    return kExitOk;
  }

  std::cout << "robot:        " << model.name() << " (" << model.source() << ")\n"
            << "tree:         " << count(model.links().size(), "link") << ", "
            << count(model.joints().size(), "joint") << " (" << movable << " movable), "
            << count(collision_shapes, "collision shape") << ", root '"
            << model.links()[model.root_link()].name << "'\n"
            << "chain:        " << chain.base_link() << " -> " << chain.tip_link() << " ("
            << chain.dof() << " DOF; " << robot->chain_origin << ")\n";
  if (list_chains) {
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
    std::cout << "tool offset:  " << pose_text(tool) << '\n';
  }
  std::cout << "reach radius: " << format_fixed(chain.reach_radius(), 3)
            << " m (upper bound: sum of offsets along the chain)\n"
            << "workspace:    " << format_fixed(workspace_reach(chain), 3)
            << " m (the tool's sampled reach with a safety margin; map create's default radius "
               "less one voxel)\n"
            << "joints:\n";
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const ChainJoint& cj = chain.joints()[i];
    const Joint& j = model.joints()[cj.model_joint];
    std::cout << "  " << i + 1 << "  " << j.name << "  " << to_string(j.type) << "  "
              << limits_text(cj, j.type) << '\n';
  }
  std::cout << "IK solvers:\n";
  for (const auto& [family, fit] : fits) {
    const char* fits_text =
        family == "shoulder" ? "fits (closed form, joint 7 swept)" : "fits (closed form)";
    std::cout << "  " << family << ": " << (fit.fits ? fits_text : fit.reason) << '\n';
  }
  std::cout << "  numeric: "
            << (followers.empty() ? "fits any chain (damped least squares with restarts)"
                                  : followers)
            << "\n  --ik auto uses: " << chosen << '\n';
  if (robot->srdf) {
    std::cout << "srdf:         " << count(robot->srdf->groups.size(), "group") << ", "
              << count(robot->srdf->disabled_collisions.size(), "disabled collision pair") << ", "
              << count(robot->srdf->end_effectors.size(), "end effector") << '\n';
  }
  return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, Action& run) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* sub = app.add_subcommand("info", "Print a robot's chain, joints, limits and reach");
  add_robot_options(*sub, args->robot, RobotPositional::Allowed);
  sub->add_flag("--json", args->json, "Print JSON (schema in docs/json.md)");
  set_house_style(*sub);
  sub->callback([&run, args] { run = [args] { return run_info(*args); }; });
}

}  // namespace reuleaux::cli
