// SPDX-License-Identifier: BSD-3-Clause
// The pipelines against the layers they are made of: a pipeline call must give what the
// library's own steps give when called by hand, and own everything it uses.

#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/map_build.hpp"
#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/core/union_map.hpp"
#include "reuleaux/io/map_file.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/map_analysis.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/map_query.hpp"
#include "reuleaux/pipeline/placement.hpp"
#include "reuleaux/pipeline/placement_report.hpp"
#include "reuleaux/pipeline/robot.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include "support/test_support.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <random>
#include <string>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

pipeline::RobotRequest ur5_like() {
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  r.tip_link = "tool0";
  return r;
}

pipeline::MapBuildRequest small_build() {
  pipeline::MapBuildRequest b;
  b.resolution_m = 0.25;
  b.radius_m = 0.75;
  b.sampling = "fibonacci:6";
  b.threads = 2;
  b.chunk_voxels = 4;
  return b;
}

pipeline::ArmOptions without_collision() {
  pipeline::ArmOptions o;
  o.self_collision = false;
  return o;
}

// An empty directory `name` under the test's temporary directory.
std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Task poses at `positions` with the tool pointing down.
std::vector<Pose> tasks_pointing_down(std::initializer_list<Vector3> positions) {
  std::vector<Pose> tasks;
  for (const Vector3& p : positions) {
    Pose T = Pose::Identity();
    T.translation() = p;
    T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(3.14159265358979, Vector3::UnitX()));
    tasks.push_back(T);
  }
  return tasks;
}

// The UR5-like arm without collision checks, its inverse map dense enough for upright bases on
// a floor, and two tasks before it.
struct VerticalUr5 {
  std::shared_ptr<const pipeline::Arm> arm;
  ReachabilityMap irm;
  std::vector<Pose> tasks;
  VerticalUr5();
};

// The tests of upright bases build a map dense enough for them, which takes minutes in the
// sanitizer build (run there with REULEAUX_TEST_SCALE < 1): they run in the Release suite.
#define REULEAUX_SKIP_IN_LIGHT_RUNS()                                                        \
  do {                                                                                       \
    if (::reuleaux::test::scaled(100) < 100) {                                               \
      GTEST_SKIP() << "builds a dense map: runs when REULEAUX_TEST_SCALE >= 1 (the Release " \
                      "suite)";                                                              \
    }                                                                                        \
  } while (false)

// Dense enough for upright bases on a floor.
pipeline::MapBuildRequest vertical_build() {
  pipeline::MapBuildRequest b = small_build();
  b.resolution_m = 0.16;
  b.radius_m = 0.8;
  b.sampling = "reuleaux50";
  b.chunk_voxels = 64;
  return b;
}

VerticalUr5::VerticalUr5() {
  pipeline::ArmOptions o;
  o.self_collision = false;
  arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(ur5_like()), o);
  irm = invert_map(*pipeline::build_reachability_map(*arm, vertical_build()).map);
  tasks = tasks_pointing_down({Vector3(0.6, 0.2, 0.3), Vector3(0.7, 0.0, 0.3)});
}

void expect_same_maps(const ReachabilityMap& a, const ReachabilityMap& b) {
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres[i].centre, b.spheres[i].centre);
    EXPECT_EQ(a.spheres[i].sampled, b.spheres[i].sampled);
    EXPECT_EQ(a.spheres[i].reachable, b.spheres[i].reachable);
  }
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].position, b.poses[i].position);
    EXPECT_EQ(a.poses[i].solution_count, b.poses[i].solution_count);
  }
}

TEST(PipelineRobot, SrdfWithOneSerialGroupChoosesIt) {
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  r.srdf = test::bundled("robots/ur5_like/ur5_like.srdf");
  const auto robot = pipeline::load_robot(r);
  EXPECT_EQ(robot->chain_options.base_link, "base_link");
  EXPECT_EQ(robot->chain_options.tip_link, "tool0");
  EXPECT_THAT(robot->chain_origin, HasSubstr("the SRDF's only serial group"));
}

TEST(PipelineRobot, UnknownGroupListsTheGroups) {
  pipeline::RobotRequest r;
  r.urdf = test::bundled("robots/ur5_like/ur5_like.urdf");
  r.srdf = test::bundled("robots/ur5_like/ur5_like.srdf");
  r.group = "legs";
  EXPECT_THAT([&] { static_cast<void>(pipeline::load_robot(r)); },
              ThrowsMessage<Error>(HasSubstr("no planning group named 'legs' (groups: "
                                             "'manipulator', 'endeffector')")));
}

TEST(PipelineRobot, BadChainAndValuesAreNamed) {
  pipeline::RobotRequest r = ur5_like();
  r.tip_link = "nowhere";
  EXPECT_THAT([&] { static_cast<void>(pipeline::load_robot(r)); },
              ThrowsMessage<Error>(HasSubstr("nowhere")));
  r = ur5_like();
  r.fixed_joints.emplace_back("shoulder_pan_joint", std::nan(""));
  EXPECT_THAT([&] { static_cast<void>(pipeline::load_robot(r)); },
              ThrowsMessage<Error>(HasSubstr("'shoulder_pan_joint': position nan")));
}

TEST(PipelineRobot, ToolOffsetIsTheRequested) {
  pipeline::RobotRequest r = ur5_like();
  r.T_tip_tool = pipeline::pose_from_xyz_rpy(0, 0, 0.1, 0, 0, 0);
  const pipeline::Arm arm(pipeline::load_robot(r), {});
  KinematicsWorkspace ws(arm.chain());
  const JointVector q = JointVector::Zero(6);
  const io::UrdfLoadResult plain = io::load_urdf(r.urdf);
  ChainOptions o;
  o.base_link = "base_link";
  o.tip_link = "tool0";
  const KinematicChain bare(plain.model, o);
  KinematicsWorkspace ws_bare(bare);
  const Pose expected = forward_kinematics(bare, q, ws_bare) * *r.T_tip_tool;
  EXPECT_TRUE(test::pose_near(forward_kinematics(arm.chain(), q, ws), expected, 1e-12, 1e-12));
}

