// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/kinematic_chain.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace reuleaux {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// Joints from `link` up to the root, nearest first.
std::vector<std::size_t> joints_to_root(const RobotModel& model, std::size_t link) {
  std::vector<std::size_t> path;
  while (const auto& parent = model.links()[link].parent_joint) {
    path.push_back(*parent);
    link = model.joints()[*parent].parent_link;
  }
  return path;
}

struct Step {
  std::size_t joint;
  bool downward;  ///< parent -> child
};

/// The joints crossed going from link `from` to link `to`: up to their common ancestor, then down.
std::vector<Step> path_between(const RobotModel& model, std::size_t from, std::size_t to) {
  std::vector<std::size_t> up = joints_to_root(model, from);
  std::vector<std::size_t> down = joints_to_root(model, to);
  // Strip the shared part above the common ancestor.
  while (!up.empty() && !down.empty() && up.back() == down.back()) {
    up.pop_back();
    down.pop_back();
  }
  std::vector<Step> steps;
  steps.reserve(up.size() + down.size());
  for (std::size_t j : up) {
    steps.push_back({j, false});
  }
  for (auto it = down.rbegin(); it != down.rend(); ++it) {
    steps.push_back({*it, true});
  }
  return steps;
}

}  // namespace

KinematicChain::KinematicChain(const RobotModel& model, const ChainOptions& options)
    : base_link_(options.base_link),
      tip_link_(options.tip_link),
      T_tip_tool_(options.T_tip_tool),
      robot_name_(model.name()),
      source_(model.source()) {
  const std::size_t base = model.link_index(options.base_link);
  const std::size_t tip = model.link_index(options.tip_link);
  const std::vector<Step> steps = path_between(model, base, tip);

  std::vector<double> positions = model.default_positions();
  for (const auto& [name, value] : options.fixed_joint_positions) {
    const auto j = model.find_joint(name);
    if (!j) {
      throw Error(source_ + ": no joint named '" + name + "' (given a fixed position of " +
                  std::to_string(value) + ")");
    }
    if (const auto& mimic = model.joints()[*j].mimic) {
      throw Error(source_ + ": joint '" + name + "' mimics joint '" + mimic->joint +
                  "' and cannot be given a position of its own (" + std::to_string(value) +
                  "); give one to '" + mimic->joint + "'");
    }
    positions[*j] = value;
  }
  // Mimic joints follow the positions given to their masters.
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    if (const auto& mimic = model.joints()[j].mimic) {
      positions[j] = mimic->multiplier * positions[*model.find_joint(mimic->joint)] + mimic->offset;
    }
  }

  // The moving joints of the chain: the one-DOF joints on the path that are not mimic joints.
  std::vector<std::size_t> moving;  // model joint indices, path order
  for (const Step& step : steps) {
    const Joint& joint = model.joints()[step.joint];
    if (is_single_dof(joint.type) && !joint.mimic) {
      moving.push_back(step.joint);
    }
  }
  auto chain_index_of = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < moving.size(); ++i) {
      if (model.joints()[moving[i]].name == name) {
        return i;
      }
    }
    return std::nullopt;
  };

  Pose pending = Pose::Identity();
  std::size_t moving_seen = 0;
  for (const Step& step : steps) {
    const Joint& joint = model.joints()[step.joint];
    if (joint.type == JointType::Floating || joint.type == JointType::Planar) {
      throw Error(source_ + ": no kinematic chain from '" + base_link_ + "' to '" + tip_link_ +
                  "': the path crosses " + std::string(to_string(joint.type)) + " joint '" +
                  joint.name + "'");
    }
    if (options.fixed_joint_positions.contains(joint.name) && is_single_dof(joint.type) &&
        !joint.mimic) {
      throw Error(source_ + ": joint '" + joint.name +
                  "' is part of the chain and cannot also be given a fixed position");
    }
    const std::optional<std::size_t> master =
        joint.mimic ? chain_index_of(joint.mimic->joint) : std::nullopt;
    if (is_single_dof(joint.type) && master && moving_seen < moving.size()) {
      throw Error(source_ + ": joint '" + joint.name + "' on the chain from '" + base_link_ +
                  "' to '" + tip_link_ + "' mimics joint '" + joint.mimic->joint +
                  "'; mimic joints inside a chain are not supported (only after its last moving "
                  "joint, e.g. fingers)");
    }
    if (step.downward) {
      pending = pending * joint.T_parent_joint;
    }
    const Vector3 axis = step.downward ? joint.axis : Vector3(-joint.axis);
    if (is_single_dof(joint.type) && !joint.mimic) {
      ChainJoint cj;
      cj.model_joint = step.joint;
      cj.type = joint.type;
      cj.axis = axis;
      if (joint.limits.has_position_limits && joint.type != JointType::Continuous) {
        cj.lower = joint.limits.lower;
        cj.upper = joint.limits.upper;
      } else {
        cj.lower = -std::numbers::pi;
        cj.upper = std::numbers::pi;
      }
      fixed_.push_back(pending);
      joints_.push_back(cj);
      joint_names_.push_back(joint.name);
      pending = Pose::Identity();
      positions[step.joint] = 0.0;
      ++moving_seen;
    } else if (is_single_dof(joint.type) && master) {
      ChainFollower f;
      f.name = joint.name;
      f.model_joint = step.joint;
      f.master = *master;
      f.multiplier = joint.mimic->multiplier;
      f.offset = joint.mimic->offset;
      f.type = joint.type;
      f.axis = axis;
      if (followers_.empty()) {
        fixed_.push_back(pending);
      } else {
        followers_.back().T_after = pending;
      }
      followers_.push_back(f);
      pending = Pose::Identity();
      // With the chain at q = 0 (where the link anchors are taken) a follower sits at its offset.
      positions[step.joint] = f.offset;
    } else if (is_single_dof(joint.type)) {
      // A mimic joint whose master is not in the chain: fixed where its master puts it.
      const Pose motion = joint_motion(joint.type, joint.axis, positions[step.joint]);
      pending = pending * (step.downward ? motion : Pose(motion.inverse()));
    }
    if (!step.downward) {
      pending = pending * joint.T_parent_joint.inverse();
    }
  }
  if (followers_.empty()) {
    fixed_.push_back(pending * T_tip_tool_);
  } else {
    followers_.back().T_after = pending * T_tip_tool_;
  }
  // Off the path, mimic joints of chain joints sit where their master at q = 0 puts them.
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const auto& mimic = model.joints()[j].mimic;
    if (mimic && chain_index_of(mimic->joint) &&
        std::none_of(steps.begin(), steps.end(), [j](const Step& s) { return s.joint == j; })) {
      positions[j] = mimic->offset;
    }
  }
  if (joints_.size() > static_cast<std::size_t>(kMaxChainDof)) {
    throw Error(source_ + ": the chain from '" + base_link_ + "' to '" + tip_link_ + "' has " +
                std::to_string(joints_.size()) + " moving joints; at most " +
                std::to_string(kMaxChainDof) + " are supported");
  }
  if (joints_.empty()) {
    throw Error(source_ + ": the chain from '" + base_link_ + "' to '" + tip_link_ +
                "' has no moving joints");
  }

  check_joint_ranges();
  lower_.resize(static_cast<Eigen::Index>(joints_.size()));
  upper_.resize(static_cast<Eigen::Index>(joints_.size()));
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    lower_[static_cast<Eigen::Index>(i)] = joints_[i].lower;
    upper_[static_cast<Eigen::Index>(i)] = joints_[i].upper;
  }

  reach_radius_ = 0.0;
  for (const Pose& F : fixed_) {
    reach_radius_ += F.translation().norm();
  }
  for (const ChainJoint& cj : joints_) {
    if (cj.type == JointType::Prismatic) {
      reach_radius_ += std::max(std::abs(cj.lower), std::abs(cj.upper));
    }
  }
  for (const ChainFollower& f : followers_) {
    reach_radius_ += f.T_after.translation().norm();
    if (f.type == JointType::Prismatic) {
      const ChainJoint& m = joints_[f.master];
      reach_radius_ += std::abs(f.multiplier) * std::max(std::abs(m.lower), std::abs(m.upper)) +
                       std::abs(f.offset);
    }
  }

  // Locate every link relative to the chain, with the chain at q = 0 (M_i = identity).
  const std::vector<Pose> T_root_link = model.link_poses(positions);
  T_root_base_ = T_root_link[base];
  const Pose T_base_root = T_root_base_.inverse();
  // Joint frames at q = 0: the chain joints, then the followers (at their offsets).
  const std::size_t frames = joints_.size() + followers_.size();
  std::vector<Pose> T_base_frame0(frames);
  std::vector<std::size_t> frame_joint(frames);  // model joint of each frame
  Pose acc = Pose::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    acc = acc * fixed_[i];
    T_base_frame0[i] = acc;
    frame_joint[i] = joints_[i].model_joint;
  }
  acc = acc * fixed_.back();
  for (std::size_t k = 0; k < followers_.size(); ++k) {
    const ChainFollower& f = followers_[k];
    acc = acc * joint_motion(f.type, f.axis, f.offset);
    T_base_frame0[joints_.size() + k] = acc;
    frame_joint[joints_.size() + k] = f.model_joint;
    acc = acc * f.T_after;
  }
  const std::vector<std::size_t> base_ancestors = joints_to_root(model, base);
  anchors_.resize(model.links().size());
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const std::vector<std::size_t> link_ancestors = joints_to_root(model, l);
    auto contains = [](const std::vector<std::size_t>& v, std::size_t j) {
      return std::find(v.begin(), v.end(), j) != v.end();
    };
    int anchor = -1;
    for (std::size_t i = 0; i < frames; ++i) {
      const std::size_t j = frame_joint[i];
      if (contains(base_ancestors, j) != contains(link_ancestors, j)) {
        anchor = static_cast<int>(i);
      }
    }
    const Pose T_base_link = T_base_root * T_root_link[l];
    anchors_[l].anchor = anchor;
    anchors_[l].T_anchor_link =
        anchor < 0 ? T_base_link
                   : Pose(T_base_frame0[static_cast<std::size_t>(anchor)].inverse() * T_base_link);
  }
}

