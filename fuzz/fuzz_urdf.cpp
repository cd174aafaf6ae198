// SPDX-License-Identifier: BSD-3-Clause
// URDF text -> robot model -> default chain -> collision meshes. Only reuleaux::Error may leave.
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // Relative mesh paths resolve against the seed folder's meshes (REULEAUX_FUZZ_DATA_DIR).
    const auto result = reuleaux::io::parse_urdf(reuleaux::fuzz::as_text(data, size), "fuzz.urdf",
                                                 REULEAUX_FUZZ_DATA_DIR);
    const reuleaux::RobotModel& model = result.model;
    reuleaux::ChainOptions options;
    options.base_link = model.links()[model.root_link()].name;
    options.tip_link = reuleaux::default_tip_link(model, model.root_link());
    const reuleaux::KinematicChain chain(model, options);
    (void)chain;
    (void)reuleaux::io::load_collision_meshes(model);
  } catch (const reuleaux::Error&) {
  }
  return 0;
}