TEST(PipelineArm, OwnsEverythingItUses) {
  std::shared_ptr<const pipeline::Arm> arm;
  {
    auto robot = pipeline::load_robot(ur5_like());
    arm = std::make_shared<const pipeline::Arm>(robot, pipeline::ArmOptions{});
  }  // the caller's robot handle is gone; the arm keeps what it needs
  ASSERT_NE(arm->self_collision(), nullptr);
  ASSERT_NE(arm->collision_model(), nullptr);
  const pipeline::ExactAnswer a = pipeline::solve_exact(*arm, [] {
    Pose T = Pose::Identity();
    T.translation() = Vector3(0.4, 0.2, 0.3);
    T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(3.14159265358979, Vector3::UnitX()));
    return T;
  }());
  EXPECT_GT(a.solutions, 0U);
  EXPECT_EQ(a.best.size(), 6);
  EXPECT_EQ(arm->collision(), "self");
}

/// A validator that checks as `inner` does but hands out none of its kinematics.
class OpaqueValidator final : public StateValidator {
 public:
  explicit OpaqueValidator(const StateValidator& inner) : inner_(inner) {}
  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override {
    return inner_.make_workspace();
  }
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& ws) const override {
    return inner_.is_valid(q, ws);
  }

 private:
  const StateValidator& inner_;
};

// The evaluator takes the self-collision checker's kinematics of a valid configuration for its
// manipulability rather than computing them again: the same answers, bit for bit, as with a
// validator that hands out none.
TEST(PipelineArm, EvaluatorTakesTheCheckersKinematics) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), {});
  const SelfCollisionChecker* checker = arm.self_collision();
  ASSERT_NE(checker, nullptr);
  ASSERT_NE(checker->chain_of_check(), nullptr);
  EXPECT_TRUE(same_kinematics(*checker->chain_of_check(), arm.chain()));
  ChainOptions offset = arm.robot().chain_options;
  offset.T_tip_tool = Pose(Eigen::Translation3d(0.0, 0.0, 0.1));
  EXPECT_FALSE(same_kinematics(KinematicChain(arm.robot().model, offset), arm.chain()));
  const OpaqueValidator opaque(*checker);
  PoseEvaluator taking(arm.chain(), arm.solver(), checker);
  PoseEvaluator computing(arm.chain(), arm.solver(), &opaque);
  PoseEvaluator unchecked(arm.chain(), arm.solver(), nullptr);
  std::mt19937_64 rng(29);
  KinematicsWorkspace kin(arm.chain());
  std::size_t rejected = 0;
  for (int n = 0; n < 400; ++n) {
    const Pose T =
        forward_kinematics(arm.chain(), test::random_configuration(arm.chain(), rng), kin);
    const std::size_t count = taking.evaluate(T);
    ASSERT_EQ(count, computing.evaluate(T));
    rejected += unchecked.evaluate(T) - count;
    EXPECT_EQ(taking.best_index(), computing.best_index());
    EXPECT_EQ(taking.best_manipulability(), computing.best_manipulability());
    if (count > 0) {
      EXPECT_EQ(taking.valid_solution(taking.best_index()),
                computing.valid_solution(computing.best_index()));
    }
  }
  EXPECT_GT(rejected, 0U);  // the checker does reject configurations here
}

// The exact answer for a redundant arm with self-collision: "some configuration reaches the pose
// without collision". Two independent searches must agree on the Panda: the numeric solver
// (random restarts, going on past colliding configurations) and the shoulder solver (joint 7
// swept, every branch of each value checked). A numeric search that stopped at its first,
// colliding, configuration called 3 % of these poses unreachable.
TEST(PipelineArm, RedundantArmExactAnswersAgreeBetweenSolvers) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  pipeline::RobotRequest r;
  r.urdf = test::shared_robot("panda/panda.urdf");
  r.srdf = test::shared_robot("panda/panda.srdf");
  r.base_link = "panda_link0";
  r.tip_link = "panda_link8";
  const auto robot = pipeline::load_robot(r);
  pipeline::ArmOptions numeric_options;
  numeric_options.ik = "numeric";
  pipeline::ArmOptions shoulder_options;
  shoulder_options.ik = "shoulder:256";
  const pipeline::Arm numeric(robot, numeric_options);
  const pipeline::Arm shoulder(robot, shoulder_options);
  ASSERT_NE(numeric.self_collision(), nullptr);
  PoseEvaluator by_numeric(numeric.chain(), numeric.solver(), numeric.self_collision());
  PoseEvaluator by_shoulder(shoulder.chain(), shoulder.solver(), shoulder.self_collision());
  std::mt19937_64 rng(23);
  KinematicsWorkspace kin(numeric.chain());
  int reached_numeric = 0;
  int reached_shoulder = 0;
  int disagree = 0;
  const int poses = test::scaled(1500);
  for (int k = 0; k < poses; ++k) {
    const Pose T =
        forward_kinematics(numeric.chain(), test::random_configuration(numeric.chain(), rng), kin);
    const bool a = by_numeric.evaluate(T) > 0;
    const bool b = by_shoulder.evaluate(T) > 0;
    reached_numeric += a ? 1 : 0;
    reached_shoulder += b ? 1 : 0;
    disagree += a != b ? 1 : 0;
  }
  // Measured on 20,000 poses: 18,841 and 18,839 reached, 94 % of the poses. At least two
  // disagreements are allowed: on the 150 poses of a reduced test scale, one random-restart
  // search may miss a pose (seen under the sanitizers' build), while stopping at the first
  // solution gives 3 disagreements there (50 of the 1,500 of the full scale).
  EXPECT_GT(reached_shoulder, poses * 9 / 10);
  EXPECT_LE(disagree, std::max(2, poses / 200)) << reached_numeric << " reached by numeric IK, "
                                                << reached_shoulder << " by the shoulder solver";
}

TEST(PipelineArm, NoCollisionBuildsNoCollisionModel) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), o);
  EXPECT_EQ(arm.self_collision(), nullptr);
  EXPECT_EQ(arm.collision_model(), nullptr);
  EXPECT_EQ(arm.collision(), "none");
}

