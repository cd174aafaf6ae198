// SPDX-License-Identifier: BSD-3-Clause
#include "collision_setup.hpp"

#include "reuleaux/io/acm_file.hpp"
#include "reuleaux/io/mesh_loader.hpp"

namespace reuleaux::cli {

CollisionSetup make_collision_setup(const LoadedRobot& robot, const std::string& acm_file) {
  CollisionSetup setup;
  setup.model =
      std::make_unique<CollisionModel>(robot.model, io::load_collision_meshes(robot.model));
  if (!acm_file.empty()) {
    setup.acm = io::load_acm(acm_file, robot.model);
    setup.description = "self (matrix " + acm_file + ")";
    return setup;
  }
  setup.acm = adjacent_links_matrix(robot.model);
  setup.description = "self (adjacent links";
  if (robot.srdf) {
    apply_srdf(setup.acm, *robot.srdf, robot.model);
    setup.description += " + SRDF pairs";
  }
  setup.description += ")";
  return setup;
}

}  // namespace reuleaux::cli