void KinematicChain::check_joint_ranges() const {
  double equivalents = 1.0;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const ChainJoint& cj = joints_[i];
    const std::string what = source_ + ": joint '" + joint_names_[i] + "' limits [" +
                             number(cj.lower) + ", " + number(cj.upper) + "]";
    if (!std::isfinite(cj.lower) || !std::isfinite(cj.upper)) {
      throw Error(what + " are not finite");
    }
    if (cj.type == JointType::Prismatic) {
      continue;
    }
    if (std::max(std::abs(cj.lower), std::abs(cj.upper)) > kMaxRevoluteLimit) {
      throw Error(what + " exceed +-" + number(kMaxRevoluteLimit) +
                  " rad, the largest revolute limit supported");
    }
    equivalents *= std::floor((cj.upper - cj.lower) / (2.0 * std::numbers::pi)) + 1.0;
  }
  if (equivalents > kMaxEquivalentsPerSolution) {
    throw Error(source_ + ": the joint limits of the chain from '" + base_link_ + "' to '" +
                tip_link_ + "' give each IK solution " + number(equivalents) +
                " equivalents (2 pi apart); at most " + number(kMaxEquivalentsPerSolution) +
                " are supported: narrow the limits");
  }
}

bool same_kinematics(const KinematicChain& a, const KinematicChain& b) noexcept {
  if (&a == &b) {
    return true;
  }
  const auto same_pose = [](const Pose& x, const Pose& y) { return x.matrix() == y.matrix(); };
  const auto& ja = a.joints();
  const auto& jb = b.joints();
  const auto& fa = a.followers();
  const auto& fb = b.followers();
  if (ja.size() != jb.size() || fa.size() != fb.size() ||
      a.fixed_transforms().size() != b.fixed_transforms().size()) {
    return false;
  }
  for (std::size_t i = 0; i < ja.size(); ++i) {
    if (ja[i].type != jb[i].type || ja[i].axis != jb[i].axis) {
      return false;
    }
  }
  for (std::size_t i = 0; i < a.fixed_transforms().size(); ++i) {
    if (!same_pose(a.fixed_transforms()[i], b.fixed_transforms()[i])) {
      return false;
    }
  }
  for (std::size_t k = 0; k < fa.size(); ++k) {
    if (fa[k].master != fb[k].master || fa[k].multiplier != fb[k].multiplier ||
        fa[k].offset != fb[k].offset || fa[k].type != fb[k].type || fa[k].axis != fb[k].axis ||
        !same_pose(fa[k].T_after, fb[k].T_after)) {
      return false;
    }
  }
  return true;
}

bool KinematicChain::within_limits(const Eigen::Ref<const JointVector>& q,
                                   double tol) const noexcept {
  if (q.size() != lower_.size()) {
    return false;
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] >= lower_[i] - tol && q[i] <= upper_[i] + tol)) {
      return false;
    }
  }
  return true;
}

std::string followers_reason(const KinematicChain& chain) {
  if (chain.followers().empty()) {
    return {};
  }
  std::string names;
  for (const ChainFollower& f : chain.followers()) {
    names += (names.empty() ? "'" : ", '") + f.name + "' (follows '" +
             chain.joint_names()[f.master] + "')";
  }
  return chain.source() + ": the chain from '" + chain.base_link() + "' to '" + chain.tip_link() +
         "' ends in mimic joints " + names +
         "; IK solvers model only independent joints: end the chain before them";
}

}  // namespace reuleaux
