// SPDX-License-Identifier: BSD-3-Clause
// Writes a small reachability map of the closed-form test positioner (tests/support/positioner)
// for the command-line tests, which have no robot solver of their own to build one with.
// Usage: make_test_map OUTPUT.h5

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/io/map_file.hpp"

#include "support/positioner.hpp"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_test_map OUTPUT.h5\n";
    return 2;
  }
  try {
    using namespace reuleaux;
    const RobotModel model = test::positioner(0.5, 0.3);
    const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
    const test::PositionerIk ik(chain, 0.5, 0.3);
    PlanOptions options;
    options.resolution_m = 0.2;
    options.radius_m = 0.9;
    options.sampling = {SamplingScheme::Fibonacci, 16, 1};
    const BuildPlan plan = make_build_plan(options, chain.reach_radius(), chain.dof());
    BuildState state = make_build_state(plan);
    (void)run_build(chain, ik, plan, state);
    MapMetadata m;
    m.robot_name = model.name();
    m.base_link = "base_link";
    m.tip_link = "tip";
    m.joint_names = chain.joint_names();
    m.solver = "positioner";
    m.collision = "none";
    m.tool_version = "make_test_map";
    io::save_map(assemble_map(plan, state, chain.dof(), m), argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
