// SPDX-License-Identifier: BSD-3-Clause
// Base placement speed: the union map alone (10 M candidates), and whole placements with exact
// validation of the returned bases for 2, 4 and 100 tasks with a UR5 inverse map at 0.08 m.
// The placements need an IK solver for the UR5; without one they are reported as skipped.

#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/union_map.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <tuple>

namespace {

using namespace reuleaux;

Pose random_pose(std::mt19937_64& rng, const Vector3& centre, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  std::normal_distribution<double> n(0.0, 1.0);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  T.translation() = centre + Vector3(u(rng), u(rng), u(rng));
  return T;
}

// An inverse map from forward kinematics of random configurations (what the map builder's
// output looks like: reachable tool poses, inverted, binned by position).
ReachabilityMap sampled_irm(const KinematicChain& chain, std::size_t samples, double res) {
  std::mt19937_64 rng(1);
  KinematicsWorkspace ws(chain);
  std::map<std::tuple<long, long, long>, std::vector<MapPose>> cells;
  JointVector q(static_cast<Eigen::Index>(chain.dof()));
  for (std::size_t s = 0; s < samples; ++s) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(chain.lower_limits()[i],
                                                    chain.upper_limits()[i])(rng);
    }
    const Pose T = forward_kinematics(chain, q, ws).inverse();
    MapPose p;
    p.position = T.translation();
    p.orientation = Eigen::Quaterniond(T.linear());
    p.solution_count = 1;
    cells[{std::lround(std::floor(p.position.x() / res)),
           std::lround(std::floor(p.position.y() / res)),
           std::lround(std::floor(p.position.z() / res))}]
        .push_back(p);
  }
  ReachabilityMap m;
  m.kind = MapKind::InverseReachability;
  m.resolution_m = res;
  for (auto& [key, poses] : cells) {
    MapSphere sphere;
    sphere.first_pose = m.poses.size();
    sphere.pose_count = static_cast<std::uint32_t>(poses.size());
    for (MapPose& p : poses) {
      p.sphere = static_cast<std::uint32_t>(m.spheres.size());
      m.poses.push_back(p);
    }
    m.spheres.push_back(sphere);
  }
  return m;
}

void BM_UnionMap(benchmark::State& state) {
  std::mt19937_64 rng(2);
  ReachabilityMap irm;
  irm.kind = MapKind::InverseReachability;
  irm.resolution_m = 0.08;
  for (int i = 0; i < 100000; ++i) {
    const Pose T = random_pose(rng, Vector3::Zero(), 0.6);
    MapPose p;
    p.position = T.translation();
    p.orientation = Eigen::Quaterniond(T.linear());
    irm.poses.push_back(p);
  }
  std::vector<Pose> tasks;
  for (std::int64_t t = 0; t < state.range(0); ++t) {
    tasks.push_back(random_pose(rng, Vector3(3.0, -2.0, 0.8), 0.4));
  }
  UnionMapOptions opt;
  for (auto _ : state) {
    benchmark::DoNotOptimize(build_union_map(tasks, irm, opt));
  }
  state.counters["candidates"] = static_cast<double>(tasks.size() * irm.poses.size());
}
BENCHMARK(BM_UnionMap)->Arg(100)->Unit(benchmark::kMillisecond);

struct Ur5 {
  std::optional<io::UrdfLoadResult> loaded;
  std::optional<KinematicChain> chain;
  std::unique_ptr<IkSolver> ik;
  ReachabilityMap irm;
  std::string why_not;
};

// Loaded once per benchmark run, on first use; read-only afterwards.
const Ur5& ur5() {
  static const Ur5 robot = [] {
    Ur5 r;
    const std::filesystem::path urdf =
        std::filesystem::path(REULEAUX_SHARED_DIR) / "robots/ur5/ur5.urdf";
    if (!std::filesystem::exists(urdf)) {
      r.why_not = urdf.string() + " not found";
      return r;
    }
    r.loaded = io::load_urdf(urdf);
    r.chain.emplace(r.loaded->model, ChainOptions{"base_link", "tool0", Pose::Identity(), {}});
    try {
      r.ik = make_ik_solver(*r.chain, "auto");
    } catch (const Error& e) {
      r.why_not = e.what();
      return r;
    }
    r.irm = sampled_irm(*r.chain, 150000, 0.08);
    return r;
  }();
  return robot;
}

void BM_PlaceUr5(benchmark::State& state) {
  const Ur5& r = ur5();
  if (!r.ik) {
    state.SkipWithError(("skipped: " + r.why_not).c_str());
    return;
  }
  std::mt19937_64 rng(3);
  PlacementProblem problem;
  problem.chain = &*r.chain;
  problem.ik = r.ik.get();
  for (std::int64_t t = 0; t < state.range(0); ++t) {
    problem.T_world_tasks.push_back(random_pose(rng, Vector3(0.6, 0.2, 0.4), 0.25));
  }
  PlacementOptions opt;
  opt.method = PlacementMethod::Pca;
  std::size_t reached = 0;
  for (auto _ : state) {
    const PlacementResult res = place_base(problem, r.irm, opt);
    reached = res.bases.empty() ? 0 : res.bases.front().reached;
    benchmark::DoNotOptimize(res);
  }
  state.counters["reached"] = static_cast<double>(reached);
  state.counters["irm_poses"] = static_cast<double>(r.irm.poses.size());
}
BENCHMARK(BM_PlaceUr5)->Arg(2)->Arg(4)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
