// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The allowed-collision matrix: the link pairs whose collisions are not checked, each with a
/// reason ("Adjacent", "Never", "Always", "Default", or an SRDF's own). Plain data over link
/// indices (RobotModel::links() order).

#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/semantic_model.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace reuleaux {

/// One disabled pair, link1 < link2.
struct AcmEntry {
  std::size_t link1 = 0;
  std::size_t link2 = 0;
  std::string reason;
};

struct AllowedCollisionMatrix {
  std::size_t link_count = 0;      ///< links of the robot it was made for
  std::vector<AcmEntry> disabled;  ///< sorted by (link1, link2), no repeats
};

/// True when the collision of links a and b is not checked (a == b counts as disabled).
[[nodiscard]] bool is_disabled(const AllowedCollisionMatrix& acm, std::size_t a,
                               std::size_t b) noexcept;

/// Disables the pair (keeping the first reason when it already is). Precondition: a, b <
/// link_count (asserted), a != b.
void disable(AllowedCollisionMatrix& acm, std::size_t a, std::size_t b, const std::string& reason);

/// Checks the pair again.
void enable(AllowedCollisionMatrix& acm, std::size_t a, std::size_t b);

/// The reason a pair is disabled, or nullptr when it is checked.
[[nodiscard]] const AcmEntry* find_entry(const AllowedCollisionMatrix& acm, std::size_t a,
                                         std::size_t b) noexcept;

/// For every link, the index of its rigid group: links joined only by fixed joints share one
/// group (the group's index is that of its top link).
[[nodiscard]] std::vector<std::size_t> rigid_link_groups(const RobotModel& model);

/// A matrix disabling, among links with collision geometry, every pair of links that are
/// adjacent: rigidly joined (only fixed joints between them), or in rigid groups joined by one
/// moving joint, possibly through groups without collision geometry (which cannot collide, so
/// their neighbours touch each other as the Setup Assistant of MoveIt considers them to).
[[nodiscard]] AllowedCollisionMatrix adjacent_links_matrix(const RobotModel& model);

/// Applies an SRDF's collision elements, as MoveIt does: links of <disable_default_collisions>
/// are disabled against every other link, the <enable_collisions> pairs are then checked again,
/// and finally the <disable_collisions> pairs are disabled (with the SRDF's reason, or "SRDF").
/// Throws reuleaux::Error naming the SRDF and the link when a link is not in `model`.
void apply_srdf(AllowedCollisionMatrix& acm, const SemanticModel& srdf, const RobotModel& model);

}  // namespace reuleaux
