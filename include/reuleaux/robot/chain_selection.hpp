// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Choosing a chain when the user names none: the robot's candidate arm chains (from a base link
/// to a conventional tool frame) and the default tip link.

#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/semantic_model.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace reuleaux {

/// A chain from a base link to a link that is conventionally a tool frame.
struct ArmChainCandidate {
  std::string base_link;
  std::string tip_link;
  std::size_t dof = 0;  ///< moving (non-mimic one-DOF) joints from base to tip
  std::string why;      ///< what makes the tip a tool frame, e.g. "name '*_tcp'"
};

/// The tool frames below `base_link` (an index into model.links()), best first. A tool frame is
/// a link named `tool0` / `*tool0`, `*_tcp`, `*tool_frame`, `*end_effector*`, `*gripper_link`,
/// `ee_link` / `*_ee*` (case-insensitive), or the parent link of one of the SRDF's end effectors
/// (when `srdf` is given). Left out: links whose path from the base crosses a floating, planar
/// or mimic joint, links of fingers (a link or joint named `*finger*` on the path) and links
/// reached through no moving joint. Order: most moving joints first, then the name patterns in
/// the order above (SRDF end effectors last), then the description's order.
[[nodiscard]] std::vector<ArmChainCandidate> arm_chain_candidates(
    const RobotModel& model, std::size_t base_link, const SemanticModel* srdf = nullptr);

/// The tip used when the user names none: the first of arm_chain_candidates(); when there is
/// none, the end of the longest chain below `base_link` (most moving joints, then the deepest
/// link, then the description's order) that is not part of a finger and whose last one-DOF joint
/// is not a mimic joint. Returns the base link's own name when nothing below it moves.
[[nodiscard]] std::string default_tip_link(const RobotModel& model, std::size_t base_link,
                                           const SemanticModel* srdf = nullptr);

}  // namespace reuleaux
