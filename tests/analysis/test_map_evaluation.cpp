// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/map_evaluation.hpp"
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "placement_fixtures.hpp"
#include "support/positioner.hpp"
#include "support/shared_work.hpp"
#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <utility>
#include <vector>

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

TEST(MapLookup, StoredPosesArePredictedAsTheMapRecordsThem) {
  const Fixture f;
  const MapLookup lookup(f.map);
  const SphereOffsets offsets = sphere_offsets(parse_sampling(f.map.metadata.sampling));
  // A stored pose queried at exactly its pose is its own nearest sample, in its own sphere.
  for (std::size_t p = 0; p < f.map.poses.size(); p += 7) {
    const MapPose& pose = f.map.poses[p];
    const MapEstimate e = estimate_pose(f.map, lookup, &offsets, pose.pose());
    ASSERT_TRUE(e.sphere);
    EXPECT_EQ(*e.sphere, pose.sphere);
    EXPECT_EQ(e.nearest_sample, pose.sample);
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

/// The closed-form planar 3R solver for a chain with a tool offset: solves for the tip pose.
class ToolPlanarIk final : public IkSolver {
 public:
  ToolPlanarIk(const KinematicChain& chain, const KinematicChain& bare)
      : chain_(chain), tip_(bare, {0.5, 0.4, 0.3}) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "planar3r+tool"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 3; }
  [[nodiscard]] bool exhaustive() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return tip_.make_workspace();
  }
  void solve(const Pose& T_base_tool, IkWorkspace& ws, IkResult& result) const override {
    tip_.solve(T_base_tool * chain_.tool_offset().inverse(), ws, result);
  }

 private:
  const KinematicChain& chain_;
  test::Planar3RIk tip_;
};

// A map of tests/data/planar_3r.urdf built by the builder. The arm's tool frames turn about z
// only, so a tool offset is chosen that makes some samples of each scheme reachable: for
// Reuleaux50 the tool x-axis down the tip's -z (the 10 samples at the pole, centres one voxel
// below the plane), for Fibonacci with an odd N the tool z-axis along -x and x along y (the
// equator samples, centres in the plane). Every stored sample queried at its exact pose is
// predicted reachable in its own sphere, and every sample not stored unreachable.
TEST(MapLookup, PlanarArmMapAnswersItsOwnSamples) {
  const RobotModel model = io::load_urdf(test::test_data("planar_3r.urdf")).model;
  const KinematicChain bare(model, {"base_link", "tip", Pose::Identity(), {}});
  Pose pole = Pose::Identity();
  pole.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vector3::UnitY()).toRotationMatrix();
  Pose equator = Pose::Identity();
  equator.linear().col(0) = Vector3::UnitY();
  equator.linear().col(1) = -Vector3::UnitZ();
  equator.linear().col(2) = -Vector3::UnitX();
  const std::vector<std::pair<std::string, Pose>> cases{{"reuleaux50", pole},
                                                        {"fibonacci:25,rotations=2", equator}};
  for (const auto& [scheme, T_tip_tool] : cases) {
    SCOPED_TRACE(scheme);
    const KinematicChain chain(model, {"base_link", "tip", T_tip_tool, {}});
    const ToolPlanarIk ik(chain, bare);
    PlanOptions o;
    o.resolution_m = 0.1;
    o.radius_m = 1.3;
    o.sampling = parse_sampling(scheme);
    const BuildPlan plan = make_build_plan(o, chain.reach_radius(), 3);
    BuildState state = make_build_state(plan);
    (void)run_build(chain, ik, plan, state);
    MapMetadata metadata;
    metadata.sampling = scheme;
    const ReachabilityMap map = assemble_map(plan, state, 3, metadata);
    ASSERT_GT(map.poses.size(), 50U);
    const MapLookup lookup(map);
    const SphereOffsets offsets = sphere_offsets(o.sampling);
    std::size_t elsewhere = 0;
    for (const MapPose& pose : map.poses) {
      const MapEstimate e = estimate_pose(map, lookup, &offsets, pose.pose());
      ASSERT_TRUE(e.predicted_reachable);
      EXPECT_EQ(e.sphere, pose.sphere);
      EXPECT_EQ(e.nearest_sample, pose.sample);
      const auto containing = lookup.sphere_at(pose.position);
      elsewhere += containing && *containing == pose.sphere ? 0U : 1U;
    }
    // The containing voxel is not the pose's own: a lookup by it would answer for another.
    EXPECT_EQ(elsewhere, map.poses.size());
    // Samples not stored are predicted unreachable (every 5th voxel, every sample).
    std::size_t unreachable = 0;
    for (std::size_t v = 0; v < plan.centres.size(); v += 5) {
      const auto sphere = lookup.sphere_at(plan.centres[v]);
      for (std::size_t k = 0; k < plan.offsets.direction.size(); ++k) {
        if (sphere && lookup.stored_pose(*sphere, static_cast<std::uint32_t>(k))) {
          continue;
        }
        const Pose T = sample_pose(plan.offsets, k, plan.centres[v], plan.sphere_radius_m);
        ASSERT_FALSE(estimate_pose(map, lookup, &offsets, T).predicted_reachable)
            << "voxel " << v << " sample " << k;
        ++unreachable;
      }
    }
    EXPECT_GT(unreachable, 1000U);
  }
}

