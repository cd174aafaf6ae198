// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/checkpoint_file.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/positioner.hpp"
#include "support/test_support.hpp"
#include <Eigen/SVD>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kL1 = 0.5;
constexpr double kL2 = 0.3;

struct Positioner {
  RobotModel model = test::positioner(kL1, kL2);
  KinematicChain chain{model, {"base_link", "tip", Pose::Identity(), {}}};
  test::PositionerIk ik{chain, kL1, kL2};
};

/// Light sampling (fewer points when REULEAUX_TEST_SCALE is below 1, as under sanitizers).
SphereSampling light_sampling() {
  return {SamplingScheme::Fibonacci, static_cast<std::size_t>(std::max(4, test::scaled(24))), 1};
}

PlanOptions positioner_plan(double res = 0.15) {
  PlanOptions o;
  o.resolution_m = res;
  o.radius_m = 0.9;
  o.chunk_voxels = 16;
  o.sampling = light_sampling();
  return o;
}

ReachabilityMap build(const Positioner& p, const PlanOptions& plan_options,
                      const BuildOptions& options) {
  const BuildPlan plan = make_build_plan(plan_options, p.chain.reach_radius(), p.chain.dof());
  BuildState state = make_build_state(plan);
  EXPECT_EQ(run_build(p.chain, p.ik, plan, state, options), BuildStatus::Complete);
  return assemble_map(plan, state, p.chain.dof(), {});
}

void expect_identical(const ReachabilityMap& a, const ReachabilityMap& b) {
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t s = 0; s < a.spheres.size(); ++s) {
    EXPECT_EQ(a.spheres[s].centre, b.spheres[s].centre);
    EXPECT_EQ(a.spheres[s].sampled, b.spheres[s].sampled);
    EXPECT_EQ(a.spheres[s].reachable, b.spheres[s].reachable);
    EXPECT_EQ(a.spheres[s].first_pose, b.spheres[s].first_pose);
  }
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_EQ(a.poses[i].sphere, b.poses[i].sphere);
    EXPECT_EQ(a.poses[i].sample, b.poses[i].sample);
    EXPECT_EQ(a.poses[i].position, b.poses[i].position);
    EXPECT_EQ(a.poses[i].orientation.coeffs(), b.poses[i].orientation.coeffs());
    EXPECT_EQ(a.poses[i].solution_count, b.poses[i].solution_count);
    EXPECT_EQ(a.poses[i].manipulability, b.poses[i].manipulability);
  }
  EXPECT_EQ(a.joint_solutions, b.joint_solutions);
  EXPECT_EQ(a.all_solutions, b.all_solutions);
  EXPECT_EQ(a.all_solution_first, b.all_solution_first);
}

TEST(ReachabilityBuilder, ReachableVoxelsMatchTheShellInClosedForm) {
  const Positioner p;
  // The original 50-pose scheme; a coarser grid when the test scale is reduced.
  PlanOptions plan_options = positioner_plan(test::scaled(100) >= 100 ? 0.1 : 0.25);
  plan_options.sampling = SphereSampling{};
  const BuildPlan plan = make_build_plan(plan_options, p.chain.reach_radius(), 3);
  const ReachabilityMap map = build(p, plan_options, {});
  const double r = plan.sphere_radius_m;
  const double r_min = kL1 - kL2;
  const double r_max = kL1 + kL2;
  // Oracle: a pose is reachable iff its position lies in the shell r_min <= |p| <= r_max.
  std::size_t expected_spheres = 0;
  std::size_t full = 0;
  std::size_t sphere = 0;
  for (const Vector3& c : plan.centres) {
    std::uint32_t expected = 0;
    for (std::size_t k = 0; k < plan.offsets.direction.size(); ++k) {
      const double d = (c + r * plan.offsets.direction[k]).norm();
      expected += d >= r_min - 1e-12 && d <= r_max + 1e-12 ? 1U : 0U;
    }
    if (expected == 0) {
      continue;
    }
    ++expected_spheres;
    ASSERT_LT(sphere, map.spheres.size());
    EXPECT_EQ(map.spheres[sphere].centre, c);
    EXPECT_EQ(map.spheres[sphere].reachable, expected) << c.transpose();
    // Whole spheres inside the shell have D = 100 (the paper's blue class).
    if (c.norm() >= r_min + r + 1e-9 && c.norm() <= r_max - r - 1e-9) {
      EXPECT_DOUBLE_EQ(map.spheres[sphere].reachability_index(), 100.0);
      EXPECT_EQ(classify(map.spheres[sphere].reachability_index()), ReachabilityClass::Blue);
      ++full;
    }
    ++sphere;
  }
  EXPECT_EQ(map.spheres.size(), expected_spheres);
  EXPECT_GT(full, 0U);
  EXPECT_EQ(map.metadata.sampling, "reuleaux50");
  EXPECT_EQ(map.metadata.voxels_sampled, plan.centres.size());
}