// The map pipeline equals the builder's steps called by hand (plan, run_build, assemble_map).
// The plan of `request` made with the core library (no body filter).
BuildPlan plan_by_hand(const pipeline::Arm& arm, const pipeline::MapBuildRequest& request) {
  PlanOptions plan_options;
  plan_options.resolution_m = request.resolution_m;
  plan_options.radius_m = request.radius_m;
  plan_options.sampling = parse_sampling(request.sampling);
  plan_options.chunk_voxels = request.chunk_voxels;
  return make_build_plan(plan_options, arm.chain().reach_radius(), arm.chain().dof());
}

TEST(PipelineMapBuild, EqualsTheBuilderCalledByHand) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), o);
  pipeline::MapBuildRequest request = small_build();
  request.body_filter = false;
  const pipeline::MapBuildResult built = pipeline::build_reachability_map(arm, request);
  ASSERT_EQ(built.status, BuildStatus::Complete);
  ASSERT_TRUE(built.map.has_value());

  const BuildPlan plan = plan_by_hand(arm, request);
  BuildState state = make_build_state(plan);
  const auto solver = make_ik_solver(arm.chain(), "auto");
  BuildOptions options;
  options.threads = 1;
  ASSERT_EQ(run_build(arm.chain(), *solver, plan, state, options), BuildStatus::Complete);
  const ReachabilityMap by_hand = assemble_map(plan, state, arm.chain().dof(), {});
  expect_same_maps(*built.map, by_hand);
  EXPECT_EQ(built.map->metadata.tip_link, "tool0");
  EXPECT_EQ(built.map->metadata.collision, "none");
  EXPECT_EQ(built.map->metadata.urdf_sha256, arm.robot().urdf_sha256);
}

// Without the self-collision check, a map build loads the meshes only where the robot-body
// voxel filter has bodies to test: not for a lone arm, for an arm on a mobile base. The maps are
// those of an arm that always builds the collision model.
TEST(PipelineMapBuild, BodyFilterModelOnlyWhereTheFilterHasBodies) {
  pipeline::RobotRequest mobile;
  mobile.urdf = test::bundled("robots/mobile_manipulator/mobile_manipulator.urdf");
  mobile.base_link = "arm_base_link";
  mobile.tip_link = "arm_tool0";
  for (const auto& [request, bodies] : {std::pair{ur5_like(), false}, std::pair{mobile, true}}) {
    SCOPED_TRACE(request.urdf.filename().string());
    const auto robot = pipeline::load_robot(request);
    pipeline::ArmOptions when_needed;
    when_needed.self_collision = false;
    when_needed.body_filter_model = true;
    when_needed.convex_pieces = false;
    pipeline::ArmOptions always = when_needed;
    always.body_filter_model = false;
    always.collision_model = true;
    const pipeline::Arm lean(robot, when_needed);
    const pipeline::Arm full(robot, always);
    EXPECT_EQ(lean.collision_model() != nullptr, bodies);
    ASSERT_NE(full.collision_model(), nullptr);
    pipeline::MapBuildRequest build = small_build();
    build.radius_m = 1.5;
    const pipeline::MapBuildPlanSummary plan = pipeline::estimate_map_build(lean, build);
    EXPECT_EQ(plan.excluded_voxels, pipeline::estimate_map_build(full, build).excluded_voxels);
    EXPECT_EQ(plan.excluded_voxels > 0, bodies);
    const pipeline::MapBuildResult a = pipeline::build_reachability_map(lean, build);
    const pipeline::MapBuildResult b = pipeline::build_reachability_map(full, build);
    ASSERT_TRUE(a.map.has_value() && b.map.has_value());
    expect_same_maps(*a.map, *b.map);
  }
}

// A numeric solver builds the map with the request's iteration budget (the arm's solver keeps its
// own): the same map as the builder given a solver of that budget, and fewer reachable poses with
// a budget too small to converge from the first seeds.
TEST(PipelineMapBuild, NumericIkSpendsTheRequestedBudgetPerPose) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  o.ik = "numeric";
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), o);
  ASSERT_EQ(arm.solver().name(), "numeric");
  pipeline::MapBuildRequest request = small_build();
  request.body_filter = false;
  const BuildPlan plan = plan_by_hand(arm, request);
  std::vector<std::size_t> reachable;
  for (const int budget : {500, 3}) {
    SCOPED_TRACE(budget);
    request.numeric_ik_budget = budget;
    const pipeline::MapBuildResult built = pipeline::build_reachability_map(arm, request);
    ASSERT_TRUE(built.map.has_value());
    BuildState state = make_build_state(plan);
    IkSolverOptions ik;
    ik.numeric.iteration_budget = budget;
    const auto solver = make_ik_solver(arm.chain(), "numeric", ik);
    BuildOptions options;
    options.threads = 1;
    ASSERT_EQ(run_build(arm.chain(), *solver, plan, state, options), BuildStatus::Complete);
    expect_same_maps(*built.map, assemble_map(plan, state, arm.chain().dof(), {}));
    reachable.push_back(built.map->poses.size());
  }
  EXPECT_GT(reachable[0], 20U);
  EXPECT_LT(reachable[1], reachable[0] / 2);
  request.numeric_ik_budget = 0;
  EXPECT_THAT([&] { (void)pipeline::build_reachability_map(arm, request); },
              ThrowsMessage<Error>(HasSubstr("numeric IK budget must be >= 1 iteration, not 0")));
}

