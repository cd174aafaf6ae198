// SPDX-License-Identifier: BSD-3-Clause
// Self-collision checks per second on real robots (UR5, Panda, Fetch arm), random
// configurations within the joint limits: the exact fast path (bounding spheres, oriented boxes
// and convex pieces rule pairs out, rigid pairs skipped, meshes decide), the conservative one
// (convex pieces decide), and the plain check (FCL on the exact meshes for every enabled pair).
// Also the robot-body voxel filter on a 50k-voxel grid around the Fetch.

#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/srdf_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/allowed_collision_matrix.hpp"
#include "reuleaux/robot/body_filter.hpp"
#include "reuleaux/robot/collision_model.hpp"
#include "reuleaux/robot/self_collision.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>

namespace {

using namespace reuleaux;  // NOLINT(google-build-using-namespace): a benchmark file

struct RobotCase {
  const char* folder;
  const char* base;
  const char* tip;
};

constexpr RobotCase kUr5{"ur5", "base_link", "tool0"};
constexpr RobotCase kPanda{"panda", "panda_link0", "panda_link8"};
constexpr RobotCase kFetch{"fetch", "torso_lift_link", "gripper_link"};

/// The robot, its collision model and SRDF-based matrix, loaded once per benchmark run.
struct Loaded {
  RobotModel model;
  KinematicChain chain;
  CollisionModel collision;
  AllowedCollisionMatrix acm;
};

std::optional<Loaded> load(const RobotCase& rc) {
  const std::filesystem::path dir =
      std::filesystem::path(REULEAUX_SHARED_DIR) / "robots" / rc.folder;
  const std::filesystem::path urdf = dir / (std::string(rc.folder) + ".urdf");
  if (!std::filesystem::exists(urdf)) {
    return std::nullopt;
  }
  RobotModel model = io::load_urdf(urdf).model;
  KinematicChain chain(model, {rc.base, rc.tip, Pose::Identity(), {}});
  CollisionModel collision(model, io::load_collision_meshes(model));
  AllowedCollisionMatrix acm = adjacent_links_matrix(model);
  apply_srdf(acm, io::load_srdf(dir / (std::string(rc.folder) + ".srdf"), model), model);
  return Loaded{std::move(model), std::move(chain), std::move(collision), std::move(acm)};
}

std::vector<JointVector> configurations(const KinematicChain& chain, std::size_t count) {
  std::mt19937_64 rng(42);
  std::vector<JointVector> out;
  for (std::size_t k = 0; k < count; ++k) {
    JointVector q(static_cast<Eigen::Index>(chain.dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(chain.lower_limits()[i],
                                                    chain.upper_limits()[i])(rng);
    }
    out.push_back(q);
  }
  return out;
}

/// Which of the random configurations a benchmark checks, by the exact answer.
enum class Subset { All, Free, Colliding };

void run(benchmark::State& state, const RobotCase& rc, const SelfCollisionOptions& options,
         Subset subset = Subset::All) {
  const std::optional<Loaded> robot = load(rc);
  if (!robot) {
    state.SkipWithError("../shared/robots not found");
    return;
  }
  const SelfCollisionChecker checker(robot->collision, robot->chain, robot->acm, options);
  const std::unique_ptr<ValidityWorkspace> ws = checker.make_workspace();
  std::vector<JointVector> qs = configurations(robot->chain, 4096);
  if (subset != Subset::All) {
    const SelfCollisionChecker exact(robot->collision, robot->chain, robot->acm, {});
    const std::unique_ptr<ValidityWorkspace> exact_ws = exact.make_workspace();
    std::erase_if(qs, [&](const JointVector& q) {
      return exact.in_collision(q, *exact_ws) != (subset == Subset::Colliding);
    });
  }
  std::size_t k = 0;
  std::size_t colliding = 0;
  for (auto _ : state) {
    const bool c = checker.in_collision(qs[k % qs.size()], *ws);
    colliding += c ? 1U : 0U;
    benchmark::DoNotOptimize(c);
    ++k;
  }
  state.counters["checks/s"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
  state.counters["colliding%"] = 100.0 * static_cast<double>(colliding) / static_cast<double>(k);
  state.counters["pairs"] = static_cast<double>(checker.tested_pairs().size());
}

constexpr SelfCollisionOptions kPieces{.mesh_test = MeshTest::ConvexPieces};
constexpr SelfCollisionOptions kExact{.mesh_test = MeshTest::Exact};
constexpr SelfCollisionOptions kBaseline{
    .mesh_test = MeshTest::Exact, .use_bounding_volumes = false, .skip_rigid_pairs = false};

void BM_SelfCollision_UR5_Pieces(benchmark::State& s) { run(s, kUr5, kPieces); }
void BM_SelfCollision_UR5_Exact(benchmark::State& s) { run(s, kUr5, kExact); }
void BM_SelfCollision_UR5_Baseline(benchmark::State& s) { run(s, kUr5, kBaseline); }
void BM_SelfCollision_UR5_Exact_Free(benchmark::State& s) { run(s, kUr5, kExact, Subset::Free); }
void BM_SelfCollision_UR5_Exact_Colliding(benchmark::State& s) {
  run(s, kUr5, kExact, Subset::Colliding);
}
void BM_SelfCollision_Panda_Pieces(benchmark::State& s) { run(s, kPanda, kPieces); }
void BM_SelfCollision_Panda_Exact(benchmark::State& s) { run(s, kPanda, kExact); }
void BM_SelfCollision_Panda_Baseline(benchmark::State& s) { run(s, kPanda, kBaseline); }
void BM_SelfCollision_Fetch_Pieces(benchmark::State& s) { run(s, kFetch, kPieces); }
void BM_SelfCollision_Fetch_Exact(benchmark::State& s) { run(s, kFetch, kExact); }
void BM_SelfCollision_Fetch_Baseline(benchmark::State& s) { run(s, kFetch, kBaseline); }

BENCHMARK(BM_SelfCollision_UR5_Pieces);
BENCHMARK(BM_SelfCollision_UR5_Exact);
BENCHMARK(BM_SelfCollision_UR5_Baseline);
BENCHMARK(BM_SelfCollision_UR5_Exact_Free);
BENCHMARK(BM_SelfCollision_UR5_Exact_Colliding);
BENCHMARK(BM_SelfCollision_Panda_Pieces);
BENCHMARK(BM_SelfCollision_Panda_Exact);
BENCHMARK(BM_SelfCollision_Panda_Baseline);
BENCHMARK(BM_SelfCollision_Fetch_Pieces);
BENCHMARK(BM_SelfCollision_Fetch_Exact);
BENCHMARK(BM_SelfCollision_Fetch_Baseline);

/// The robot-body filter over a 50k-voxel grid (37 x 37 x 37, 5 cm) around the Fetch's torso.
void BM_BodyFilter_Fetch_50k(benchmark::State& state) {
  const std::optional<Loaded> robot = load(kFetch);
  if (!robot) {
    state.SkipWithError("../shared/robots not found");
    return;
  }
  const RobotBodyFilter filter(robot->model, robot->collision, robot->chain);
  std::vector<Vector3> points;
  const int n = 37;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        points.emplace_back(-0.9 + 0.05 * i, -0.9 + 0.05 * j, -1.0 + 0.05 * k);
      }
    }
  }
  std::size_t inside = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> in = filter.contains(points);
    inside = 0;
    for (std::uint8_t v : in) {
      inside += v;
    }
    benchmark::DoNotOptimize(inside);
  }
  state.counters["voxels"] = static_cast<double>(points.size());
  state.counters["inside"] = static_cast<double>(inside);
}
BENCHMARK(BM_BodyFilter_Fetch_50k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
