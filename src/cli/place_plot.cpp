// SPDX-License-Identifier: BSD-3-Clause
#include "place_plot.hpp"

#include "reuleaux/core/union_map.hpp"
#include "reuleaux/plot/placement_plot.hpp"

#include <limits>
#include <map>
#include <utility>

namespace reuleaux::cli {
namespace {

// The union map the placement searched, with every occupied voxel, seen from above. Its options
// follow place_base's (src/analysis/base_placement.cpp), which does not return the map itself.
std::vector<plot::DensityCell> union_map_density(const PlacementProblem& problem,
                                                 const ReachabilityMap& irm,
                                                 const PlacementOptions& opt, double& cell_m) {
  UnionMapOptions umo;
  umo.resolution_m = opt.resolution_m;
  umo.keep_voxels = std::numeric_limits<std::size_t>::max();
  umo.T_armbase_base = problem.T_base_chainbase.inverse();
  umo.region = opt.region;
  umo.threads = opt.threads;
  if (opt.method == PlacementMethod::Vertical) {
    umo.floor.enabled = true;
    umo.floor.z_m = opt.floor_z_m;
    umo.floor.tolerance_m = opt.floor_tolerance_m;
    umo.floor.tilt_tolerance_rad = opt.tilt_tolerance_rad;
  }
  const UnionMap um = build_union_map(problem.T_world_tasks, irm, umo);
  cell_m = um.resolution_m;
  std::map<std::pair<int, int>, double> columns;
  for (const UnionVoxel& v : um.voxels) {
    columns[{v.index.x(), v.index.y()}] += static_cast<double>(v.candidate_count);
  }
  std::vector<plot::DensityCell> cells;
  cells.reserve(columns.size());
  for (const auto& [xy, count] : columns) {
    const Vector3 c = um.centre({xy.first, xy.second, 0});
    cells.push_back({c.x(), c.y(), count});
  }
  return cells;
}

}  // namespace

void check_placement_plot_path(const std::filesystem::path& path) {
  if (!path.empty()) {
    (void)plot::picture_format(path);
  }
}

void write_placement_plot(const std::filesystem::path& path, const PlacementProblem& problem,
                          const ReachabilityMap& irm, const PlacementOptions& options,
                          const PlacementResult& result, const std::string& title) {
  plot::PlacementPlotData data;
  data.T_world_tasks = problem.T_world_tasks;
  data.title = title;
  if (options.method != PlacementMethod::User) {
    data.density = union_map_density(problem, irm, options, data.cell_m);
  }
  for (const BaseEvaluation& b : result.bases) {
    const Pose& T = b.T_world_base;
    data.bases.push_back({T.translation().x(), T.translation().y(), yaw_of(T.linear()), b.reached});
  }
  plot::plot_placement(data, plot::PictureSize{}, path);
}

}  // namespace reuleaux::cli