TEST(PipelineMapBuild, CancelledBuildKeepsACheckpointAndResumesToTheSameMap) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), without_collision());
  const std::filesystem::path dir = fresh_dir("pipeline_resume");
  pipeline::MapBuildRequest request = small_build();
  request.output = dir / "map.h5";

  std::atomic<bool> cancel{true};  // cancelled before the first chunk
  pipeline::MapBuildHooks hooks;
  hooks.cancel = &cancel;
  const pipeline::MapBuildResult stopped = pipeline::build_reachability_map(arm, request, hooks);
  EXPECT_EQ(stopped.status, BuildStatus::Cancelled);
  EXPECT_FALSE(std::filesystem::exists(request.output));
  EXPECT_TRUE(std::filesystem::exists(pipeline::checkpoint_path(request.output)));
  EXPECT_THAT([&] { static_cast<void>(pipeline::build_reachability_map(arm, request)); },
              ThrowsMessage<Error>(HasSubstr("continue it with --resume")));

  request.resume = true;
  std::vector<std::string> notes;
  hooks.cancel = nullptr;
  hooks.on_note = [&](const std::string& n) { notes.push_back(n); };
  const pipeline::MapBuildResult resumed = pipeline::build_reachability_map(arm, request, hooks);
  ASSERT_EQ(resumed.status, BuildStatus::Complete);
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_THAT(notes[0], HasSubstr("resuming"));
  EXPECT_TRUE(std::filesystem::exists(request.output));
  EXPECT_FALSE(std::filesystem::exists(pipeline::checkpoint_path(request.output)));

  pipeline::MapBuildRequest fresh = small_build();
  const pipeline::MapBuildResult reference = pipeline::build_reachability_map(arm, fresh);
  expect_same_maps(io::load_map(request.output), *reference.map);
}

TEST(PipelineMapBuild, SaysItsWorkBeforeItStarts) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), without_collision());
  pipeline::MapBuildRequest request = small_build();
  request.radius_m = 0.0;  // from the tool's reach
  std::optional<pipeline::MapBuildPlanSummary> said;
  BuildProgress last;
  pipeline::MapBuildHooks hooks;
  hooks.on_start = [&](const pipeline::MapBuildPlanSummary& s) { said = s; };
  hooks.on_progress = [&](const BuildProgress& p) { last = p; };
  const pipeline::MapBuildResult built = pipeline::build_reachability_map(arm, request, hooks);
  ASSERT_EQ(built.status, BuildStatus::Complete);
  ASSERT_TRUE(said.has_value());

  // The poses said are the poses sampled, each evaluated once.
  EXPECT_EQ(said->poses, said->voxels * said->poses_per_voxel);
  EXPECT_EQ(said->poses, built.poses_sampled);
  EXPECT_EQ(said->poses_to_do, said->poses);
  EXPECT_EQ(built.poses_done, built.poses_sampled);
  EXPECT_EQ(last.poses_this_run, said->poses);
  EXPECT_EQ(last.poses_total, said->poses);
  EXPECT_EQ(said->voxels, built.map->metadata.voxels_sampled);
  // The memory bound holds for the map, and the time comes from a timed sample.
  EXPECT_GE(said->estimated_bytes, test::memory_of(*built.map));
  EXPECT_EQ(said->timed_poses, std::min<std::size_t>(request.estimate_poses, said->poses));
  EXPECT_GT(said->estimated_seconds, 0.0);
  // The default workspace: the tool's reach plus one voxel, below the sum of the offsets.
  EXPECT_GT(said->reach_m, 0.0);
  EXPECT_LT(said->reach_m, arm.chain().reach_radius());
  EXPECT_DOUBLE_EQ(said->radius_m, said->reach_m + request.resolution_m);
  EXPECT_THAT(said->region, HasSubstr("cube:half_width="));

  // Said on its own, the same plan.
  const pipeline::MapBuildPlanSummary alone = pipeline::estimate_map_build(arm, request);
  EXPECT_EQ(alone.poses, said->poses);
  EXPECT_EQ(alone.estimated_bytes, said->estimated_bytes);
  EXPECT_EQ(alone.region, said->region);
  EXPECT_EQ(alone.timed_poses, said->timed_poses);
  // A given radius is the radius.
  request.radius_m = 0.5;
  const pipeline::MapBuildPlanSummary given = pipeline::estimate_map_build(arm, request);
  EXPECT_EQ(given.reach_m, 0.0);
  EXPECT_EQ(given.radius_m, 0.5);
  request.estimate_poses = 0;
  EXPECT_EQ(pipeline::estimate_map_build(arm, request).estimated_seconds, 0.0);
}

// Not a benchmark: one thread for the sample and the build, and a factor of 5 either way, so that
// a loaded machine slows both alike.
TEST(PipelineMapBuild, TimeEstimateIsWithinAFactorOfTheBuild) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), pipeline::ArmOptions{});
  ASSERT_NE(arm.self_collision(), nullptr);
  pipeline::MapBuildRequest request;
  request.resolution_m = 0.15;
  request.sampling = "fibonacci:24";
  request.threads = 1;
  std::optional<pipeline::MapBuildPlanSummary> said;
  pipeline::MapBuildHooks hooks;
  hooks.on_start = [&](const pipeline::MapBuildPlanSummary& s) { said = s; };
  const pipeline::MapBuildResult built = pipeline::build_reachability_map(arm, request, hooks);
  ASSERT_EQ(built.status, BuildStatus::Complete);
  ASSERT_TRUE(said.has_value());
  const double ratio = said->estimated_seconds / built.seconds;
  EXPECT_GT(ratio, 0.2) << "estimated " << said->estimated_seconds << " s, took " << built.seconds
                        << " s";
  EXPECT_LT(ratio, 5.0) << "estimated " << said->estimated_seconds << " s, took " << built.seconds
                        << " s";
}

TEST(PipelineMapBuild, InterruptedBuildCountsThePosesDone) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), without_collision());
  const std::filesystem::path dir = fresh_dir("pipeline_count");
  pipeline::MapBuildRequest request = small_build();
  request.output = dir / "map.h5";
  request.resolution_m = 0.03;  // long enough to be stopped after its first chunks
  request.threads = 1;
  std::atomic<bool> cancel{false};
  pipeline::MapBuildHooks hooks;
  hooks.cancel = &cancel;
  hooks.on_progress = [&](const BuildProgress& p) {
    if (p.chunks_done > 0) {
      cancel = true;
    }
  };
  const pipeline::MapBuildResult stopped = pipeline::build_reachability_map(arm, request, hooks);
  if (stopped.status == BuildStatus::Complete) {
    GTEST_SKIP() << "the build ended before it could be stopped";
  }
  // Chunks of 4 voxels x 6 poses, the last one possibly shorter.
  const std::uint64_t per_chunk = 4 * 6;
  EXPECT_GT(stopped.chunks_done, 0U);
  EXPECT_LE(stopped.poses_done, stopped.chunks_done * per_chunk);
  EXPECT_GT(stopped.poses_done, (stopped.chunks_done - 1) * per_chunk);
  EXPECT_LT(stopped.poses_done, stopped.poses_sampled);
}

