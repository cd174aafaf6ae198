// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/map_query.hpp"

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/sphere_sampling.hpp"

namespace reuleaux::pipeline {

MapQuery::MapQuery(std::shared_ptr<const ReachabilityMap> map)
    : map_(std::move(map)), lookup_(*map_) {
  if (!map_->metadata.sampling.empty()) {
    offsets_.emplace(sphere_offsets(parse_sampling(map_->metadata.sampling)));
  }
}

MapEstimate MapQuery::estimate(const Pose& T_base_tool) const {
  return estimate_pose(*map_, lookup_, offsets_ ? &*offsets_ : nullptr, T_base_tool);
}

ExactAnswer solve_exact(const Arm& arm, const Pose& T_base_tool) {
  PoseEvaluator evaluator(arm.chain(), arm.solver(), arm.self_collision());
  ExactAnswer answer;
  answer.solutions = evaluator.evaluate(T_base_tool);
  answer.status = evaluator.status();
  if (answer.solutions > 0) {
    answer.best = evaluator.valid_solution(evaluator.best_index());
    answer.best_manipulability = evaluator.best_manipulability();
  }
  return answer;
}

}  // namespace reuleaux::pipeline
