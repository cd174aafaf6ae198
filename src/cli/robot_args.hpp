// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Command-line options shared by every subcommand that loads a robot and a chain.

#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/semantic_model.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace reuleaux::cli {

struct RobotArgs {
  std::string urdf;
  std::string srdf;
  std::string group;
  std::string base;
  std::string tip;
  std::vector<double> tool;  ///< x y z roll pitch yaw (m, rad)
  std::vector<std::string> package_paths;
  std::vector<std::string> fixed_joints;  ///< NAME=VALUE
  std::string acm;                        ///< allowed-collision matrix file
};

/// Adds ROBOT.urdf and --srdf/--group/--base/--tip/--tool/--package-path/--joint to `app`.
void add_robot_options(CLI::App& app, RobotArgs& args);

/// The same options without the ROBOT.urdf positional (for commands that take the robot
/// elsewhere, e.g. `map query FILE --robot ROBOT.urdf`).
void add_chain_options(CLI::App& app, RobotArgs& args);

/// The loaded robot and the chain the options select.
struct LoadedRobot {
  RobotModel model;
  std::optional<SemanticModel> srdf;
  ChainOptions chain_options;
  std::vector<std::string> warnings;
  std::string chain_origin;  ///< how the chain was chosen ("--base/--tip", "SRDF group 'arm'")
  std::string acm_file;      ///< --acm, empty when not given
};

/// Loads the URDF (and SRDF) and resolves the chain. Throws reuleaux::Error on bad input. The
/// package path is the --package-path folders followed by ROS_PACKAGE_PATH.
[[nodiscard]] LoadedRobot load_robot(const RobotArgs& args);

}  // namespace reuleaux::cli
