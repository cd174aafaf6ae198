// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The semantic description of a robot (SRDF): planning groups, end effectors and the link pairs
/// whose collisions are not checked.

#include "reuleaux/robot/robot_model.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace reuleaux {

struct PlanningGroup {
  std::string name;
  /// (base link, tip link) of each <chain> element, in document order.
  std::vector<std::pair<std::string, std::string>> chains;
  std::vector<std::string> joints;
  std::vector<std::string> links;
  std::vector<std::string> subgroups;
};

struct EndEffector {
  std::string name;
  std::string parent_link;
  std::string group;
  std::string parent_group;  ///< empty when not given
};

/// A pair of links, with the SRDF's reason ("Adjacent", "Never", ...).
struct LinkPair {
  std::string link1;
  std::string link2;
  std::string reason;
};

struct SemanticModel {
  std::string robot_name;
  std::string source;  ///< the SRDF file, for messages
  std::vector<PlanningGroup> groups;
  std::vector<EndEffector> end_effectors;
  std::vector<LinkPair> disabled_collisions;
  /// Links whose collisions are all disabled by default (<disable_default_collisions>).
  std::vector<std::string> disabled_default_links;
  /// Pairs re-enabled after a default disable (<enable_collisions>).
  std::vector<LinkPair> enabled_collisions;

  [[nodiscard]] const PlanningGroup* find_group(std::string_view name) const noexcept;
};

/// The (base, tip) chain of a group: its own <chain>; else, for a group listing joints that lie on
/// one serial path, from the parent link of the first to the child link of the last; else the
/// chain of its only subgroup. Returns nothing when the group does not name exactly one chain.
[[nodiscard]] std::optional<std::pair<std::string, std::string>> group_chain(
    const SemanticModel& srdf, const PlanningGroup& group, const RobotModel& model);

}  // namespace reuleaux