TEST(ReachabilityBuilder, StoredSolutionsReachTheirPoseAndAreTheMostManipulable) {
  const Positioner p;
  BuildOptions options;
  options.store_all_solutions = true;
  const ReachabilityMap map = build(p, positioner_plan(), options);
  ASSERT_GT(map.poses.size(), 100U);
  KinematicsWorkspace ws(p.chain);
  Jacobian J(6, 3);
  for (std::size_t i = 0; i < map.poses.size(); i += 7) {
    const MapPose& pose = map.poses[i];
    const auto first = static_cast<Eigen::Index>(map.all_solution_first[i]);
    const auto count = static_cast<Eigen::Index>(map.all_solution_first[i + 1]) - first;
    EXPECT_EQ(count, pose.solution_count);
    double best = -1.0;
    for (Eigen::Index k = 0; k < count; ++k) {
      const Pose T = forward_kinematics(p.chain, map.all_solutions.col(first + k), ws);
      EXPECT_LT((T.translation() - pose.position).norm(), 1e-9);
      jacobian(p.chain, ws, J);
      best = std::max(best, std::sqrt((J.transpose() * J).determinant()));
    }
    const Pose T =
        forward_kinematics(p.chain, map.joint_solutions.col(static_cast<Eigen::Index>(i)), ws);
    EXPECT_LT((T.translation() - pose.position).norm(), 1e-9);
    EXPECT_NEAR(pose.manipulability, best, 1e-6 * (1.0 + best));
  }
}

// On a six-joint arm each configuration has a wrist-flipped twin of the same manipulability:
// the stored one is the most manipulable, and of ties within rounding the first the solver
// returns.
TEST(PoseEvaluator, BestSolutionIsTheMostManipulableAndTiesGoToTheFirst) {
  const auto loaded = io::load_urdf(test::bundled("robots/ur5_like/ur5_like.urdf"));
  const KinematicChain chain(loaded.model, {"base_link", "tool0", Pose::Identity(), {}});
  const auto solver = make_ik_solver(chain, "ur");
  PoseEvaluator evaluator(chain, *solver, nullptr);
  evaluator.set_expand_equivalents(false);
  KinematicsWorkspace ws(chain);
  Jacobian J(6, 6);
  std::mt19937_64 rng(11);
  int ties = 0;
  for (int n = 0; n < 300; ++n) {
    const Pose T = forward_kinematics(chain, test::random_configuration(chain, rng), ws);
    ASSERT_GT(evaluator.evaluate(T), 0U);
    std::vector<double> m;
    for (std::size_t k = 0; k < evaluator.valid_configurations(); ++k) {
      forward_kinematics(chain, evaluator.valid_solution(k), ws);
      jacobian(chain, ws, J);
      m.push_back(Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().prod());
    }
    const std::size_t best = evaluator.best_index();
    ASSERT_LT(best, m.size());
    const double top = *std::max_element(m.begin(), m.end());
    EXPECT_GE(m[best], top * (1.0 - 1e-8));
    for (std::size_t k = 0; k < best; ++k) {
      EXPECT_LT(m[k], m[best] * (1.0 - 1e-10)) << "solution " << k << " ties the best, " << best;
    }
    for (std::size_t k = best + 1; k < m.size(); ++k) {
      ties += std::abs(m[k] - m[best]) <= 1e-10 * m[best] ? 1 : 0;
    }
  }
  EXPECT_GT(ties, 100);  // the twins are there, and later ones lose
}

