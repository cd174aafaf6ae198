// SPDX-License-Identifier: BSD-3-Clause
// Maps of real robots (../shared/robots) checked pose by pose against direct IK with an FK
// round trip. They need the robots' IK solvers and skip while those are not part of the build.

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace reuleaux {
namespace {

struct RealRobot {
  std::optional<RobotModel> model;
  std::optional<KinematicChain> chain;
  std::unique_ptr<IkSolver> solver;
  std::string skip;  ///< why the test cannot run, when not empty
};

RealRobot load(const std::string& urdf, const std::string& base, const std::string& tip) {
  RealRobot r;
  r.model.emplace(io::load_urdf(test::shared_robot(urdf)).model);
  r.chain.emplace(*r.model, ChainOptions{base, tip, Pose::Identity(), {}});
  try {
    r.solver = make_ik_solver(*r.chain, "auto");
  } catch (const Error& e) {
    if (std::string(e.what()).find("not part of this build") == std::string::npos) {
      throw;
    }
    r.skip = e.what();
  }
  return r;
}

/// Builds a coarse map and checks every sampled pose: the map holds it exactly when direct IK
/// returns a solution whose forward kinematics reproduces it, with the same solution count.
/// Light runs (REULEAUX_TEST_SCALE < 1) check a coarser grid with about `scale` as many voxels.
void check_map_against_ik(const RealRobot& r, double resolution, double radius) {
  PlanOptions o;
  o.resolution_m = resolution / std::cbrt(std::min(1.0, test::test_scale()));
  o.radius_m = radius;
  const BuildPlan plan = make_build_plan(o, r.chain->reach_radius(), r.chain->dof());
  BuildState state = make_build_state(plan);
  ASSERT_EQ(run_build(*r.chain, *r.solver, plan, state), BuildStatus::Complete);
  const ReachabilityMap map = assemble_map(plan, state, r.chain->dof(), {});
  ASSERT_FALSE(map.poses.empty());

  auto ws = r.solver->make_workspace();
  KinematicsWorkspace fk(*r.chain);
  IkResult result;
  std::size_t next_pose = 0;
  std::size_t next_sphere = 0;
  std::size_t reachable = 0;
  for (const Vector3& c : plan.centres) {
    const bool has_sphere =
        next_sphere < map.spheres.size() && map.spheres[next_sphere].centre == c;
    for (std::size_t k = 0; k < plan.offsets.rotation.size(); ++k) {
      const Pose T = sample_pose(plan.offsets, k, c, plan.sphere_radius_m);
      r.solver->solve(T, *ws, result);
      std::size_t verified = 0;
      for (std::size_t s = 0; s < result.count; ++s) {
        const auto q = result.solution(s);
        if (r.chain->within_limits(q, 1e-9) &&
            test::pose_near(forward_kinematics(*r.chain, q, fk), T, 1e-6, 1e-6)) {
          ++verified;
        }
      }
      const bool in_map = has_sphere && next_pose < map.poses.size() &&
                          map.poses[next_pose].sphere == next_sphere &&
                          map.poses[next_pose].sample == k;
      ASSERT_EQ(in_map, verified > 0) << "voxel " << c.transpose() << " sample " << k;
      if (in_map) {
        EXPECT_EQ(map.poses[next_pose].solution_count, verified);
        ++next_pose;
        ++reachable;
      }
    }
    next_sphere += has_sphere ? 1U : 0U;
  }
  EXPECT_EQ(next_pose, map.poses.size());
  EXPECT_EQ(next_sphere, map.spheres.size());
  EXPECT_GT(reachable, 100U);
}

TEST(RealRobotMaps, Ur5MapAgreesWithDirectIkOnEverySample) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RealRobot r = load("ur5/ur5.urdf", "base_link", "tool0");
  if (!r.skip.empty()) {
    GTEST_SKIP() << r.skip;
  }
  check_map_against_ik(r, 0.2, 1.0);
}

TEST(RealRobotMaps, Mh5MapAgreesWithDirectIkOnEverySample) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  const RealRobot r = load("motoman_mh5/motoman_mh5.urdf", "base_link", "link_t");
  if (!r.skip.empty()) {
    GTEST_SKIP() << r.skip;
  }
  check_map_against_ik(r, 0.15, 0.8);
}

}  // namespace
}  // namespace reuleaux
