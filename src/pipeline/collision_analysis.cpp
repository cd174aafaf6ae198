// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/pipeline/collision_analysis.hpp"

#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/robot/collision_model.hpp"

namespace reuleaux::pipeline {

CollisionAnalysisRun analyse_collisions(const Robot& robot, const CollisionAnalysisOptions& options,
                                        const std::filesystem::path& output) {
  if (!output.empty()) {
    io::check_writable(output);
  }
  const RobotModel& model = robot.model;
  const CollisionModel collision(model, io::load_collision_meshes(model));
  AllowedCollisionMatrix start;
  start.link_count = model.links().size();
  if (robot.srdf) {
    apply_srdf(start, *robot.srdf, model);
  }
  CollisionAnalysisRun run{analyse_self_collisions(model, collision, start, options),
                           start.disabled.size()};
  if (!output.empty()) {
    io::save_acm(output, run.result.acm, model, {options.samples, options.seed});
  }
  return run;
}

}  // namespace reuleaux::pipeline
