// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Real robots from ../shared/robots loaded with their collision model and SRDF-based matrix.

#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include "support/test_support.hpp"

#include <memory>
#include <string>

namespace reuleaux::test {

struct CollisionRobot {
  RobotModel model;
  SemanticModel srdf;
  KinematicChain chain;
  CollisionModel collision;
  AllowedCollisionMatrix acm;  ///< adjacent links + the SRDF
};

/// Loads ../shared/robots/<folder>/<folder>.urdf and .srdf with the chain base -> tip.
inline std::unique_ptr<CollisionRobot> load_collision_robot(const std::string& folder,
                                                            const std::string& base,
                                                            const std::string& tip) {
  const auto dir = shared_robot(folder);
  RobotModel model = io::load_urdf(dir / (folder + ".urdf")).model;
  SemanticModel srdf = io::load_srdf(dir / (folder + ".srdf"), model);
  KinematicChain chain(model, {base, tip, Pose::Identity(), {}});
  CollisionModel collision(model, io::load_collision_meshes(model));
  AllowedCollisionMatrix acm = adjacent_links_matrix(model);
  apply_srdf(acm, srdf, model);
  return std::make_unique<CollisionRobot>(CollisionRobot{
      std::move(model), std::move(srdf), std::move(chain), std::move(collision), std::move(acm)});
}

inline JointVector joints(std::initializer_list<double> values) {
  JointVector q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) {
    q[i++] = v;
  }
  return q;
}

}  // namespace reuleaux::test
