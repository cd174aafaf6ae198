// SPDX-License-Identifier: BSD-3-Clause
// End-to-end reachability-map builds on real robots (../shared/robots), one iteration each:
//   Ur5    UR5, 0.08 m, 1 m cube, 50 poses, joint limits (+ self-collision when available)
//   Panda  Panda (7 DOF, numeric IK), same settings
//   Mh5    Motoman MH5 on the original tool's grid (+-1.5 m, 0.08 m, 50 poses), no collision
// Counters: poses/s, reachable poses, peak resident memory of the process (run one benchmark per
// process, --benchmark_filter=Mh5, for its own peak). A benchmark whose robot or solver is not
// available is reported as skipped with the reason.

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik_factory.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

namespace reuleaux {
namespace {

/// Peak resident set size of this process (MiB), from /proc/self/status (0 when unknown).
double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return std::stod(line.substr(6)) / 1024.0;
    }
  }
  return 0.0;
}

struct Case {
  std::string urdf;
  std::string base;
  std::string tip;
  std::string ik;
  double radius;
  bool reuleaux_lattice;
};

void build_map_benchmark(benchmark::State& state, const Case& c) {
  const std::filesystem::path urdf = std::filesystem::path(REULEAUX_SHARED_DIR) / "robots" / c.urdf;
  if (!std::filesystem::exists(urdf)) {
    state.SkipWithError(("robot not found: " + urdf.string()).c_str());
    return;
  }
  std::optional<RobotModel> model;
  std::optional<KinematicChain> chain;
  std::unique_ptr<IkSolver> solver;
  try {
    model.emplace(io::load_urdf(urdf).model);
    chain.emplace(*model, ChainOptions{c.base, c.tip, Pose::Identity(), {}});
    solver = make_ik_solver(*chain, c.ik);
  } catch (const Error& e) {
    state.SkipWithError(e.what());
    return;
  }
  PlanOptions o;
  o.resolution_m = 0.08;
  o.radius_m = c.radius;
  o.reuleaux_lattice = c.reuleaux_lattice;
  // Self-collision: the checker's StateValidator goes into options.validator once it is part
  // of the build; until then these runs check IK and joint limits only.
  BuildOptions options;
  std::size_t poses = 0;
  std::size_t reachable = 0;
  for (auto _ : state) {
    const BuildPlan plan = make_build_plan(o, chain->reach_radius(), chain->dof());
    BuildState build = make_build_state(plan);
    const BuildStatus status = run_build(*chain, *solver, plan, build, options);
    const ReachabilityMap map = assemble_map(plan, build, chain->dof(), {});
    benchmark::DoNotOptimize(status);
    poses = plan.centres.size() * plan.offsets.rotation.size();
    reachable = map.poses.size();
  }
  state.counters["poses"] = static_cast<double>(poses);
  state.counters["reachable"] = static_cast<double>(reachable);
  state.counters["poses_per_s"] =
      benchmark::Counter(static_cast<double>(poses), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

void Ur5(benchmark::State& state) {
  build_map_benchmark(state, {"ur5/ur5.urdf", "base_link", "tool0", "auto", 1.0, false});
}
void Panda(benchmark::State& state) {
  build_map_benchmark(state,
                      {"panda/panda.urdf", "panda_link0", "panda_link8", "numeric", 1.0, false});
}
void Mh5(benchmark::State& state) {
  build_map_benchmark(state,
                      {"motoman_mh5/motoman_mh5.urdf", "base_link", "link_t", "auto", 1.5, true});
}

BENCHMARK(Ur5)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(Panda)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(Mh5)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace reuleaux

BENCHMARK_MAIN();