TEST(ReachabilityBuilder, OutputIsIdenticalForOneAndTwoThreads) {
  const Positioner p;
  PlanOptions plan_options = positioner_plan();
  plan_options.sampling.rotations = 2;
  BuildOptions one;
  one.threads = 1;
  one.store_all_solutions = true;
  BuildOptions two = one;
  two.threads = 2;
  expect_identical(build(p, plan_options, one), build(p, plan_options, two));
}

/// Rejects configurations with the elbow bent one way: half of the solutions.
class ElbowDown : public StateValidator {
 public:
  [[nodiscard]] std::unique_ptr<ValidityWorkspace> make_workspace() const override {
    return std::make_unique<ValidityWorkspace>();
  }
  [[nodiscard]] bool is_valid(const Eigen::Ref<const JointVector>& q,
                              ValidityWorkspace& /*ws*/) const override {
    return q[2] <= 0.0;
  }
};

TEST(ReachabilityBuilder, ValidatorFiltersSolutions) {
  const Positioner p;
  const ElbowDown validator;
  BuildOptions options;
  options.validator = &validator;
  const ReachabilityMap filtered = build(p, positioner_plan(), options);
  const ReachabilityMap all = build(p, positioner_plan(), {});
  const BuildPlan plan = make_build_plan(positioner_plan(), p.chain.reach_radius(), 3);
  // Count directly with the solver and the rule.
  IkResult result;
  auto ws = p.ik.make_workspace();
  std::size_t expected_poses = 0;
  for (const Vector3& c : plan.centres) {
    for (std::size_t k = 0; k < plan.offsets.rotation.size(); ++k) {
      p.ik.solve(sample_pose(plan.offsets, k, c, plan.sphere_radius_m), *ws, result);
      std::size_t valid = 0;
      for (std::size_t s = 0; s < result.count; ++s) {
        valid += result.solution(s)[2] <= 0.0 ? 1U : 0U;
      }
      expected_poses += valid > 0 ? 1U : 0U;
    }
  }
  EXPECT_EQ(filtered.poses.size(), expected_poses);
  std::size_t fewer = 0;
  for (const MapPose& pose : filtered.poses) {
    fewer += pose.solution_count;
  }
  std::size_t more = 0;
  for (const MapPose& pose : all.poses) {
    more += pose.solution_count;
  }
  EXPECT_LT(fewer, more);
  for (Eigen::Index i = 0; i < filtered.joint_solutions.cols(); ++i) {
    EXPECT_LE(filtered.joint_solutions(2, i), 0.0);
  }
}

TEST(ReachabilityBuilder, ExcludedVoxelsAreNotSampled) {
  const Positioner p;
  PlanOptions plan_options = positioner_plan();
  plan_options.exclude_voxel = [](const Vector3& c) { return c.z() < 0.0; };
  const BuildPlan plan = make_build_plan(plan_options, p.chain.reach_radius(), 3);
  const BuildPlan full = make_build_plan(positioner_plan(), p.chain.reach_radius(), 3);
  EXPECT_EQ(plan.centres.size() + plan.excluded, full.centres.size());
  EXPECT_GT(plan.excluded, 0U);
  const ReachabilityMap map = build(p, plan_options, {});
  for (const MapSphere& s : map.spheres) {
    EXPECT_GE(s.centre.z(), 0.0);
  }
}

