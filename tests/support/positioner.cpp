// SPDX-License-Identifier: BSD-3-Clause
#include "support/positioner.hpp"

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"

#include <cmath>
#include <numbers>

namespace reuleaux::test {

RobotModel positioner(double l1, double l2) {
  const double pi = std::numbers::pi;
  std::vector<Link> links{{"base_link", {}, {}, {}, {}},
                          {"turntable", {}, {}, {}, {}},
                          {"upper", {}, {}, {}, {}},
                          {"fore", {}, {}, {}, {}},
                          {"tip", {}, {}, {}, {}}};
  std::vector<Joint> joints(4);
  const Vector3 axes[3] = {Vector3::UnitZ(), Vector3::UnitY(), Vector3::UnitY()};
  const double offsets[3] = {0.0, 0.0, l1};
  for (std::size_t i = 0; i < 3; ++i) {
    Joint& j = joints[i];
    j.name = "joint" + std::to_string(i + 1);
    j.type = JointType::Revolute;
    j.parent_link = i;
    j.child_link = i + 1;
    j.T_parent_joint.translation() = Vector3(offsets[i], 0.0, 0.0);
    j.axis = axes[i];
    j.limits = {true, -pi, pi, 1.0, 1.0};
  }
  Joint& tip = joints[3];
  tip.name = "tip_joint";
  tip.type = JointType::Fixed;
  tip.parent_link = 3;
  tip.child_link = 4;
  tip.T_parent_joint.translation() = Vector3(l2, 0.0, 0.0);
  return RobotModel("positioner", std::move(links), std::move(joints), "positioner()");
}

void PositionerIk::solve(const Pose& T_base_tool, IkWorkspace& /*ws*/, IkResult& result) const {
  result.reset(3);
  const double pi = std::numbers::pi;
  const Vector3 p = T_base_tool.translation();
  const double rho = std::hypot(p.x(), p.y());
  const double r2 = rho * rho + p.z() * p.z();
  if (std::sqrt(r2) > l1_ + l2_ + 1e-12) {
    result.status = IkStatus::OutOfReach;
    return;
  }
  // A rotation a about y takes x to (cos a, 0, -sin a), so in the turntable's plane the tip is
  // at (u, w) = l1 (cos q2, -sin q2) + l2 (cos(q2 + q3), -sin(q2 + q3)).
  const double c3 = (r2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c3 > 1.0 + 1e-12 || c3 < -1.0 - 1e-12) {
    result.status = IkStatus::NoSolution;
    return;
  }
  const double azimuth = std::atan2(p.y(), p.x());
  JointVector q(3);
  for (const int side : {1, -1}) {
    const double q1 = side == 1 ? azimuth : (azimuth > 0.0 ? azimuth - pi : azimuth + pi);
    const double u = side * rho;
    const double w = p.z();
    for (const int elbow : {1, -1}) {
      const double q3 = elbow * std::acos(std::clamp(c3, -1.0, 1.0));
      // Standard planar 2R in coordinates (u, -w), angles measured the same way.
      const double q2 =
          std::atan2(-w, u) - std::atan2(l2_ * std::sin(q3), l1_ + l2_ * std::cos(q3));
      q << q1, std::remainder(q2, 2.0 * pi), q3;
      append_solution(*chain_, q, result, 1e-9);
    }
  }
  if (result.count == 0) {
    result.status = IkStatus::NoSolution;
  }
}

PositionerBuild build_positioner(const PlanOptions& plan_options, bool store_all_solutions) {
  const RobotModel model = positioner(0.5, 0.3);
  const KinematicChain chain(model, {"base_link", "tip", Pose::Identity(), {}});
  const PositionerIk ik(chain, 0.5, 0.3);
  PositionerBuild b{
      make_build_plan(plan_options, chain.reach_radius(), 3), {}, chain.joint_names()};
  b.state = make_build_state(b.plan);
  BuildOptions options;
  options.store_all_solutions = store_all_solutions;
  if (run_build(chain, ik, b.plan, b.state, options) != BuildStatus::Complete) {
    throw Error("the positioner build was cancelled");
  }
  return b;
}

}  // namespace reuleaux::test
