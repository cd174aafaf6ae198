// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/robot.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/sha256.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include <cmath>
#include <sstream>

namespace reuleaux::pipeline {
namespace {

/// Names of the SRDF's groups that describe one serial chain.
std::vector<std::string> serial_groups(const SemanticModel& srdf, const RobotModel& model) {
  std::vector<std::string> names;
  for (const PlanningGroup& g : srdf.groups) {
    if (group_chain(srdf, g, model)) {
      names.push_back(g.name);
    }
  }
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) {
    s += (s.empty() ? "'" : ", '") + n + "'";
  }
  return s.empty() ? "none" : s;
}

void choose_group(Robot& robot, const std::string& name) {
  const SemanticModel& srdf = *robot.srdf;
  const PlanningGroup* group = srdf.find_group(name);
  if (group == nullptr) {
    std::vector<std::string> all;
    for (const PlanningGroup& g : srdf.groups) {
      all.push_back(g.name);
    }
    throw Error(srdf.source + ": no planning group named '" + name + "' (groups: " + joined(all) +
                ")");
  }
  const auto links = group_chain(srdf, *group, robot.model);
  if (!links) {
    throw Error(srdf.source + ": planning group '" + name +
                "' does not name a single chain (serial groups: " +
                joined(serial_groups(srdf, robot.model)) + ")");
  }
  robot.chain_options.base_link = links->first;
  robot.chain_options.tip_link = links->second;
  robot.chain_origin = "SRDF group '" + name + "'";
}

}  // namespace

Pose pose_from_xyz_rpy(double x, double y, double z, double roll, double pitch, double yaw) {
  Pose T = Pose::Identity();
  T.translation() = Vector3(x, y, z);
  T.linear() =
      (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
       Eigen::AngleAxisd(roll, Vector3::UnitX()))
          .toRotationMatrix();
  return T;
}

std::shared_ptr<const Robot> load_robot(const RobotRequest& request) {
  if (request.urdf.empty()) {
    throw Error("no robot description given (a URDF file)");
  }
  io::UrdfLoadOptions options;
  options.package_paths = request.package_paths;
  io::UrdfLoadResult loaded = io::load_urdf(request.urdf, options);
  auto robot = std::make_shared<Robot>(Robot{std::move(loaded.model),
                                             std::nullopt,
                                             {},
                                             "",
                                             io::file_sha256(request.urdf),
                                             request.urdf,
                                             request.acm_file,
                                             std::move(loaded.warnings)});
  if (!request.srdf.empty()) {
    robot->srdf = io::load_srdf(request.srdf, robot->model);
  }

  ChainOptions& chain = robot->chain_options;
  if (!request.group.empty()) {
    if (!robot->srdf) {
      throw Error("group '" + request.group + "' needs an SRDF (--srdf)");
    }
    choose_group(*robot, request.group);
  } else if (robot->srdf && request.base_link.empty() && request.tip_link.empty()) {
    const std::vector<std::string> serial = serial_groups(*robot->srdf, robot->model);
    if (serial.size() == 1) {
      choose_group(*robot, serial.front());
      robot->chain_origin += ", the SRDF's only serial group";
    } else if (serial.size() > 1) {
      throw Error(robot->srdf->source + ": " + std::to_string(serial.size()) +
                  " planning groups describe a chain (" + joined(serial) +
                  "); choose one with --group");
    }
  }
  const bool from_group = !robot->chain_origin.empty();
  if (!request.base_link.empty()) {
    chain.base_link = request.base_link;
  }
  if (!request.tip_link.empty()) {
    chain.tip_link = request.tip_link;
  }
  if (chain.base_link.empty()) {
    chain.base_link = robot->model.links()[robot->model.root_link()].name;
  }
  if (chain.tip_link.empty()) {
    chain.tip_link = default_tip_link(robot->model, robot->model.link_index(chain.base_link),
                                      robot->srdf ? &*robot->srdf : nullptr);
    robot->chain_origin = "default tip below '" + chain.base_link + "' (give --tip to choose)";
  } else if (!request.base_link.empty() || !request.tip_link.empty()) {
    robot->chain_origin = from_group ? robot->chain_origin + ", --base/--tip" : "--base/--tip";
  }
  if (request.T_tip_tool) {
    const Pose& T = *request.T_tip_tool;
    if (!T.matrix().allFinite()) {
      throw Error("tool offset has a non-finite value");
    }
    chain.T_tip_tool = T;
  }
  for (const auto& [joint, value] : request.fixed_joints) {
    if (!std::isfinite(value)) {
      std::ostringstream s;
      s << "joint '" << joint << "': position " << value << " is not a finite number";
      throw Error(s.str());
    }
    chain.fixed_joint_positions[joint] = value;
  }
  // Checks the links, the joints on the path and the fixed-joint names now, with their messages.
  static_cast<void>(KinematicChain(robot->model, chain));
  return robot;
}

}  // namespace reuleaux::pipeline
