// SPDX-License-Identifier: BSD-3-Clause
// Closed-form IK throughput: solves per second on one thread, on reachable poses made by
// forward kinematics of random configurations within the limits.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_opw.hpp"
#include "reuleaux/robot/ik_ur.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <memory>
#include <numbers>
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
  /// Narrow every joint to [-pi, pi] (as UR's "limited" description does), so that only the
  /// closed-form solutions are listed, not their 2 pi equivalents.
  bool limit_to_pi = false;
  /// List each solution once with the number of its 2 pi equivalents (what map building uses)
  /// instead of writing every equivalent out.
  bool count_equivalents = false;
};

RobotModel with_limits_pi(const RobotModel& model) {
  std::vector<Joint> joints = model.joints();
  for (Joint& j : joints) {
    if (j.type == JointType::Revolute) {
      j.limits.lower = std::max(j.limits.lower, -std::numbers::pi);
      j.limits.upper = std::min(j.limits.upper, std::numbers::pi);
    }
  }
  return RobotModel(model.name(), model.links(), std::move(joints), model.source());
}

void bench_solve(benchmark::State& state, const Case& c) {
  if (!std::filesystem::exists(c.urdf)) {
    state.SkipWithError(("missing " + c.urdf.string()).c_str());
    return;
  }
  const io::UrdfLoadResult loaded = io::load_urdf(c.urdf);
  const RobotModel model = c.limit_to_pi ? with_limits_pi(loaded.model) : loaded.model;
  const KinematicChain chain(model, {c.base, c.tip, Pose::Identity(), {}});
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
  result.expand_equivalents = !c.count_equivalents;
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
BENCHMARK_CAPTURE(bench_solve, ur5_counted,
                  Case{kShared / "ur5/ur5.urdf", "base_link", "tool0", false, false, true});
BENCHMARK_CAPTURE(bench_solve, ur5_limits_pi,
                  Case{kShared / "ur5/ur5.urdf", "base_link", "tool0", false, true});
BENCHMARK_CAPTURE(bench_solve, ur5_like,
                  Case{kData / "ur5_like/ur5_like.urdf", "base_link", "tool0", false});
BENCHMARK_CAPTURE(bench_solve, motoman_mh5,
                  Case{kShared / "motoman_mh5/motoman_mh5.urdf", "base_link", "link_t", true});
BENCHMARK_CAPTURE(bench_solve, kuka_kr6r900_2,
                  Case{kShared / "kuka_kr6r900_2/kuka_kr6r900_2.urdf", "base_link", "tool0", true});

BENCHMARK_CAPTURE(bench_solve, ur5_like_limits_pi,
                  Case{kData / "ur5_like/ur5_like.urdf", "base_link", "tool0", false, true});

// The closed forms alone (model frame, no limits, no 2 pi expansion, no checks).
void bench_closed_form(benchmark::State& state, const Case& c) {
  if (!std::filesystem::exists(c.urdf)) {
    state.SkipWithError(("missing " + c.urdf.string()).c_str());
    return;
  }
  const io::UrdfLoadResult loaded = io::load_urdf(c.urdf);
  const KinematicChain chain(loaded.model, {c.base, c.tip, Pose::Identity(), {}});
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<Pose> targets;
  const auto ur = extract_ur_model(chain);
  const auto opw = extract_opw_model(chain);
  for (int k = 0; k < 4096; ++k) {
    std::array<double, 6> q{};
    for (double& v : q) {
      v = angle(rng);
    }
    targets.push_back(c.opw ? opw_forward(opw.model.parameters, q)
                            : ur_forward(ur.model.parameters, q));
  }
  AnalyticSolutions out;
  std::size_t k = 0;
  for (auto _ : state) {
    if (c.opw) {
      opw_inverse(opw.model.parameters, targets[k], out);
    } else {
      ur_inverse(ur.model.parameters, targets[k], out);
    }
    benchmark::DoNotOptimize(out);
    k = (k + 1) % targets.size();
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(bench_closed_form, ur5,
                  Case{kShared / "ur5/ur5.urdf", "base_link", "tool0", false});
BENCHMARK_CAPTURE(bench_closed_form, motoman_mh5,
                  Case{kShared / "motoman_mh5/motoman_mh5.urdf", "base_link", "link_t", true});

}  // namespace

BENCHMARK_MAIN();
