// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The two places where `reuleaux place` meets parts of the tool that live elsewhere: reading an
// inverse reachability map file, and building the collision validators (self-collision from
// the robot's collision model and SRDF, scene collision from a scene file).

#include "reuleaux/analysis/placement_validator.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include "collision_setup.hpp"
#include "robot_args.hpp"

#include <memory>
#include <string>
#include <vector>

namespace reuleaux::cli {

/// Reads the inverse reachability map in `path`. Throws reuleaux::Error when it cannot.
[[nodiscard]] ReachabilityMap load_inverse_map(const std::string& path);

/// Validators owned for the duration of a placement, and notes for the user.
struct PlacementValidators {
  CollisionSetup collision;  ///< declared first: the validators refer to its model
  std::vector<std::unique_ptr<StateValidator>> states;
  std::vector<std::unique_ptr<PlacementValidator>> owned;
  std::vector<std::string> notes;
};

/// Self-collision of the chain, and collision with the scene in `scene_file` when it is not
/// empty. Throws reuleaux::Error when the scene cannot be used.
/// `T_placed_chainbase` is where the chain's base sits in the frame the placement positions (the
/// chain base itself, or the robot root). `check_self` false skips self-collision.
[[nodiscard]] PlacementValidators make_placement_validators(
    const LoadedRobot& robot, const KinematicChain& chain, const Pose& T_placed_chainbase,
    const std::string& scene_file, const std::string& acm_file, bool check_self);

}  // namespace reuleaux::cli
