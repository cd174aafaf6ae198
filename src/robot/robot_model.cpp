// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/robot_model.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <utility>

namespace reuleaux {
namespace {

std::string vector_text(const Vector3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%g %g %g", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

std::string_view to_string(JointType type) noexcept {
  switch (type) {
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Floating:
      return "floating";
    case JointType::Planar:
      return "planar";
  }
  return "unknown";
}

Pose joint_motion(JointType type, const Vector3& axis, double q) noexcept {
  Pose motion = Pose::Identity();
  switch (type) {
    case JointType::Revolute:
    case JointType::Continuous:
      motion.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      motion.translation() = q * axis;
      break;
    default:
      break;
  }
  return motion;
}

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                       std::string source)
    : name_(std::move(name)),
      links_(std::move(links)),
      joints_(std::move(joints)),
      source_(std::move(source)) {
  if (links_.empty()) {
    throw Error(source_ + ": robot '" + name_ + "' has no links");
  }
  std::unordered_map<std::string, std::size_t> link_names;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    for (const auto* list : {&links_[i].collision, &links_[i].visual}) {
      for (const Geometry& g : *list) {
        if (!g.size.allFinite() || !g.mesh_scale.allFinite() ||
            !g.T_link_geometry.matrix().allFinite()) {
          throw Error(source_ + ": link '" + links_[i].name + "' has a geometry with size (" +
                      vector_text(g.size) + "), scale (" + vector_text(g.mesh_scale) +
                      ") and origin (" + vector_text(g.T_link_geometry.translation()) +
                      "): all must be finite");
        }
      }
    }
    if (!link_names.emplace(links_[i].name, i).second) {
      throw Error(source_ + ": link '" + links_[i].name + "' is defined twice");
    }
    links_[i].parent_joint.reset();
    links_[i].child_joints.clear();
  }
  std::unordered_map<std::string, std::size_t> joint_names;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    Joint& joint = joints_[j];
    if (!joint_names.emplace(joint.name, j).second) {
      throw Error(source_ + ": joint '" + joint.name + "' is defined twice");
    }
    if (joint.parent_link >= links_.size() || joint.child_link >= links_.size()) {
      throw Error(source_ + ": joint '" + joint.name + "' refers to a link that does not exist");
    }
    Link& child = links_[joint.child_link];
    if (child.parent_joint) {
      throw Error(source_ + ": link '" + child.name + "' has two parent joints ('" +
                  joints_[*child.parent_joint].name + "' and '" + joint.name + "')");
    }
    child.parent_joint = j;
    links_[joint.parent_link].child_joints.push_back(j);
    if (is_single_dof(joint.type) || joint.type == JointType::Planar) {
      // Scaled by the largest entry first: the norm of (0 0 1e200) overflows, of 1e-200 underflows.
      const double largest = joint.axis.cwiseAbs().maxCoeff();
      if (!std::isfinite(largest) || !(largest > 0.0)) {
        throw Error(source_ + ": joint '" + joint.name + "' has axis (" + vector_text(joint.axis) +
                    "); it must be finite and non-zero");
      }
      joint.axis = (joint.axis / largest).normalized();
    }
    if (!joint.T_parent_joint.matrix().allFinite()) {
      throw Error(source_ + ": joint '" + joint.name + "' has a non-finite origin (xyz " +
                  vector_text(joint.T_parent_joint.translation()) + ")");
    }
    if (joint.limits.has_position_limits &&
        (!std::isfinite(joint.limits.lower) || !std::isfinite(joint.limits.upper))) {
      throw Error(source_ + ": joint '" + joint.name + "' has non-finite limits [" +
                  std::to_string(joint.limits.lower) + ", " + std::to_string(joint.limits.upper) +
                  "]");
    }
    if (joint.limits.has_position_limits && !(joint.limits.lower <= joint.limits.upper)) {
      throw Error(source_ + ": joint '" + joint.name + "' has lower limit " +
                  std::to_string(joint.limits.lower) + " above upper limit " +
                  std::to_string(joint.limits.upper));
    }
  }
  for (const Joint& joint : joints_) {
    if (joint.mimic && !joint_names.contains(joint.mimic->joint)) {
      throw Error(source_ + ": joint '" + joint.name + "' mimics unknown joint '" +
                  joint.mimic->joint + "'");
    }
  }
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (!links_[i].parent_joint) {
      roots.push_back(i);
    }
  }
  if (roots.size() != 1) {
    std::string names;
    for (std::size_t r : roots) {
      names += (names.empty() ? "'" : ", '") + links_[r].name + "'";
    }
    throw Error(source_ + ": the links do not form one tree; root links: " +
                (names.empty() ? std::string("none (a cycle)") : names));
  }
  root_ = roots.front();
  // Breadth-first order from the root; links not reached sit on a cycle.
  std::vector<std::size_t> queue{root_};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (std::size_t j : links_[queue[head]].child_joints) {
      topological_joints_.push_back(j);
      queue.push_back(joints_[j].child_link);
    }
  }
  if (queue.size() != links_.size()) {
    throw Error(source_ + ": the links do not form one tree (a cycle of joints)");
  }
}

std::optional<std::size_t> RobotModel::find_link(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::optional<std::size_t> RobotModel::find_joint(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t RobotModel::link_index(std::string_view name) const {
  if (auto index = find_link(name)) {
    return *index;
  }
  throw Error(source_ + ": no link named '" + std::string(name) + "' in robot '" + name_ + "'");
}

std::vector<double> RobotModel::default_positions() const {
  std::vector<double> q(joints_.size(), 0.0);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const JointLimits& lim = joints_[j].limits;
    if (lim.has_position_limits) {
      q[j] = std::clamp(0.0, lim.lower, lim.upper);
    }
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (const auto& mimic = joints_[j].mimic) {
      const std::size_t master = *find_joint(mimic->joint);
      q[j] = mimic->multiplier * q[master] + mimic->offset;
    }
  }
  return q;
}

std::vector<Pose> RobotModel::link_poses(const std::vector<double>& joint_positions) const {
  if (joint_positions.size() != joints_.size()) {
    throw Error(source_ + ": expected " + std::to_string(joints_.size()) +
                " joint positions, got " + std::to_string(joint_positions.size()));
  }
  std::vector<Pose> T_root_link(links_.size(), Pose::Identity());
  for (std::size_t j : topological_joints_) {
    const Joint& joint = joints_[j];
    T_root_link[joint.child_link] = T_root_link[joint.parent_link] * joint.T_parent_joint *
                                    joint_motion(joint.type, joint.axis, joint_positions[j]);
  }
  return T_root_link;
}

}  // namespace reuleaux
