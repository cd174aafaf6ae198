// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/arm.hpp"

#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/pipeline/acm_cache.hpp"
#include "reuleaux/robot/body_filter.hpp"

#include <cstdio>

namespace reuleaux::pipeline {

Arm::Arm(std::shared_ptr<const Robot> robot, const ArmOptions& options)
    : robot_(std::move(robot)),
      options_(options),
      chain_(robot_->model, robot_->chain_options),
      solver_(make_ik_solver(chain_, options.ik, options.ik_options)) {
  if (!options.self_collision && !options.collision_model &&
      !(options.body_filter_model && !body_filter_links(robot_->model, chain_).empty())) {
    return;
  }
  const RobotModel& model = robot_->model;
  CollisionModelOptions model_options;
  model_options.convex_hulls = options.convex_pieces || options.self_collision;
  collision_model_ =
      std::make_unique<CollisionModel>(model, io::load_collision_meshes(model), model_options);
  if (!robot_->acm_file.empty()) {
    acm_ = io::load_acm(robot_->acm_file, model);
    collision_description_ = "self (matrix " + robot_->acm_file.string() + ")";
  } else if (!robot_->srdf && options.automatic_acm && options.self_collision) {
    const AutomaticAcm automatic = automatic_acm(*robot_, *collision_model_, options.acm_cache_dir);
    acm_ = automatic.acm;
    char what[160];
    std::snprintf(what, sizeof what,
                  "self (automatic matrix: %zu pairs skipped, %zu of them found by a %zu-sample "
                  "analysis",
                  acm_.disabled.size(), automatic.analysed_pairs,
                  CollisionAnalysisOptions{}.samples);
    collision_description_ = what;
    if (automatic.from_cache) {
      collision_description_ += "; from the cache " + automatic.file.string() + ")";
    } else {
      std::snprintf(what, sizeof what, " run now in %.2g s", automatic.seconds);
      collision_description_ += what;
      collision_description_ +=
          automatic.file.empty() ? ")" : "; cached in " + automatic.file.string() + ")";
    }
    if (!automatic.warning.empty()) {
      warnings_.push_back(automatic.warning);
    }
  } else {
    acm_ = adjacent_links_matrix(model);
    collision_description_ = "self (adjacent links";
    if (robot_->srdf) {
      apply_srdf(acm_, *robot_->srdf, model);
      collision_description_ += " + SRDF pairs";
    }
    collision_description_ += ")";
  }
  if (options.self_collision) {
    self_collision_ = std::make_unique<SelfCollisionChecker>(*collision_model_, chain_, acm_);
  } else {
    collision_description_ = "none";
  }
}

Arm::~Arm() = default;

std::shared_ptr<const Arm> make_arm(const RobotRequest& request, const ArmOptions& options) {
  return std::make_shared<const Arm>(load_robot(request), options);
}

std::shared_ptr<const Arm> make_arm_for_map(RobotRequest request, const MapMetadata& map,
                                            const ArmOptions& options,
                                            std::vector<std::string>& notes) {
  if (request.group.empty()) {
    if (request.base_link.empty()) {
      request.base_link = map.base_link;
    }
    if (request.tip_link.empty()) {
      request.tip_link = map.tip_link;
    }
  }
  if (!request.T_tip_tool && !map.T_tip_tool.isApprox(Pose::Identity())) {
    request.T_tip_tool = map.T_tip_tool;
  }
  auto arm = make_arm(request, options);
  if (!map.urdf_sha256.empty() && map.urdf_sha256 != arm->robot().urdf_sha256) {
    notes.push_back(request.urdf.string() +
                    " is not the robot description the map was made from (SHA-256 differs)");
  }
  return arm;
}

}  // namespace reuleaux::pipeline