/// Forwards to a solver and raises `cancel` once `after` poses have been solved, so that a build
/// is interrupted midway however fast it runs.
class CancellingIk : public IkSolver {
 public:
  CancellingIk(const IkSolver& inner, std::atomic<bool>& cancel, std::size_t after)
      : inner_(&inner), cancel_(&cancel), after_(after) {}
  [[nodiscard]] std::string_view name() const noexcept override { return inner_->name(); }
  [[nodiscard]] std::size_t dof() const noexcept override { return inner_->dof(); }
  [[nodiscard]] bool exhaustive() const noexcept override { return inner_->exhaustive(); }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return inner_->make_workspace();
  }
  void solve(const Pose& T, IkWorkspace& ws, IkResult& result) const override {
    if (calls_->fetch_add(1) + 1 >= after_) {
      *cancel_ = true;
    }
    inner_->solve(T, ws, result);
  }

 private:
  const IkSolver* inner_;
  std::atomic<bool>* cancel_;
  std::size_t after_;
  std::unique_ptr<std::atomic<std::size_t>> calls_ = std::make_unique<std::atomic<std::size_t>>(0);
};

TEST(ReachabilityBuilder, InterruptedRunResumesToTheSameMap) {
  const Positioner p;
  PlanOptions plan_options = positioner_plan();
  plan_options.chunk_voxels = 8;
  const BuildPlan plan = make_build_plan(plan_options, p.chain.reach_radius(), 3);
  ASSERT_GT(plan.chunk_count(), 20U);
  BuildOptions uninterrupted_options;
  uninterrupted_options.store_all_solutions = true;
  const ReachabilityMap uninterrupted = build(p, plan_options, uninterrupted_options);

  // Cancel after a few chunks, keeping checkpoints as a CLI would.
  std::atomic<bool> cancel{false};
  BuildState state = make_build_state(plan);
  BuildOptions options;
  options.threads = 2;
  options.store_all_solutions = true;
  options.cancel = &cancel;
  // Stop after about a third of the poses that need IK.
  const CancellingIk cancelling(p.ik, cancel,
                                plan.centres.size() * plan.offsets.rotation.size() / 6);
  const std::filesystem::path checkpoint =
      std::filesystem::path(::testing::TempDir()) / "resume_test.checkpoint.h5";
  options.checkpoint_interval_s = 0.0;
  options.on_checkpoint = [&](std::span<const std::size_t> done) {
    io::save_checkpoint(checkpoint, plan, state, done, "test", 3);
  };
  ASSERT_EQ(run_build(p.chain, cancelling, plan, state, options), BuildStatus::Cancelled);
  const std::size_t done = state.done_count();
  EXPECT_GE(done, 1U);
  EXPECT_LT(done, plan.chunk_count());
  // The final checkpoint after stopping, then a fresh process state read back from it.
  std::vector<std::size_t> done_chunks;
  for (std::size_t c = 0; c < state.done.size(); ++c) {
    if (state.done[c] != 0) {
      done_chunks.push_back(c);
    }
  }
  io::save_checkpoint(checkpoint, plan, state, done_chunks, "test", 3);
  BuildState resumed = make_build_state(plan);
  io::load_checkpoint(checkpoint, plan, resumed, "test", 3);
  EXPECT_EQ(resumed.done_count(), done);
  EXPECT_THAT(
      [&] {
        BuildState other = make_build_state(plan);
        io::load_checkpoint(checkpoint, plan, other, "other settings", 3);
      },
      ThrowsMessage<Error>(HasSubstr("checkpoint was made with other settings")));

  BuildOptions finish;
  finish.store_all_solutions = true;
  finish.threads = 1;
  std::size_t calls = 0;
  finish.on_progress = [&](const BuildProgress& progress) {
    EXPECT_GE(progress.chunks_done, done);
    ++calls;
  };
  ASSERT_EQ(run_build(p.chain, p.ik, plan, resumed, finish), BuildStatus::Complete);
  EXPECT_GE(calls, 1U);
  expect_identical(assemble_map(plan, resumed, 3, {}), uninterrupted);
  std::filesystem::remove(checkpoint);
}

