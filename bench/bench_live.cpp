// SPDX-License-Identifier: BSD-3-Clause
// Interactive placement, server side (what `reuleaux view` runs per request while a person
// drags): one base re-validated for 4 tasks (exact IK, limits, self-collision, and the scene for
// the mobile manipulator) on the UR5 and on the bundled mobile manipulator, and the best bases
// searched again for 4 and 20 tasks on the UR5 (inverse map at 0.15 m, as `reuleaux view`
// tests use). Benchmarks of robots that are not found are reported as skipped.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/inverse_reachability.hpp"
#include "reuleaux/core/union_map.hpp"
#include "reuleaux/io/scene_loader.hpp"
#include "reuleaux/io/task_file.hpp"
#include "reuleaux/pipeline/arm.hpp"
#include "reuleaux/pipeline/map_build.hpp"
#include "reuleaux/pipeline/placement.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

namespace {

using namespace reuleaux;
namespace fs = std::filesystem;

Pose down_at(double x, double y, double z) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::Matrix3d(Eigen::AngleAxisd(std::numbers::pi, Vector3::UnitX()));
  T.translation() = Vector3(x, y, z);
  return T;
}

struct Live {
  std::shared_ptr<const pipeline::Arm> arm;
  std::unique_ptr<pipeline::PlacementSetup> setup;
  std::optional<ReachabilityMap> irm;
  std::vector<Pose> tasks;  // 4
  Pose base = Pose::Identity();
  std::string why_not;
};

// The UR5 of the shared robots, with self-collision, and its inverse map; loaded once.
const Live& ur5() {
  static const Live live = [] {
    Live l;
    const fs::path urdf = fs::path(REULEAUX_SHARED_DIR) / "robots/ur5/ur5.urdf";
    if (!fs::exists(urdf)) {
      l.why_not = urdf.string() + " not found";
      return l;
    }
    pipeline::RobotRequest r;
    r.urdf = urdf;
    r.base_link = "base_link";
    r.tip_link = "tool0";
    l.arm = pipeline::make_arm(r, pipeline::ArmOptions{});
    pipeline::MapBuildRequest b;
    b.resolution_m = 0.15;
    l.irm = invert_map(*pipeline::build_reachability_map(*l.arm, b).map);
    l.setup = std::make_unique<pipeline::PlacementSetup>(l.arm, std::vector<Pose>{Pose::Identity()},
                                                         pipeline::PlacementRequest{},
                                                         PlacementMethod::Pca);
    l.tasks = {down_at(0.55, 0.2, 0.3), down_at(0.6, 0.0, 0.3), down_at(0.55, -0.2, 0.3),
               down_at(0.45, 0.0, 0.45)};
    return l;
  }();
  return live;
}

// The bundled mobile manipulator placed by its root on the floor, with the demo's table scene.
const Live& mobile() {
  static const Live live = [] {
    Live l;
    const fs::path dir = fs::path(REULEAUX_DATA_DIR);
    pipeline::RobotRequest r;
    r.urdf = dir / "robots/mobile_manipulator/mobile_manipulator.urdf";
    r.srdf = dir / "robots/mobile_manipulator/mobile_manipulator.srdf";
    r.group = "arm";
    pipeline::ArmOptions o;
    o.collision_model = true;
    l.arm = pipeline::make_arm(r, o);
    pipeline::PlacementRequest request;
    request.placed = pipeline::PlacedFrame::RobotRoot;
    request.scene = io::load_scene(dir / "tasks/table_scene.yaml", &l.arm->robot().model);
    l.tasks = io::load_task_file(dir / "tasks/table.yaml", io::robot_frames(l.arm->robot().model))
                  .T_world_task;
    l.setup = std::make_unique<pipeline::PlacementSetup>(l.arm, l.tasks, request,
                                                         PlacementMethod::Vertical);
    l.base = upright_pose(0.85, 0.0, 0.0, 0.0);
    return l;
  }();
  return live;
}

