// SPDX-License-Identifier: BSD-3-Clause
// Closed-form IK throughput: solves per second on one thread, on reachable poses made by
// forward kinematics of random configurations within the limits.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_opw.hpp"
#include "reuleaux/robot/ik_ur.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace reuleaux;

struct Case {
  std::filesystem::path urdf;
  std::string base;
  std::string tip;
  bool opw = false;
};

void bench_solve(benchmark::State& state, const Case& c) {
  if (!std::filesystem::exists(c.urdf)) {
    state.SkipWithError(("missing " + c.urdf.string()).c_str());
    return;
  }
  const io::UrdfLoadResult loaded = io::load_urdf(c.urdf);
  const KinematicChain chain(loaded.model, {c.base, c.tip, Pose::Identity(), {}});
  const std::unique_ptr<IkSolver> solver = c.opw ? make_opw_solver(chain) : make_ur_solver(chain);
  // Precomputed targets, so that the loop times the solver only.
  std::mt19937_64 rng(42);
  KinematicsWorkspace kin(chain);
  std::vector<Pose> targets;
  for (int k = 0; k < 4096; ++k) {
    JointVector q(6);
    for (Eigen::Index i = 0; i < 6; ++i) {
      std::uniform_real_distribution<double> d(chain.lower_limits()[i], chain.upper_limits()[i]);
      q[i] = d(rng);
    }
    targets.push_back(forward_kinematics(chain, q, kin));
  }
  const std::unique_ptr<IkWorkspace> ws = solver->make_workspace();
  IkResult result;
  std::size_t k = 0;
  std::size_t solutions = 0;
  for (auto _ : state) {
    solver->solve(targets[k], *ws, result);
    solutions += result.count;
    benchmark::DoNotOptimize(result.solutions.data());
    k = (k + 1) % targets.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_solve"] =
      static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

const std::filesystem::path kShared = std::filesystem::path(REULEAUX_SHARED_DIR) / "robots";
const std::filesystem::path kData = std::filesystem::path(REULEAUX_DATA_DIR) / "robots";

BENCHMARK_CAPTURE(bench_solve, ur5, Case{kShared / "ur5/ur5.urdf", "base_link", "tool0", false});
BENCHMARK_CAPTURE(bench_solve, ur5_like,
                  Case{kData / "ur5_like/ur5_like.urdf", "base_link", "tool0", false});
BENCHMARK_CAPTURE(bench_solve, motoman_mh5,
                  Case{kShared / "motoman_mh5/motoman_mh5.urdf", "base_link", "link_t", true});
BENCHMARK_CAPTURE(bench_solve, kuka_kr6r900_2,
                  Case{kShared / "kuka_kr6r900_2/kuka_kr6r900_2.urdf", "base_link", "tool0", true});

}  // namespace

BENCHMARK_MAIN();