TEST(MapEvaluation, PredictionsAgreeWithExactIkAwayFromTheShellBoundary) {
  const Fixture f;
  MapEvaluationOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(4000));
  options.fk_samples = options.samples / 2;
  ASSERT_GE(options.samples, 200U);
  options.threads = 1;
  const EvaluationResult one = evaluate_map(f.map, f.chain, f.ik, options);
  options.threads = 2;
  const EvaluationResult two = evaluate_map(f.map, f.chain, f.ik, options);
  EXPECT_EQ(one.uniform.total(), options.samples);
  EXPECT_EQ(one.uniform, two.uniform);
  EXPECT_EQ(one.forward_kinematics, two.forward_kinematics);
  // The positioner's reachability does not depend on orientation, so the map only errs in the
  // voxels that straddle the shell's two boundaries.
  const ConfusionCounts& u = one.uniform;
  EXPECT_GT(u.accuracy(), 0.85);
  EXPECT_GT(u.precision(), 0.8);
  EXPECT_GT(u.recall(), 0.8);
  EXPECT_LT(u.false_positive_rate(), 0.15);
  EXPECT_DOUBLE_EQ(u.accuracy(), static_cast<double>(u.true_positive + u.true_negative) /
                                     static_cast<double>(u.total()));
  EXPECT_EQ(one.box_min, Vector3::Constant(-0.9));
  EXPECT_THAT([&] { (void)evaluate_map(invert_map(f.map), f.chain, f.ik, options); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("not an inverse map")));
}

TEST(MapEvaluation, SharedByThreeProcessesCountsAsOneProcess) {
  const Fixture f;
  MapEvaluationOptions options;
  options.samples = static_cast<std::size_t>(test::scaled(3000));
  options.fk_samples = options.samples / 2;
  options.threads = 1;
  const EvaluationResult alone = evaluate_map(f.map, f.chain, f.ik, options);
  options.threads = 2;
  const auto shared = test::run_shared(3, [&](pipeline::WorkDistributor& distributor) {
    MapEvaluationOptions mine = options;
    mine.distributor = &distributor;
    return evaluate_map(f.map, f.chain, f.ik, mine);
  });
  const EvaluationResult& root = *shared.results[0];
  EXPECT_EQ(root.uniform, alone.uniform);
  EXPECT_EQ(root.forward_kinematics, alone.forward_kinematics);
  EXPECT_EQ(root.fk_drawn, alone.fk_drawn);
  EXPECT_GT(root.uniform.true_positive, 0U);
  EXPECT_GT(root.uniform.true_negative, 0U);
  // Every process computed some of the poses; only the root counts them.
  EXPECT_GT(shared.chunks_taken[1], 0U);
  EXPECT_GT(shared.chunks_taken[2], 0U);
  EXPECT_EQ(shared.results[1]->uniform.total(), 0U);
}

TEST(MapEvaluation, ForwardKinematicsPosesAreAllReachable) {
  const Fixture f;
  MapEvaluationOptions options;
  options.samples = 0;
  options.fk_samples = static_cast<std::size_t>(test::scaled(2000));
  const EvaluationResult r = evaluate_map(f.map, f.chain, f.ik, options);
  // The positioner reaches 0.2..0.8 m, all inside the 0.9 m box: every draw is used, and
  // without a validator the exact answer accepts every pose.
  EXPECT_EQ(r.uniform.total(), 0U);
  EXPECT_EQ(r.forward_kinematics.total(), options.fk_samples);
  EXPECT_EQ(r.fk_drawn, options.fk_samples);
  EXPECT_EQ(r.forward_kinematics.false_positive, 0U);
  EXPECT_EQ(r.forward_kinematics.true_negative, 0U);
  EXPECT_GT(r.forward_kinematics.recall(), 0.8);
  // The set does not depend on the uniform set's size.
  options.samples = 100;
  EXPECT_EQ(evaluate_map(f.map, f.chain, f.ik, options).forward_kinematics, r.forward_kinematics);
}

TEST(MapEvaluation, RecordsAndWarningsNameTheWeakSet) {
  EvaluationResult r;
  r.uniform = {90, 5, 900, 5};            // precision 0.947, recall 0.947
  r.forward_kinematics = {80, 0, 0, 20};  // recall 0.8
  const std::vector<MapEvaluationRecord> records = evaluation_records(r, 7, "ik=opw");
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].pose_set, "uniform");
  EXPECT_EQ(records[0].counts, r.uniform);
  EXPECT_EQ(records[1].pose_set, "fk");
  EXPECT_EQ(records[1].seed, 7U);
  EXPECT_EQ(records[1].exact, "ik=opw");
  const std::vector<std::string> w = evaluation_warnings(records, 0.9);
  ASSERT_EQ(w.size(), 1U);
  EXPECT_THAT(w[0], ::testing::HasSubstr("fk poses"));
  EXPECT_THAT(w[0], ::testing::HasSubstr("recall 0.800"));
  EXPECT_THAT(w[0], ::testing::Not(::testing::HasSubstr("precision")));
  EXPECT_EQ(evaluation_warnings(records, 0.95).size(), 2U);
  EXPECT_TRUE(evaluation_warnings(records, 0.5).empty());
  r.forward_kinematics = {};
  EXPECT_EQ(evaluation_records(r, 7, "").size(), 1U);
}

}  // namespace
}  // namespace reuleaux