// One drag step: the base moved by a millimetre, every task re-validated exactly.
void evaluate(benchmark::State& state, const Live& l) {
  if (!l.setup) {
    state.SkipWithError(("skipped: " + l.why_not).c_str());
    return;
  }
  const PlacementProblem problem = l.setup->problem_for(l.tasks);
  const auto ws = l.setup->make_workspace();
  std::size_t reached = 0;
  std::size_t solutions = 0;
  double dx = 0.0;
  for (auto _ : state) {
    Pose T = l.base;
    T.translation().x() += dx;
    dx = dx > 0.01 ? 0.0 : dx + 0.001;
    const BaseEvaluation e = l.setup->evaluate(problem, T, BaseEvaluationOptions{}, *ws);
    reached = e.reached;
    solutions = e.total_solutions;
    benchmark::DoNotOptimize(e);
  }
  state.counters["reached"] = static_cast<double>(reached);
  state.counters["solutions"] = static_cast<double>(solutions);
}

void BM_EvaluateUr5_4Tasks(benchmark::State& state) { evaluate(state, ur5()); }
BENCHMARK(BM_EvaluateUr5_4Tasks)->Unit(benchmark::kMillisecond);

void BM_EvaluateMobileManipulator_4Tasks(benchmark::State& state) { evaluate(state, mobile()); }
BENCHMARK(BM_EvaluateMobileManipulator_4Tasks)->Unit(benchmark::kMillisecond);

// One task drag step: the best bases searched again (PCA, n = 3, validated), with the local
// refinement (range(1) = 1: what the page asks for when a drag ends) or without (0: while the
// drag goes on), and the union map's cells for the page to draw.
void BM_PlaceUr5(benchmark::State& state) {
  const Live& l = ur5();
  if (!l.setup) {
    state.SkipWithError(("skipped: " + l.why_not).c_str());
    return;
  }
  std::vector<Pose> tasks;
  for (std::int64_t i = 0; i < state.range(0); ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / 20.0;
    tasks.push_back(down_at(0.55 + 0.12 * std::cos(a), 0.2 * std::sin(a), 0.3));
  }
  const PlacementProblem problem = l.setup->problem_for(tasks);
  // As the viewer's server does: the inverse map prepared once, the union map's cells returned.
  const UnionMapSource source = l.setup->prepare_union_source(*l.irm);
  PlacementOptions o;
  o.n_bases = 3;
  o.refine = state.range(1) != 0;
  o.union_source = &source;
  o.union_cells = true;
  std::size_t reached = 0;
  std::size_t evaluated = 0;
  double dy = 0.0;
  for (auto _ : state) {
    PlacementProblem moved = problem;
    moved.T_world_tasks.front().translation().y() += dy;
    dy = dy > 0.01 ? 0.0 : dy + 0.001;
    const PlacementResult r = place_base(moved, *l.irm, o);
    reached = r.bases.empty() ? 0 : r.bases.front().reached;
    evaluated = r.bases_evaluated;
    benchmark::DoNotOptimize(r);
  }
  state.counters["reached"] = static_cast<double>(reached);
  state.counters["tasks"] = static_cast<double>(tasks.size());
  state.counters["evaluated"] = static_cast<double>(evaluated);
}
BENCHMARK(BM_PlaceUr5)
    ->ArgsProduct({{4, 20}, {0, 1}})
    ->ArgNames({"tasks", "refine"})
    ->Unit(benchmark::kMillisecond);

// The union map alone, as the search builds it (the kept voxels with their candidates) and with
// the page's list of every occupied voxel from the same pass, from the prepared inverse map.
void BM_UnionMap(benchmark::State& state) {
  const Live& l = ur5();
  if (!l.setup) {
    state.SkipWithError(("skipped: " + l.why_not).c_str());
    return;
  }
  std::vector<Pose> tasks;
  for (std::int64_t i = 0; i < state.range(0); ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / 20.0;
    tasks.push_back(down_at(0.55 + 0.12 * std::cos(a), 0.2 * std::sin(a), 0.3));
  }
  UnionMapOptions umo;
  umo.list_cells = true;
  const UnionMapSource source = prepare_union_source(*l.irm, umo.T_armbase_base);
  std::size_t cells = 0;
  std::size_t kept = 0;
  for (auto _ : state) {
    const UnionMap m = build_union_map(tasks, source, umo);
    cells = m.cells.size();
    kept = 0;
    for (const UnionVoxel& v : m.voxels) {
      kept += v.candidates.size();
    }
    benchmark::DoNotOptimize(m);
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["kept_candidates"] = static_cast<double>(kept);
  state.counters["irm_poses"] = static_cast<double>(l.irm->poses.size());
}
BENCHMARK(BM_UnionMap)->Arg(4)->Arg(20)->ArgName("tasks")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