TEST(PipelineMapBuild, EvaluationIsRecordedInTheFile) {
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), without_collision());
  const std::filesystem::path dir = fresh_dir("pipeline_eval");
  pipeline::MapBuildRequest request = small_build();
  request.output = dir / "map.h5";
  request.evaluate_poses = 200;
  request.evaluation_seed = 7;
  const pipeline::MapBuildResult built = pipeline::build_reachability_map(arm, request);
  ASSERT_EQ(built.status, BuildStatus::Complete);
  ASSERT_TRUE(built.evaluation.has_value());
  EXPECT_EQ(built.evaluation->uniform.total(), 200U);
  const std::vector<MapEvaluationRecord>& records = built.map->metadata.evaluations;
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].pose_set, "uniform");
  EXPECT_EQ(records[1].pose_set, "fk");
  EXPECT_EQ(records[0].seed, 7U);
  EXPECT_EQ(records[0].exact, "ik=ur,collision=none");
  EXPECT_EQ(io::load_map(request.output).metadata.evaluations, records);

  // As map evaluate would find it on the written map.
  MapEvaluationOptions by_hand;
  by_hand.samples = 200;
  by_hand.fk_samples = 200;
  by_hand.seed = 7;
  const EvaluationResult again =
      pipeline::evaluate_accuracy(arm, io::load_map(request.output), by_hand);
  EXPECT_EQ(evaluation_records(again, 7, pipeline::exact_answer(arm)), records);

  // Without the request, nothing is evaluated or recorded.
  request.evaluate_poses = 0;
  request.output.clear();
  const pipeline::MapBuildResult plain = pipeline::build_reachability_map(arm, request);
  EXPECT_FALSE(plain.evaluation.has_value());
  EXPECT_TRUE(plain.map->metadata.evaluations.empty());
}

TEST(PipelineMapQuery, AnswersAsTheLookupCalledByHand) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  const pipeline::Arm arm(pipeline::load_robot(ur5_like()), o);
  auto map = std::make_shared<const ReachabilityMap>(
      *pipeline::build_reachability_map(arm, small_build()).map);
  const pipeline::MapQuery query(map);
  const MapLookup lookup(*map);
  const SphereOffsets offsets = sphere_offsets(parse_sampling(map->metadata.sampling));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 200; ++i) {
    Pose T = Pose::Identity();
    T.translation() = Vector3(u(rng), u(rng), u(rng));
    T.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const MapEstimate a = query.estimate(T);
    const MapEstimate b = estimate_pose(*map, lookup, &offsets, T);
    EXPECT_EQ(a.sphere, b.sphere);
    EXPECT_EQ(a.predicted_reachable, b.predicted_reachable);
  }
}

// The UR5-like arm without self-collision, a small inverse map of it and two tasks beside it.
struct SmallPlacement {
  std::shared_ptr<const pipeline::Arm> arm;
  ReachabilityMap irm;
  std::vector<Pose> tasks;
};

SmallPlacement small_placement() {
  pipeline::ArmOptions o;
  o.self_collision = false;
  SmallPlacement p;
  p.arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(ur5_like()), o);
  p.irm = invert_map(*pipeline::build_reachability_map(*p.arm, small_build()).map);
  p.tasks.assign(2, Pose::Identity());
  p.tasks[0].translation() = Vector3(1.0, 0.3, 0.4);
  p.tasks[1].translation() = Vector3(1.1, 0.1, 0.4);
  return p;
}

// A placement through the pipeline equals place_base on the same problem built by hand.
TEST(PipelinePlacement, EqualsPlaceBaseCalledByHand) {
  auto [arm, irm, tasks] = small_placement();
  for (Pose& T : tasks) {
    T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(3.14159265358979, Vector3::UnitX()));
  }
  PlacementOptions options;
  options.n_bases = 3;
  options.threads = 1;
  const pipeline::PlacementSetup setup(arm, tasks, {}, options.method);
  EXPECT_THAT(setup.notes(), ::testing::Contains(HasSubstr("self-collision is not checked")));
  const PlacementResult via_pipeline = setup.place(irm, options);

  PlacementProblem problem;
  problem.chain = &arm->chain();
  problem.ik = &arm->solver();
  problem.T_world_tasks = tasks;
  const PlacementResult by_hand = place_base(problem, irm, options);
  ASSERT_EQ(via_pipeline.bases.size(), by_hand.bases.size());
  ASSERT_FALSE(by_hand.bases.empty());
  for (std::size_t i = 0; i < by_hand.bases.size(); ++i) {
    EXPECT_TRUE(test::pose_near(via_pipeline.bases[i].T_world_base, by_hand.bases[i].T_world_base,
                                1e-12, 1e-12));
    EXPECT_EQ(via_pipeline.bases[i].reached, by_hand.bases[i].reached);
    EXPECT_DOUBLE_EQ(via_pipeline.bases[i].score, by_hand.bases[i].score);
  }
}

TEST(PipelinePlacement, VerticalPlacesTheRootAndSceneNeedsTheCollisionModel) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  const auto arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(ur5_like()), o);
  std::vector<Pose> tasks(1, Pose::Identity());
  tasks[0].translation() = Vector3(0.5, 0, 0.3);
  const pipeline::PlacementSetup vertical(arm, tasks, {}, PlacementMethod::Vertical);
  EXPECT_TRUE(test::pose_near(vertical.T_placed_chainbase(), arm->chain().T_root_base(), 0, 0));
  pipeline::PlacementRequest with_scene;
  with_scene.scene = Scene{};
  EXPECT_THAT(
      [&] { const pipeline::PlacementSetup s(arm, tasks, with_scene, PlacementMethod::Pca); },
      ThrowsMessage<Error>(HasSubstr("collision model")));
  EXPECT_THAT([&] { const pipeline::PlacementSetup s(arm, {}, {}, PlacementMethod::Pca); },
              ThrowsMessage<Error>(HasSubstr("task")));
}

