// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Point queries: what a map says about a tool pose, and the exact answer of the arm's IK with
/// its self-collision check, for one pose or many.

#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/pipeline/arm.hpp"

#include <memory>
#include <optional>

namespace reuleaux::pipeline {

/// A map ready for queries. Owns (shares) the map it answers for; immutable and thread-safe.
class MapQuery {
 public:
  /// Throws reuleaux::Error when the map's resolution is not > 0 or its recorded sampling
  /// cannot be parsed.
  explicit MapQuery(std::shared_ptr<const ReachabilityMap> map);

  [[nodiscard]] const ReachabilityMap& map() const noexcept { return *map_; }
  /// The map's estimate for the tool pose T_base_tool (chain base frame).
  [[nodiscard]] MapEstimate estimate(const Pose& T_base_tool) const;

 private:
  std::shared_ptr<const ReachabilityMap> map_;
  MapLookup lookup_;
  std::optional<SphereOffsets> offsets_;
};

/// The exact answer for one pose.
struct ExactAnswer {
  std::size_t solutions = 0;  ///< valid solutions (limits, self-collision)
  IkStatus status = IkStatus::NoSolution;
  JointVector best;  ///< the valid solution of highest manipulability (empty when none)
  double best_manipulability = 0.0;
};

/// Solves T_base_tool with the arm's solver and self-collision check.
[[nodiscard]] ExactAnswer solve_exact(const Arm& arm, const Pose& T_base_tool);

}  // namespace reuleaux::pipeline
