// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Command-line options shared by the subcommands: the robot and its chain (the same in every
// command), the solver and collision switches, and the exit codes.

#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/robot.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace reuleaux::cli {

/// Exit status of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
/// The command ran, and the answer is "no": no IK solution, pose not reachable, no base found.
inline constexpr int kExitNoAnswer = 2;
/// Interrupted (Ctrl-C); a checkpoint was kept.
inline constexpr int kExitInterrupted = 130;

/// The text shown under every command's --help.
inline constexpr const char* kExitStatusHelp =
    "Exit status: 0 success, 1 error (the message names the file, item and value), 2 no answer "
    "(no IK solution, pose not reachable, no base reaches a task), 130 interrupted.";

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

/// Whether the robot may also be given as the command's first positional argument (commands
/// whose subject is the robot: `info ROBOT`, `ik ROBOT`, ...). `--robot FILE` works everywhere.
enum class RobotPositional { Allowed, NotAllowed };

/// Adds --robot (and the positional form when allowed), --srdf, --group, --base, --tip, --tool,
/// --package-path, --joint and --acm to `app`. `required`: the robot must be given.
void add_robot_options(CLI::App& app, RobotArgs& args, RobotPositional positional,
                       bool required = true);

/// The request the options describe. Throws reuleaux::Error on a malformed --joint. The
/// package path is the --package-path folders followed by ROS_PACKAGE_PATH.
[[nodiscard]] pipeline::RobotRequest robot_request(const RobotArgs& args);

struct SolverArgs {
  std::string ik = "auto";
  bool no_collision = false;
  bool adjacent_only = false;
};

/// Adds --ik, --no-collision and --adjacent-only.
void add_solver_options(CLI::App& app, SolverArgs& args);

/// The arm options of `args`.
[[nodiscard]] pipeline::ArmOptions arm_options(const SolverArgs& args);

/// Gives a subcommand the house style: defaults shown in --help, the exit-status footer.
void set_house_style(CLI::App& app);

/// Prints each line as "warning: LINE" (or "note: LINE") on standard error.
void print_warnings(const std::vector<std::string>& lines);
void print_notes(const std::vector<std::string>& lines);

/// The warnings of loading the robot (unless `robot_warnings` is false) and of building its arm,
/// and, when the arm skips the pairs of its automatic allowed-collision matrix, one note saying
/// so and where the matrix came from.
void print_arm_notes(const pipeline::Arm& arm, bool robot_warnings = true);

/// The pose of a `--pose x y z qx qy qz qw` option (m, unit quaternion). Throws reuleaux::Error
/// on a non-finite value or a quaternion whose norm is not 1 (within 1e-3).
[[nodiscard]] Pose pose_option(const std::vector<double>& v, const std::string& option);

/// Throws reuleaux::Error when `value` is not a finite number > 0 ("--NAME must be > 0, got V").
void require_positive(const std::string& option, double value);

}  // namespace reuleaux::cli