// The vertical method stands a ground robot on its base_footprint: with that frame 0.15 m below
// the root link, every base's root link is 0.15 m above the floor and its ground pose on it.
TEST(PipelinePlacement, VerticalStandsTheRobotOnItsFootprint) {
  REULEAUX_SKIP_IN_LIGHT_RUNS();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "footprint";
  std::filesystem::create_directories(dir);
  std::ifstream in(test::bundled("robots/ur5_like/ur5_like.urdf"));
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end = urdf.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  urdf.insert(end,
              "  <link name=\"base_footprint\"/>\n"
              "  <joint name=\"footprint_joint\" type=\"fixed\"><parent link=\"base_link\"/>"
              "<child link=\"base_footprint\"/><origin xyz=\"0.02 0 -0.15\"/></joint>\n");
  {
    std::ofstream out(dir / "ur5_like_on_wheels.urdf");
    out << urdf;
  }
  pipeline::RobotRequest request = ur5_like();
  request.urdf = dir / "ur5_like_on_wheels.urdf";
  pipeline::ArmOptions o;
  o.self_collision = false;
  const auto arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(request), o);
  const pipeline::GroundFrame ground = pipeline::ground_frame(arm->robot().model);
  EXPECT_EQ(ground.link, "base_footprint");
  EXPECT_TRUE(test::pose_near(ground.T_root_ground, Pose(Eigen::Translation3d(0.02, 0.0, -0.15)),
                              1e-12, 1e-12));

  const ReachabilityMap irm =
      invert_map(*pipeline::build_reachability_map(*arm, vertical_build()).map);
  const std::vector<Pose> tasks =
      tasks_pointing_down({Vector3(0.6, 0.2, 0.5), Vector3(0.7, 0.0, 0.45)});
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.yaw_samples = 12;  // light enough for the sanitizer build
  options.n_bases = 4;
  options.floor_z_m = 0.1;
  pipeline::PlacementRequest root;
  root.placed = pipeline::PlacedFrame::RobotRoot;
  const pipeline::PlacementSetup setup(arm, tasks, root, options.method);
  EXPECT_EQ(setup.placed_link(), "base_link");
  EXPECT_THAT(
      setup.notes(),
      ::testing::Contains(HasSubstr("stands on its ground frame 'base_footprint', 0.15 m below")));
  const PlacementResult result = setup.place(irm, options);
  ASSERT_FALSE(result.bases.empty());
  for (const BaseEvaluation& b : result.bases) {
    EXPECT_NEAR(b.T_world_base.translation().z(), 0.25, 1e-9);
    EXPECT_NEAR((b.T_world_base * setup.T_placed_ground()).translation().z(), 0.1, 1e-9);
  }
  // The arm base placed instead: on the floor itself, as before.
  pipeline::PlacementRequest arm_base;
  arm_base.placed = pipeline::PlacedFrame::ArmBase;
  const pipeline::PlacementSetup on_arm(arm, tasks, arm_base, options.method);
  for (const BaseEvaluation& b : on_arm.place(irm, options).bases) {
    EXPECT_NEAR(b.T_world_base.translation().z(), 0.1, 1e-9);
  }
}

// The UR5-like arm turns fully about its first joint, so every heading of an upright base on the
// same spot reaches the same: the tie is broken toward facing the tasks.
TEST(PipelinePlacement, VerticalTiesFaceTheTasks) {
  REULEAUX_SKIP_IN_LIGHT_RUNS();
  const VerticalUr5 ur5;
  const auto& [arm, irm, tasks] = ur5;
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.yaw_samples = 12;  // light enough for the sanitizer build
  options.n_bases = 5;
  options.refine = false;
  const pipeline::PlacementSetup setup(arm, tasks, {}, options.method);
  const PlacementResult result = setup.place(irm, options);
  ASSERT_FALSE(result.bases.empty());
  const Vector3 centroid(0.65, 0.1, 0.3);
  const double step = 2.0 * 3.14159265358979 / static_cast<double>(options.yaw_samples);
  for (const BaseEvaluation& b : result.bases) {
    const Vector3 d = centroid - b.T_world_base.translation();
    const double off = std::remainder(std::atan2(d.y(), d.x()) - yaw_of(b.T_world_base.linear()),
                                      2.0 * 3.14159265358979);
    EXPECT_LE(std::abs(off), 0.5 * step + 1e-9)
        << "base at " << b.T_world_base.translation().transpose() << " faces "
        << yaw_of(b.T_world_base.linear()) << " rad";
  }
  // The arm's joints turn +-2 pi: the table counts configurations, the 2 pi copies apart.
  const TaskReach& t = result.bases.front().tasks.front();
  ASSERT_TRUE(t.reached);
  EXPECT_GT(t.solution_count, t.branch_count);
  const std::string table = pipeline::placement_table(
      {&result, tasks, {"a", "b"}, arm->chain().joint_names(), setup.placed_link(), {}, {}});
  EXPECT_THAT(table, HasSubstr("[x] a  (" + std::to_string(t.branch_count) + " configurations, " +
                               std::to_string(t.solution_count) + " solutions with 2 pi turns)"));
}

// --min-separation: the best bases without it cluster; with it, every pair lies apart.
TEST(PipelinePlacement, MinimumSeparationSpreadsTheBases) {
  REULEAUX_SKIP_IN_LIGHT_RUNS();
  const VerticalUr5 ur5;
  const auto& [arm, irm, tasks] = ur5;
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.yaw_samples = 12;  // light enough for the sanitizer build
  options.n_bases = 5;
  const pipeline::PlacementSetup setup(arm, tasks, {}, options.method);
  const auto closest_pair = [](const std::vector<BaseEvaluation>& bases) {
    double closest = 1e9;
    for (std::size_t i = 0; i < bases.size(); ++i) {
      for (std::size_t j = i + 1; j < bases.size(); ++j) {
        closest = std::min(
            closest,
            (bases[i].T_world_base.translation() - bases[j].T_world_base.translation()).norm());
      }
    }
    return closest;
  };
  const PlacementResult clustered = setup.place(irm, options);
  ASSERT_EQ(clustered.bases.size(), 5U);
  EXPECT_LT(closest_pair(clustered.bases), 0.5);
  options.min_separation_m = 0.5;
  const PlacementResult spread = setup.place(irm, options);
  ASSERT_GE(spread.bases.size(), 2U);
  EXPECT_GE(closest_pair(spread.bases), 0.5);
  // The best base is the same either way; the others are the best that keep the distance.
  EXPECT_EQ(spread.bases.front().reached, clustered.bases.front().reached);
  EXPECT_NEAR(spread.bases.front().score, clustered.bases.front().score, 1e-9);
}

