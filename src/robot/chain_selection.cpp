// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/chain_selection.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string_view>

namespace reuleaux {
namespace {

std::string lower_case(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_finger(std::string_view name) {
  return lower_case(name).find("finger") != std::string::npos;
}

struct NamePattern {
  std::string_view label;
  bool (*matches)(std::string_view lower);
};

/// The conventional tool-frame names, best first (see arm_chain_candidates).
constexpr std::array<NamePattern, 6> kToolFrameNames{{
    {"tool0", [](std::string_view n) { return n.ends_with("tool0"); }},
    {"*_tcp", [](std::string_view n) { return n.ends_with("_tcp") || n == "tcp"; }},
    {"*tool_frame", [](std::string_view n) { return n.ends_with("tool_frame"); }},
    {"*end_effector*",
     [](std::string_view n) { return n.find("end_effector") != std::string_view::npos; }},
    {"*gripper_link", [](std::string_view n) { return n.ends_with("gripper_link"); }},
    {"*_ee*",
     [](std::string_view n) {
       return n.starts_with("ee_") || n == "ee" || n.find("_ee") != std::string_view::npos;
     }},
}};

/// A link below the base, reached depth-first in the description's order.
struct Reached {
  std::size_t link;
  std::size_t moving;  ///< non-mimic one-DOF joints from the base
  std::size_t depth;   ///< joints from the base
  bool crosses_mimic;  ///< a mimic joint lies on the path
  bool last_is_mimic;  ///< the last one-DOF joint on the path is a mimic joint
  bool finger;         ///< a link or joint named *finger* lies on the path
};

/// Every link below `base` not behind a floating or planar joint, in depth-first order.
std::vector<Reached> links_below(const RobotModel& model, std::size_t base) {
  std::vector<Reached> out;
  std::vector<Reached> stack{{base, 0, 0, false, false, is_finger(model.links()[base].name)}};
  while (!stack.empty()) {
    const Reached node = stack.back();
    stack.pop_back();
    out.push_back(node);
    const auto& children = model.links()[node.link].child_joints;
    for (auto it = children.rbegin(); it != children.rend(); ++it) {
      const Joint& j = model.joints()[*it];
      if (j.type == JointType::Floating || j.type == JointType::Planar) {
        continue;
      }
      const bool one_dof = is_single_dof(j.type);
      const bool mimic = one_dof && j.mimic.has_value();
      stack.push_back(
          {j.child_link, node.moving + (one_dof && !mimic ? 1U : 0U), node.depth + 1,
           node.crosses_mimic || mimic, one_dof ? mimic : node.last_is_mimic,
           node.finger || is_finger(j.name) || is_finger(model.links()[j.child_link].name)});
    }
  }
  return out;
}

}  // namespace

std::vector<ArmChainCandidate> arm_chain_candidates(const RobotModel& model, std::size_t base_link,
                                                    const SemanticModel* srdf) {
  struct Ranked {
    ArmChainCandidate candidate;
    std::size_t rank;
    std::size_t order;
  };
  std::vector<Ranked> ranked;
  const std::vector<Reached> reached = links_below(model, base_link);
  for (std::size_t order = 0; order < reached.size(); ++order) {
    const Reached& r = reached[order];
    if (r.moving == 0 || r.crosses_mimic || r.finger) {
      continue;
    }
    const std::string& name = model.links()[r.link].name;
    const std::string lower = lower_case(name);
    std::optional<Ranked> best;
    for (std::size_t p = 0; p < kToolFrameNames.size() && !best; ++p) {
      if (kToolFrameNames[p].matches(lower)) {
        best = Ranked{{model.links()[base_link].name, name, r.moving,
                       "name '" + std::string(kToolFrameNames[p].label) + "'"},
                      p,
                      order};
      }
    }
    if (!best && srdf != nullptr) {
      for (const EndEffector& ee : srdf->end_effectors) {
        if (ee.parent_link == name) {
          best = Ranked{{model.links()[base_link].name, name, r.moving,
                         "parent of SRDF end effector '" + ee.name + "'"},
                        kToolFrameNames.size(),
                        order};
          break;
        }
      }
    }
    if (best) {
      ranked.push_back(std::move(*best));
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    if (a.candidate.dof != b.candidate.dof) {
      return a.candidate.dof > b.candidate.dof;
    }
    return a.rank != b.rank ? a.rank < b.rank : a.order < b.order;
  });
  std::vector<ArmChainCandidate> out;
  out.reserve(ranked.size());
  for (Ranked& r : ranked) {
    out.push_back(std::move(r.candidate));
  }
  return out;
}

std::string default_tip_link(const RobotModel& model, std::size_t base_link,
                             const SemanticModel* srdf) {
  if (const auto candidates = arm_chain_candidates(model, base_link, srdf); !candidates.empty()) {
    return candidates.front().tip_link;
  }
  const std::vector<Reached> reached = links_below(model, base_link);
  const Reached* best = &reached.front();
  for (const Reached& r : reached) {
    if (r.finger || r.last_is_mimic) {
      continue;
    }
    if (r.moving > best->moving || (r.moving == best->moving && r.depth > best->depth)) {
      best = &r;
    }
  }
  return model.links()[best->link].name;
}

}  // namespace reuleaux
