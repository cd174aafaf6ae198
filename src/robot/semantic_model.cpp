// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/semantic_model.hpp"

#include <algorithm>

namespace reuleaux {

const PlanningGroup* SemanticModel::find_group(std::string_view name) const noexcept {
  for (const PlanningGroup& g : groups) {
    if (g.name == name) {
      return &g;
    }
  }
  return nullptr;
}

namespace {

/// Chain spanned by a list of joints lying on one root-to-leaf path, or nothing.
std::optional<std::pair<std::string, std::string>> joint_list_chain(
    const std::vector<std::string>& names, const RobotModel& model) {
  std::vector<std::size_t> joints;
  for (const std::string& name : names) {
    const auto j = model.find_joint(name);
    if (!j) {
      return std::nullopt;  // an SRDF virtual joint: not a serial chain of the URDF
    }
    joints.push_back(*j);
  }
  if (joints.empty()) {
    return std::nullopt;
  }
  // The deepest joint must have every other listed joint among its ancestors.
  auto depth = [&](std::size_t j) {
    std::size_t d = 0;
    for (auto p = model.links()[model.joints()[j].parent_link].parent_joint; p;
         p = model.links()[model.joints()[*p].parent_link].parent_joint) {
      ++d;
    }
    return d;
  };
  std::sort(joints.begin(), joints.end(),
            [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
  for (std::size_t i = 1; i < joints.size(); ++i) {
    bool found = false;
    for (auto p = model.links()[model.joints()[joints[i]].parent_link].parent_joint; p;
         p = model.links()[model.joints()[*p].parent_link].parent_joint) {
      if (*p == joints[i - 1]) {
        found = true;
        break;
      }
    }
    if (!found) {
      return std::nullopt;
    }
  }
  return std::pair{model.links()[model.joints()[joints.front()].parent_link].name,
                   model.links()[model.joints()[joints.back()].child_link].name};
}

}  // namespace

std::optional<std::pair<std::string, std::string>> group_chain(const SemanticModel& srdf,
                                                               const PlanningGroup& group,
                                                               const RobotModel& model) {
  if (group.chains.size() == 1 && group.subgroups.empty()) {
    return group.chains.front();
  }
  if (group.chains.empty() && group.subgroups.empty() && !group.joints.empty()) {
    return joint_list_chain(group.joints, model);
  }
  if (group.chains.empty() && group.joints.empty() && group.subgroups.size() == 1) {
    if (const PlanningGroup* sub = srdf.find_group(group.subgroups.front()); sub && sub != &group) {
      if (sub->subgroups.empty()) {
        return group_chain(srdf, *sub, model);
      }
    }
  }
  return std::nullopt;
}

}  // namespace reuleaux