// The shared Husky + UR5 (root base_link 0.132 m above base_footprint): its wheels touch the
// floor in every vertical result.
TEST(PipelinePlacement, HuskyWheelsTouchTheFloor) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  REULEAUX_SKIP_IN_LIGHT_RUNS();
  pipeline::RobotRequest request;
  request.urdf = test::shared_robot("husky_ur5/husky_ur5.urdf");
  request.base_link = "ur5_arm_base_link";
  request.tip_link = "ur5_arm_tool0";
  pipeline::ArmOptions o;
  o.self_collision = false;
  const auto arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(request), o);
  const pipeline::GroundFrame ground = pipeline::ground_frame(arm->robot().model);
  ASSERT_EQ(ground.link, "base_footprint");
  EXPECT_NEAR(ground.T_root_ground.translation().z(), -0.13228, 1e-9);
  const ReachabilityMap irm =
      invert_map(*pipeline::build_reachability_map(*arm, vertical_build()).map);
  const std::vector<Pose> tasks = tasks_pointing_down({Vector3(1.0, 0.0, 0.6)});
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.yaw_samples = 12;  // light enough for the sanitizer build
  options.n_bases = 3;
  const pipeline::PlacementSetup setup(arm, tasks, {}, options.method);
  const PlacementResult result = setup.place(irm, options);
  ASSERT_FALSE(result.bases.empty());
  for (const BaseEvaluation& b : result.bases) {
    // The wheels' contact is base_footprint: at the floor (z = 0).
    EXPECT_NEAR((b.T_world_base * setup.T_placed_ground()).translation().z(), 0.0, 1e-9);
    EXPECT_NEAR(b.T_world_base.translation().z(), 0.13228, 1e-9);
  }
  // The union map drawn for the placement (place --plot, the viewer) is the one searched.
  const UnionMapOptions drawn = setup.union_map_options(setup.problem(), options);
  EXPECT_TRUE(drawn.floor.enabled);
  EXPECT_NEAR(drawn.floor.z_m, 0.13228, 1e-9);
}

// One base scored by PlacementSetup::evaluate (other tasks through problem_for) gives what the
// User method of place() gives for that base: the numbers `reuleaux place --method user`
// prints. Its solutions reproduce the tasks by forward kinematics from that base.
TEST(PipelinePlacement, EvaluateEqualsTheUserMethodAndItsSolutionsReachTheTasks) {
  const auto arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(ur5_like()),
                                                         pipeline::ArmOptions{});
  std::vector<Pose> tasks(3, Pose::Identity());
  tasks[0].translation() = Vector3(0.5, 0.2, 0.3);
  tasks[1].translation() = Vector3(0.55, 0.0, 0.3);
  tasks[2].translation() = Vector3(2.5, 0.0, 0.3);  // out of reach
  for (Pose& T : tasks) {
    T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(3.14159265358979, Vector3::UnitX()));
  }
  const pipeline::PlacementSetup setup(arm, {Pose::Identity()}, {}, PlacementMethod::User);
  const PlacementProblem problem = setup.problem_for(tasks);
  ASSERT_EQ(problem.T_world_tasks.size(), 3U);
  const auto ws = setup.make_workspace();
  Pose T_world_base = Pose::Identity();
  T_world_base.translation() = Vector3(0.05, -0.02, 0.0);
  const BaseEvaluation live = setup.evaluate(problem, T_world_base, {}, *ws);

  const pipeline::PlacementSetup user(arm, tasks, {}, PlacementMethod::User);
  PlacementOptions options;
  options.method = PlacementMethod::User;
  options.user_bases = {T_world_base};
  options.threads = 1;
  const PlacementResult by_place = user.place(ReachabilityMap{}, options);
  ASSERT_EQ(by_place.bases.size(), 1U);
  const BaseEvaluation& ref = by_place.bases.front();
  EXPECT_EQ(live.reached, 2U);
  EXPECT_EQ(live.reached, ref.reached);
  EXPECT_DOUBLE_EQ(live.score, ref.score);
  EXPECT_EQ(live.total_solutions, ref.total_solutions);
  ASSERT_EQ(live.tasks.size(), 3U);
  EXPECT_FALSE(live.tasks[2].reached);
  KinematicsWorkspace kin(arm->chain());
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(live.tasks[i].solution_count, ref.tasks[i].solution_count);
    // The physical configurations (2 pi equivalents are counted, not listed), as place keeps.
    ASSERT_EQ(live.tasks[i].solutions.cols(), ref.tasks[i].solutions.cols());
    EXPECT_EQ(live.tasks[i].solutions.cols() > 0, live.tasks[i].reached);
    for (Eigen::Index k = 0; k < live.tasks[i].solutions.cols(); ++k) {
      const Pose T_base_tool =
          forward_kinematics(arm->chain(), live.tasks[i].solutions.col(k), kin);
      EXPECT_TRUE(test::pose_near(T_world_base * T_base_tool, tasks[i], 1e-6, 1e-6));
    }
  }
  // A second evaluation with the same workspace gives the same numbers.
  EXPECT_DOUBLE_EQ(setup.evaluate(problem, T_world_base, {}, *ws).score, live.score);
  // Moving the base away loses the tasks.
  T_world_base.translation() = Vector3(-3.0, 0.0, 0.0);
  EXPECT_EQ(setup.evaluate(problem, T_world_base, {}, *ws).reached, 0U);

  EXPECT_THAT([&] { (void)setup.problem_for({}); }, ThrowsMessage<Error>(HasSubstr("task")));
  PlacementProblem foreign = user.problem();
  foreign.chain = nullptr;
  EXPECT_THAT([&] { (void)setup.evaluate(foreign, T_world_base, {}, *ws); },
              ThrowsMessage<Error>(HasSubstr("not one of this setup")));
}

