// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/map_evaluation.hpp"
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/map_lookup.hpp"

#include "support/positioner.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace reuleaux {
namespace {

struct Fixture {
  RobotModel model = test::positioner(0.5, 0.3);
  KinematicChain chain{model, {"base_link", "tip", Pose::Identity(), {}}};
  test::PositionerIk ik{chain, 0.5, 0.3};
  ReachabilityMap map;

  Fixture() {
    PlanOptions o;
    o.resolution_m = test::scaled(100) >= 100 ? 0.1 : 0.15;
    o.radius_m = 0.9;
    o.sampling = {SamplingScheme::Fibonacci, 12, 1};
    const BuildPlan plan = make_build_plan(o, chain.reach_radius(), 3);
    BuildState state = make_build_state(plan);
    (void)run_build(chain, ik, plan, state);
    map = assemble_map(plan, state, 3, {});
  }
};

TEST(MapLookup, SampledPosesArePredictedAsTheMapRecordsThem) {
  const Fixture f;
  const MapLookup lookup(f.map);
  const SphereOffsets offsets = sphere_offsets(parse_sampling(f.map.metadata.sampling));
  // A stored pose moved back onto its sphere centre: its voxel is its sphere and its own
  // orientation is the nearest sample.
  for (std::size_t p = 0; p < f.map.poses.size(); p += 7) {
    const MapPose& pose = f.map.poses[p];
    Pose T = pose.pose();
    T.translation() = f.map.spheres[pose.sphere].centre;
    const MapEstimate e = estimate_pose(f.map, lookup, &offsets, T);
    ASSERT_TRUE(e.sphere);
    EXPECT_EQ(*e.sphere, pose.sphere);
    EXPECT_TRUE(e.predicted_reachable);
    EXPECT_NEAR(e.nearest_angle_rad, 0.0, 1e-6);
  }
  // Far outside the workspace there is no sphere.
  Pose far = Pose::Identity();
  far.translation() = Vector3(5, 0, 0);
  const MapEstimate e = estimate_pose(f.map, lookup, &offsets, far);
  EXPECT_FALSE(e.sphere);
  EXPECT_FALSE(e.predicted_reachable);
  const std::vector<std::size_t> h = class_histogram(f.map);
  std::size_t total = 0;
  for (const std::size_t c : h) {
    total += c;
  }
  EXPECT_EQ(total, f.map.spheres.size());
}

TEST(MapEvaluation, PredictionsAgreeWithExactIkAwayFromTheShellBoundary) {
  const Fixture f;
  MapEvaluationOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(4000));
  ASSERT_GE(options.samples, 200U);
  options.threads = 1;
  const EvaluationResult one = evaluate_map(f.map, f.chain, f.ik, options);
  options.threads = 2;
  const EvaluationResult two = evaluate_map(f.map, f.chain, f.ik, options);
  EXPECT_EQ(one.total(), options.samples);
  EXPECT_EQ(one.true_positive, two.true_positive);
  EXPECT_EQ(one.false_positive, two.false_positive);
  EXPECT_EQ(one.false_negative, two.false_negative);
  // The positioner's reachability does not depend on orientation, so the map only errs in the
  // voxels that straddle the shell's two boundaries.
  EXPECT_GT(one.accuracy(), 0.85);
  EXPECT_GT(one.precision(), 0.8);
  EXPECT_GT(one.recall(), 0.8);
  EXPECT_LT(one.false_positive_rate(), 0.15);
  EXPECT_DOUBLE_EQ(one.accuracy(), static_cast<double>(one.true_positive + one.true_negative) /
                                       static_cast<double>(one.total()));
  EXPECT_EQ(one.box_min, Vector3::Constant(-0.9));
  EXPECT_THAT([&] { (void)evaluate_map(invert_map(f.map), f.chain, f.ik, options); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("not an inverse map")));
}

}  // namespace
}  // namespace reuleaux
