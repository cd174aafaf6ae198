// SPDX-License-Identifier: BSD-3-Clause
#include "robot_args.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include <cstdlib>

namespace reuleaux::cli {

void add_robot_options(CLI::App& app, RobotArgs& args) {
  app.add_option("robot", args.urdf, "Robot description (URDF)")->required();
  add_chain_options(app, args);
}

void add_chain_options(CLI::App& app, RobotArgs& args) {
  app.add_option("--srdf", args.srdf, "Semantic description (SRDF): groups, collision pairs");
  app.add_option("--group", args.group, "SRDF planning group naming the chain");
  app.add_option("--base", args.base, "Base link of the chain (default: the root link)");
  app.add_option("--tip", args.tip,
                 "Tip link of the chain (default: the end of the longest chain below the base)");
  app.add_option("--tool", args.tool,
                 "Tool offset after the tip: x y z roll pitch yaw (m, rad; fixed-axis XYZ)")
      ->expected(6);
  app.add_option("--package-path", args.package_paths,
                 "Folder searched for package:// URIs (repeatable; ROS_PACKAGE_PATH is appended)");
  app.add_option("--joint", args.fixed_joints,
                 "Position of a joint outside the chain, NAME=VALUE (rad or m; repeatable)");
  app.add_option("--acm", args.acm,
                 "Allowed-collision matrix from 'reuleaux collision analyse' (default: adjacent "
                 "links and the SRDF's pairs)");
}

LoadedRobot load_robot(const RobotArgs& args) {
  io::UrdfLoadOptions options;
  for (const std::string& p : args.package_paths) {
    options.package_paths.emplace_back(p);
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    for (auto& p : io::split_path_list(env)) {
      options.package_paths.push_back(std::move(p));
    }
  }
  io::UrdfLoadResult loaded = io::load_urdf(args.urdf, options);
  LoadedRobot robot{std::move(loaded.model),    std::nullopt, {},
                    std::move(loaded.warnings), "",           args.acm};
  if (!args.srdf.empty()) {
    robot.srdf = io::load_srdf(args.srdf, robot.model);
  }

  ChainOptions& chain = robot.chain_options;
  if (!args.group.empty()) {
    if (!robot.srdf) {
      throw Error("--group '" + args.group + "' needs an SRDF (--srdf)");
    }
    const PlanningGroup* group = robot.srdf->find_group(args.group);
    if (group == nullptr) {
      throw Error(robot.srdf->source + ": no planning group named '" + args.group + "'");
    }
    const auto links = group_chain(*robot.srdf, *group, robot.model);
    if (!links) {
      throw Error(robot.srdf->source + ": planning group '" + args.group +
                  "' does not name a single chain");
    }
    chain.base_link = links->first;
    chain.tip_link = links->second;
    robot.chain_origin = "SRDF group '" + args.group + "'";
  }
  if (!args.base.empty()) {
    chain.base_link = args.base;
  }
  if (!args.tip.empty()) {
    chain.tip_link = args.tip;
  }
  if (chain.base_link.empty()) {
    chain.base_link = robot.model.links()[robot.model.root_link()].name;
  }
  if (chain.tip_link.empty()) {
    chain.tip_link = default_tip_link(robot.model, robot.model.link_index(chain.base_link));
    robot.chain_origin = "longest chain below '" + chain.base_link + "' (give --tip to choose)";
  } else if (robot.chain_origin.empty() || !args.base.empty() || !args.tip.empty()) {
    robot.chain_origin =
        args.group.empty() ? "--base/--tip" : robot.chain_origin + ", --base/--tip";
  }
  if (!args.tool.empty()) {
    const auto& t = args.tool;
    chain.T_tip_tool = Pose::Identity();
    chain.T_tip_tool.translation() = Vector3(t[0], t[1], t[2]);
    chain.T_tip_tool.linear() =
        (Eigen::AngleAxisd(t[5], Vector3::UnitZ()) * Eigen::AngleAxisd(t[4], Vector3::UnitY()) *
         Eigen::AngleAxisd(t[3], Vector3::UnitX()))
            .toRotationMatrix();
  }
  for (const std::string& entry : args.fixed_joints) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw Error("--joint '" + entry + "': expected NAME=VALUE");
    }
    char* end = nullptr;
    const std::string value = entry.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size()) {
      throw Error("--joint '" + entry + "': value '" + value + "' is not a number");
    }
    chain.fixed_joint_positions[entry.substr(0, eq)] = v;
  }
  return robot;
}

}  // namespace reuleaux::cli
