// SPDX-License-Identifier: BSD-3-Clause
#include "analysis/placement_fixtures.hpp"

#include "reuleaux/robot/kinematics.hpp"

#include "support/planar.hpp"
#include "support/test_support.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <tuple>

namespace reuleaux::test {

RobotModel planar_arm_limited(const std::vector<double>& lengths, const std::vector<double>& lower,
                              const std::vector<double>& upper) {
  const RobotModel base = planar_arm(lengths);
  std::vector<Link> links = base.links();
  std::vector<Joint> joints = base.joints();
  std::size_t k = 0;
  for (Joint& j : joints) {
    if (j.type == JointType::Revolute) {
      j.limits.lower = lower[k];
      j.limits.upper = upper[k];
      ++k;
    }
  }
  return RobotModel("planar_limited", std::move(links), std::move(joints), "planar_arm_limited()");
}

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Both elbow branches of the planar 3R inverse kinematics, unwrapped (joint values in (-pi, pi]).
int planar_ik(const Pose& T, const std::array<double, 3>& l, std::array<Eigen::Vector3d, 2>& q) {
  if (std::abs(T.translation().z()) > 1e-9 || T.linear()(2, 2) < 1.0 - 1e-9) {
    return 0;
  }
  const double phi = std::atan2(T.linear()(1, 0), T.linear()(0, 0));
  const double wx = T.translation().x() - l[2] * std::cos(phi);
  const double wy = T.translation().y() - l[2] * std::sin(phi);
  const double c2 = (wx * wx + wy * wy - l[0] * l[0] - l[1] * l[1]) / (2.0 * l[0] * l[1]);
  if (c2 > 1.0 + 1e-12 || c2 < -1.0 - 1e-12) {
    return 0;
  }
  const double a2 = std::acos(std::clamp(c2, -1.0, 1.0));
  int n = 0;
  for (const double s : {1.0, -1.0}) {
    const double q2 = s * a2;
    const double q1 =
        std::atan2(wy, wx) - std::atan2(l[1] * std::sin(q2), l[0] + l[1] * std::cos(q2));
    q[static_cast<std::size_t>(n++)] = Eigen::Vector3d(wrap(q1), wrap(q2), wrap(phi - q1 - q2));
  }
  return n;
}

struct PlanarWorkspace final : IkWorkspace {};

}  // namespace

std::unique_ptr<IkWorkspace> Planar3RIk::make_workspace() const {
  return std::make_unique<PlanarWorkspace>();
}

void Planar3RIk::solve(const Pose& T_base_tool, IkWorkspace& /*ws*/, IkResult& result) const {
  result.reset(3);
  std::array<Eigen::Vector3d, 2> q;
  const int n = planar_ik(T_base_tool, l_, q);
  for (int k = 0; k < n; ++k) {
    append_solution(chain_, q[static_cast<std::size_t>(k)], result, 1e-9);
  }
  result.status = result.count > 0 ? IkStatus::Solved : IkStatus::NoSolution;
}

ReachabilityMap fk_sampled_irm(const KinematicChain& chain, std::size_t samples,
                               double resolution_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicsWorkspace ws(chain);
  std::map<std::tuple<long, long, long>, std::vector<MapPose>> cells;
  for (std::size_t s = 0; s < samples; ++s) {
    const JointVector q = random_configuration(chain, rng);
    const Pose T_tool_base = forward_kinematics(chain, q, ws).inverse();
    MapPose p;
    p.sample = static_cast<std::uint32_t>(s);
    p.position = T_tool_base.translation();
    p.orientation = Eigen::Quaterniond(T_tool_base.linear()).normalized();
    p.solution_count = 1;
    const auto key = std::make_tuple(std::lround(std::floor(p.position.x() / resolution_m)),
                                     std::lround(std::floor(p.position.y() / resolution_m)),
                                     std::lround(std::floor(p.position.z() / resolution_m)));
    cells[key].push_back(p);
  }
  ReachabilityMap map;
  map.kind = MapKind::InverseReachability;
  map.resolution_m = resolution_m;
  for (auto& [key, poses] : cells) {
    MapSphere sphere;
    sphere.centre =
        (Vector3(static_cast<double>(std::get<0>(key)), static_cast<double>(std::get<1>(key)),
                 static_cast<double>(std::get<2>(key))) +
         Vector3::Constant(0.5)) *
        resolution_m;
    sphere.sampled = static_cast<std::uint32_t>(poses.size());
    sphere.reachable = sphere.sampled;
    sphere.first_pose = map.poses.size();
    sphere.pose_count = sphere.sampled;
    for (MapPose& p : poses) {
      p.sphere = static_cast<std::uint32_t>(map.spheres.size());
      map.poses.push_back(p);
    }
    map.spheres.push_back(sphere);
  }
  return map;
}

bool planar_reaches(const Pose& T_world_armbase, const Pose& T_world_task, std::array<double, 3> l,
                    const KinematicChain& chain) {
  std::array<Eigen::Vector3d, 2> q;
  const int n = planar_ik(T_world_armbase.inverse() * T_world_task, l, q);
  for (int k = 0; k < n; ++k) {
    // Any 2 pi shift of each joint that lands inside the limits.
    bool ok = true;
    for (Eigen::Index j = 0; j < 3 && ok; ++j) {
      const double v = q[static_cast<std::size_t>(k)][j];
      bool any = false;
      for (int shift = -2; shift <= 2; ++shift) {
        const double w = v + 2.0 * std::numbers::pi * shift;
        any = any || (w >= chain.lower_limits()[j] - 1e-9 && w <= chain.upper_limits()[j] + 1e-9);
      }
      ok = any;
    }
    if (ok) {
      return true;
    }
  }
  return false;
}

}  // namespace reuleaux::test
