// SPDX-License-Identifier: BSD-3-Clause
#include "options.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/pipeline/acm_cache.hpp"

#include "format.hpp"
#include "option_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace reuleaux::cli {

void add_robot_options(CLI::App& app, RobotArgs& args, RobotPositional positional, bool required) {
  CLI::Option* robot =
      app.add_option(positional == RobotPositional::Allowed ? "robot,--robot" : "--robot",
                     args.urdf, "Robot description (URDF)");
  if (required) {
    robot->required();
  }
  app.add_option("--srdf", args.srdf,
                 "Semantic description (SRDF): planning groups, collision pairs; its only "
                 "serial group is the chain when no --group, --base or --tip is given");
  app.add_option("--group", args.group, "SRDF planning group naming the chain");
  app.add_option("--base", args.base, "Base link of the chain (default: the root link)");
  app.add_option("--tip", args.tip,
                 "Tip link of the chain (default: the robot's tool frame, see 'reuleaux info')");
  app.add_option("--tool", args.tool,
                 "Tool offset after the tip: x y z roll pitch yaw (m, rad; fixed-axis XYZ)")
      ->expected(6)
      ->check(finite_in(-1e6, 1e6));
  app.add_option("--package-path", args.package_paths,
                 "Folder searched for package:// URIs (repeatable; ROS_PACKAGE_PATH is appended)");
  app.add_option("--joint", args.fixed_joints,
                 "Position of a joint outside the chain, NAME=VALUE (rad or m; repeatable)");
  app.add_option("--acm", args.acm,
                 "Allowed-collision matrix from 'reuleaux collision analyse' (default: adjacent "
                 "links and the SRDF's pairs; without an SRDF, the matrix 'collision analyse' "
                 "would write, computed once and cached)");
}

pipeline::RobotRequest robot_request(const RobotArgs& args) {
  pipeline::RobotRequest r;
  r.urdf = args.urdf;
  r.srdf = args.srdf;
  r.group = args.group;
  r.base_link = args.base;
  r.tip_link = args.tip;
  r.acm_file = args.acm;
  for (const std::string& p : args.package_paths) {
    r.package_paths.emplace_back(p);
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    for (auto& p : io::split_path_list(env)) {
      r.package_paths.push_back(std::move(p));
    }
  }
  if (!args.tool.empty()) {
    const auto& t = args.tool;
    for (const double v : t) {
      if (!std::isfinite(v)) {
        throw Error("--tool: " + format_number(v) + " is not a finite number");
      }
    }
    r.T_tip_tool = pipeline::pose_from_xyz_rpy(t[0], t[1], t[2], t[3], t[4], t[5]);
  }
  for (const std::string& entry : args.fixed_joints) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw Error("--joint '" + entry + "': expected NAME=VALUE");
    }
    char* end = nullptr;
    const std::string value = entry.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v)) {
      throw Error("--joint '" + entry + "': value '" + value + "' is not a number");
    }
    r.fixed_joints.emplace_back(entry.substr(0, eq), v);
  }
  return r;
}

void add_solver_options(CLI::App& app, SolverArgs& args) {
  app.add_option("--ik", args.ik,
                 "IK solver: auto, ur, opw, shoulder[:N], numeric or ikfast:LIBRARY");
  app.add_flag("--no-collision", args.no_collision, "Do not check self-collision");
  app.add_flag("--adjacent-only", args.adjacent_only,
               "Without --srdf or --acm, check every link pair but adjacent ones (default: skip "
               "the pairs 'collision analyse' finds need no check; its matrix is computed once "
               "per robot description and kept in $REULEAUX_CACHE_DIR, $XDG_CACHE_HOME/reuleaux "
               "or ~/.cache/reuleaux)");
}

pipeline::ArmOptions arm_options(const SolverArgs& args) {
  pipeline::ArmOptions o;
  o.ik = args.ik;
  o.self_collision = !args.no_collision;
  o.automatic_acm = !args.adjacent_only;
  o.acm_cache_dir = pipeline::default_cache_dir();
  return o;
}

void set_house_style(CLI::App& app) {
  app.footer(kExitStatusHelp);
  // Defaults are the bound variables' values now, before parsing; flags show none.
  for (CLI::Option* option : app.get_options()) {
    if (option->get_expected_min() > 0 && option->get_default_str().empty()) {
      option->capture_default_str();
      if (option->get_default_str() == "[]") {
        option->default_str("");  // an empty list: nothing to show
      }
    }
  }
}

void print_warnings(const std::vector<std::string>& lines) {
  for (const std::string& w : lines) {
    std::cerr << "warning: " << w << '\n';
  }
}

void print_notes(const std::vector<std::string>& lines) {
  for (const std::string& n : lines) {
    std::cerr << "note: " << n << '\n';
  }
}

Pose pose_option(const std::vector<double>& v, const std::string& option) {
  for (const double x : v) {
    if (!std::isfinite(x)) {
      throw Error(option + ": every value must be a finite number, got " + format_number(x));
    }
  }
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    throw Error(option + ": quaternion (" + format_number(v[3]) + ", " + format_number(v[4]) +
                ", " + format_number(v[5]) + ", " + format_number(v[6]) + ") has norm " +
                format_number(norm) + ", expected 1 (x y z qx qy qz qw)");
  }
  Pose T = Pose::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Vector3(v[0], v[1], v[2]);
  return T;
}

void require_positive(const std::string& option, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw Error(option + " must be > 0, got " + format_number(value));
  }
}

void print_arm_notes(const pipeline::Arm& arm, bool robot_warnings) {
  if (robot_warnings) {
    print_warnings(arm.robot().warnings);
  }
  print_warnings(arm.warnings());
  if (arm.collision_description().rfind("self (automatic", 0) == 0) {
    print_notes({"collision: " + arm.collision_description()});
  }
}

}  // namespace reuleaux::cli