TEST(ReachabilityBuilder, BadInputIsNamed) {
  const Positioner p;
  PlanOptions o = positioner_plan();
  o.resolution_m = 0.0;
  EXPECT_THAT([&] { (void)make_build_plan(o, 0.8, 3); },
              ThrowsMessage<Error>(HasSubstr("voxel resolution must be > 0, got 0")));
  o.resolution_m = -0.05;
  EXPECT_THAT([&] { (void)make_build_plan(o, 0.8, 3); },
              ThrowsMessage<Error>(HasSubstr("voxel resolution must be > 0, got -0.05")));
  o.resolution_m = 1e-5;
  EXPECT_THAT([&] { (void)make_build_plan(o, 0.8, 3); },
              ThrowsMessage<Error>(HasSubstr("estimated to need")));
  o = positioner_plan();
  o.max_memory_bytes = 1000;
  EXPECT_THAT([&] { (void)make_build_plan(o, 0.8, 3); },
              ThrowsMessage<Error>(HasSubstr("use a coarser resolution or a smaller radius")));
  const BuildPlan plan = make_build_plan(positioner_plan(), 0.8, 3);
  BuildState state = make_build_state(plan);
  EXPECT_THAT([&] { (void)assemble_map(plan, state, 3, {}); },
              ThrowsMessage<Error>(HasSubstr("build is incomplete: 0 of")));
  state.chunks.pop_back();
  EXPECT_THAT([&] { (void)run_build(p.chain, p.ik, plan, state, {}); },
              ThrowsMessage<Error>(HasSubstr("chunks but the plan has")));
}

/// A solver that fails: the build stops and reports the error.
class ThrowingIk : public IkSolver {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "throwing"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 3; }
  [[nodiscard]] bool exhaustive() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return std::make_unique<IkWorkspace>();
  }
  void solve(const Pose& /*T*/, IkWorkspace& /*ws*/, IkResult& /*result*/) const override {
    throw Error("solver broke");
  }
};

TEST(ReachabilityBuilder, WorkerErrorsReachTheCaller) {
  const Positioner p;
  const ThrowingIk ik;
  const BuildPlan plan = make_build_plan(positioner_plan(), p.chain.reach_radius(), 3);
  BuildState state = make_build_state(plan);
  BuildOptions options;
  options.threads = 2;
  EXPECT_THAT([&] { (void)run_build(p.chain, ik, plan, state, options); },
              ThrowsMessage<Error>(HasSubstr("solver broke")));
}

/// The positioner's IK, recording every target it is asked for.
class RecordingIk : public IkSolver {
 public:
  RecordingIk(const test::PositionerIk& ik, std::vector<Vector3>& targets)
      : ik_(&ik), targets_(&targets) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "recording"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 3; }
  [[nodiscard]] bool exhaustive() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return ik_->make_workspace();
  }
  void solve(const Pose& T, IkWorkspace& ws, IkResult& result) const override {
    targets_->push_back(T.translation());
    ik_->solve(T, ws, result);
  }

 private:
  const test::PositionerIk* ik_;
  std::vector<Vector3>* targets_;
};

