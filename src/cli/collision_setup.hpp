// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The collision model and allowed-collision matrix of a loaded robot, as the map and placement
// commands build them: meshes from the URDF, adjacent links, the SRDF's pairs, and an analysed
// matrix file (reuleaux collision analyse) when given.

#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_model.hpp"

#include "robot_args.hpp"

#include <memory>
#include <string>

namespace reuleaux::cli {

struct CollisionSetup {
  std::unique_ptr<CollisionModel> model;  ///< stable address: checkers refer to it
  AllowedCollisionMatrix acm;
  std::string description;  ///< e.g. "self (adjacent + SRDF pairs)"
};

/// Throws reuleaux::Error (mesh or matrix file problems, naming the file).
[[nodiscard]] CollisionSetup make_collision_setup(const LoadedRobot& robot,
                                                  const std::string& acm_file);

}  // namespace reuleaux::cli
