// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A 3-DOF positioner for map tests: a turntable (joint 1 about z) carrying a planar 2R arm in
// its vertical plane (joints 2 and 3 about y, links l1 and l2 along x), shoulder at the base
// origin. Its IK below is written in closed form from the geometry, independently of the
// library's solvers, and solves the tool *position* only (a point tool: orientation is free).
// The reachable positions are the planar 2R annulus |l1 - l2| <= r <= l1 + l2 turned about z: a
// spherical shell around the base origin.

#include "reuleaux/core/map_build.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <memory>
#include <string>
#include <vector>

namespace reuleaux::test {

/// The positioner's model (limits +-pi on all joints), base "base_link", tip "tip".
RobotModel positioner(double l1, double l2);

/// Closed-form position IK of positioner(l1, l2): up to four solutions (turntable at the
/// target's azimuth or opposite, elbow up or down), within the limits +-pi.
class PositionerIk : public IkSolver {
 public:
  PositionerIk(const KinematicChain& chain, double l1, double l2)
      : chain_(&chain), l1_(l1), l2_(l2) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "positioner"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 3; }
  [[nodiscard]] bool exhaustive() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return std::make_unique<IkWorkspace>();
  }
  void solve(const Pose& T_base_tool, IkWorkspace& ws, IkResult& result) const override;

 private:
  const KinematicChain* chain_;
  double l1_;
  double l2_;
};

/// A finished build of positioner(0.5, 0.3) (base "base_link", tip "tip", no tool offset) with
/// its closed-form IK: the plan of `plan_options` and every chunk done.
struct PositionerBuild {
  BuildPlan plan;
  BuildState state;
  std::vector<std::string> joint_names;
};
PositionerBuild build_positioner(const PlanOptions& plan_options, bool store_all_solutions);

}  // namespace reuleaux::test