TEST(ReachabilityBuilder, TimeSampleIsSpreadOverThePosesToDo) {
  const Positioner p;
  const BuildPlan plan = make_build_plan(positioner_plan(), p.chain.reach_radius(), 3);
  BuildState state = make_build_state(plan);
  const std::uint64_t total = plan.centres.size() * plan.offsets.rotation.size();
  std::vector<Vector3> targets;
  const RecordingIk ik(p.ik, targets);

  const BuildTimeSample sample = time_build_sample(p.chain, ik, plan, state, {}, 40);
  EXPECT_EQ(sample.poses, 40U);
  EXPECT_EQ(sample.poses_to_do, total);
  EXPECT_GE(sample.seconds, 0.0);
  // Corner voxels beyond the reach are skipped as the build skips them; the rest is solved,
  // from the first part of the plan to the last.
  ASSERT_GT(targets.size(), 10U);
  EXPECT_LE(targets.size(), 40U);
  const auto voxel_of = [&](const Vector3& target) {
    std::size_t nearest = 0;
    for (std::size_t v = 0; v < plan.centres.size(); ++v) {
      if ((plan.centres[v] - target).norm() < (plan.centres[nearest] - target).norm()) {
        nearest = v;
      }
    }
    return nearest;
  };
  EXPECT_LT(voxel_of(targets.front()), plan.centres.size() / 4);
  EXPECT_GT(voxel_of(targets.back()), 3 * plan.centres.size() / 4);
  // The same poses every time.
  std::vector<Vector3> again;
  const RecordingIk ik_again(p.ik, again);
  static_cast<void>(time_build_sample(p.chain, ik_again, plan, state, {}, 40));
  EXPECT_EQ(again, targets);

  // Chunks already done are not sampled; a sample larger than the work takes all of it.
  for (std::size_t c = 0; c < plan.chunk_count() / 2; ++c) {
    state.done[c] = 1;
  }
  const std::uint64_t to_do = (plan.centres.size() - plan.chunk_end(plan.chunk_count() / 2 - 1)) *
                              plan.offsets.rotation.size();
  const BuildTimeSample rest = time_build_sample(p.chain, p.ik, plan, state, {}, 1U << 30U);
  EXPECT_EQ(rest.poses_to_do, to_do);
  EXPECT_EQ(rest.poses, to_do);
  EXPECT_EQ(time_build_sample(p.chain, p.ik, plan, state, {}, 0).poses, 0U);
}

std::size_t bytes_of(const BuildState& state) {
  std::size_t bytes = state.chunks.capacity() * sizeof(ChunkResult) + state.done.capacity();
  for (const ChunkResult& c : state.chunks) {
    bytes += c.reachable.capacity() * sizeof(std::uint32_t) +
             c.poses.capacity() * sizeof(ReachablePose) +
             (c.joints.capacity() + c.all_joints.capacity()) * sizeof(double);
  }
  return bytes;
}

TEST(ReachabilityBuilder, MemoryEstimateBoundsTheBuildAndItsMap) {
  const Positioner p;
  // The positioner reaches a whole shell: most voxels within its reach hold reachable poses.
  for (const double res : {0.1, 0.2}) {
    SCOPED_TRACE(res);
    PlanOptions o = positioner_plan(res);
    o.sampling = SphereSampling{};
    const BuildPlan plan = make_build_plan(o, p.chain.reach_radius(), 3);
    BuildState state = make_build_state(plan);
    BuildProgress last;
    BuildOptions options;
    options.on_progress = [&](const BuildProgress& progress) { last = progress; };
    ASSERT_EQ(run_build(p.chain, p.ik, plan, state, options), BuildStatus::Complete);
    const ReachabilityMap map = assemble_map(plan, state, 3, {});
    const std::size_t used =
        plan.centres.capacity() * sizeof(Vector3) + bytes_of(state) + test::memory_of(map);
    EXPECT_LE(used, plan.estimated_bytes);
    // ... and is not wildly above it.
    EXPECT_LT(plan.estimated_bytes, 20 * used);
    // Progress counts poses: all of the plan's, each evaluated once.
    const std::uint64_t poses = plan.centres.size() * plan.offsets.rotation.size();
    EXPECT_EQ(last.poses_total, poses);
    EXPECT_EQ(last.poses_done, poses);
    EXPECT_EQ(last.poses_this_run, poses);
  }
}

}  // namespace
}  // namespace reuleaux
