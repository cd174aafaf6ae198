// SPDX-License-Identifier: BSD-3-Clause
// The README's library example: load a robot, pick a chain, go to a pose and back.
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <iostream>

int main(int argc, char** argv) try {
  const auto robot = reuleaux::io::load_urdf(argc > 1 ? argv[1] : "ur5_like.urdf");
  reuleaux::ChainOptions options;
  options.base_link = "base_link";
  options.tip_link = "tool0";
  const reuleaux::KinematicChain chain(robot.model, options);

  reuleaux::KinematicsWorkspace fk(chain);
  const reuleaux::JointVector q = reuleaux::JointVector::Constant(6, 0.3);
  const reuleaux::Pose T_base_tool = reuleaux::forward_kinematics(chain, q, fk);

  const auto solver = reuleaux::make_ik_solver(chain, "auto");
  const auto ws = solver->make_workspace();
  reuleaux::IkResult result;
  solver->solve(T_base_tool, *ws, result);
  std::cout << solver->name() << ": " << result.count << " solutions\n";
  return result.count > 0 ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "error: " << e.what() << '\n';
  return 1;
}