// A set cancel flag stops a search: the result says so and holds no base; a clear flag
// changes nothing.
TEST(PipelinePlacement, CancelledSearchReturnsNoBases) {
  const auto [arm, irm, tasks] = small_placement();
  const pipeline::PlacementSetup setup(arm, tasks, {}, PlacementMethod::Pca);
  PlacementOptions options;
  options.n_bases = 2;
  options.threads = 2;
  const PlacementResult plain = setup.place(irm, options);
  std::atomic<bool> cancel{false};
  options.cancel = &cancel;
  const PlacementResult with_flag = setup.place(irm, options);
  EXPECT_FALSE(with_flag.cancelled);
  ASSERT_EQ(with_flag.bases.size(), plain.bases.size());
  ASSERT_FALSE(plain.bases.empty());
  EXPECT_DOUBLE_EQ(with_flag.bases.front().score, plain.bases.front().score);
  cancel = true;
  for (const PlacementMethod m : {PlacementMethod::Pca, PlacementMethod::Vertical}) {
    options.method = m;
    const PlacementResult stopped = setup.place(irm, options);
    EXPECT_TRUE(stopped.cancelled);
    EXPECT_TRUE(stopped.bases.empty());
    EXPECT_TRUE(stopped.cover.empty());
  }
}

// A weak map (four poses per sphere, 0.25 m voxels) gives the vertical method no base that
// reaches both tasks; the placement then widens its search around the tasks, says so, and the
// bases it returns are exact evaluations that do reach them. Without widening it returns fewer.
TEST(PipelinePlacement, WeakMapWidensTheSearch) {
  pipeline::ArmOptions o;
  o.self_collision = false;
  const auto arm = std::make_shared<const pipeline::Arm>(pipeline::load_robot(ur5_like()), o);
  pipeline::MapBuildRequest weak = small_build();
  weak.sampling = "fibonacci:4";
  const ReachabilityMap irm = invert_map(*pipeline::build_reachability_map(*arm, weak).map);
  const std::vector<Pose> tasks =
      tasks_pointing_down({Vector3(0.6, 0.2, 0.3), Vector3(0.7, 0.0, 0.3)});
  pipeline::PlacementRequest request;
  request.placed = pipeline::PlacedFrame::ArmBase;
  const pipeline::PlacementSetup setup(arm, tasks, request, PlacementMethod::Vertical);
  PlacementOptions options;
  options.method = PlacementMethod::Vertical;
  options.n_bases = 3;
  options.threads = 2;
  options.widen = false;
  const PlacementResult narrow = setup.place(irm, options);
  EXPECT_EQ(narrow.widened_bases, 0U);
  const auto full_reach = [&](const PlacementResult& r) {
    return std::count_if(r.bases.begin(), r.bases.end(),
                         [&](const BaseEvaluation& b) { return b.reached == tasks.size(); });
  };
  ASSERT_LT(full_reach(narrow), 3) << "the map is not weak enough for this test";
  options.widen = true;
  const PlacementResult wide = setup.place(irm, options);
  EXPECT_GT(wide.widened_bases, 0U);
  EXPECT_EQ(full_reach(wide), 3);
  for (const BaseEvaluation& b : wide.bases) {
    EXPECT_NEAR(b.T_world_base.translation().z(), 0.0, 1e-9);
    // Each returned base is an exact evaluation: a reached task has valid configurations.
    for (const TaskReach& t : b.tasks) {
      EXPECT_EQ(t.reached, t.branch_count > 0);
    }
  }
  const std::string table = pipeline::placement_table({&wide,
                                                       tasks,
                                                       {"a", "b"},
                                                       arm->chain().joint_names(),
                                                       setup.placed_link(),
                                                       setup.T_placed_ground(),
                                                       {}});
  EXPECT_THAT(table, HasSubstr("the search was widened to"));
  // The estimate said the widened work before it ran.
  const PlacementEstimate e = setup.estimate(irm, options);
  EXPECT_GT(e.widened, 0U);
  EXPECT_GE(e.evaluations + e.widened, wide.bases_evaluated);
}

// Without a base_footprint, a ground robot stands on the lowest point of its collision geometry:
// here its wheel (a cylinder on its side, 0.1 m radius at the root's height), not its arm, which
// hangs 0.15 m below the root at q = 0 but moves.
TEST(PipelinePlacement, GroundWithoutFootprintIsTheLowestGeometryOffTheArm) {
  pipeline::RobotRequest r;
  r.urdf = test::test_data("wheeled_base.urdf");
  r.base_link = "chassis";
  r.tip_link = "tip";
  pipeline::ArmOptions o;
  o.self_collision = false;
  o.ik = "numeric";
  const auto arm = pipeline::make_arm(r, o);
  const pipeline::GroundFrame ground = pipeline::ground_frame(arm->robot().model, &arm->chain());
  EXPECT_EQ(ground.link, "the lowest point of its collision geometry");
  EXPECT_TRUE(test::pose_near(ground.T_root_ground, Pose(Eigen::Translation3d(0.0, 0.0, -0.1)),
                              1e-9, 1e-12));
  // Counting the arm's links, the hanging boom is the lowest: its box ends 0.5 m below its
  // joint, which is 0.35 m above the root.
  EXPECT_NEAR(pipeline::ground_frame(arm->robot().model).T_root_ground.translation().z(), -0.15,
              1e-9);
  const pipeline::PlacementSetup setup(arm, tasks_pointing_down({Vector3(0.5, 0.0, 0.2)}), {},
                                       PlacementMethod::Vertical);
  EXPECT_THAT(setup.notes(), ::testing::Contains(HasSubstr(
                                 "stands on the lowest point of its collision geometry (it has no "
                                 "base_footprint), 0.1 m below its root link 'chassis'")));
}

}  // namespace
}  // namespace reuleaux
