// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/map4d_union.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

namespace reuleaux {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Candidate {
  std::uint32_t task = 0;
  std::uint32_t cell = 0;  // index of the slice cell
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/// The yaw of the placed frame that reaches a task with azimuth `psi_world` from a cell with
/// first-joint mask `mask`: facing `facing` when the joint turns fully, else the yaw putting the
/// joint at the middle of its range for the reached bin nearest to that.
double base_yaw(const ReachabilityMap4d& map, std::uint32_t mask, double psi_world,
                double mount_yaw, double facing) {
  const Map4dSymmetry& s = map.symmetry;
  if (map.grid.joint1_bins <= 1 || s.joint1_full_turn()) {
    return facing;
  }
  const double middle = 0.5 * (s.joint1_lower + s.joint1_upper);
  const double width = kTwoPi / map.grid.joint1_bins;
  double best = facing;
  double best_off = 1e9;
  for (std::uint32_t b = 0; b < map.grid.joint1_bins; ++b) {
    if ((mask & (std::uint32_t{1} << b)) == 0) {
      continue;
    }
    const double q1 = -std::numbers::pi + (b + 0.5) * width;
    // q1 + sign * (psi_world - yaw - mount_yaw) = middle.
    const double yaw = std::remainder(psi_world - mount_yaw - s.axis_sign * (middle - q1), kTwoPi);
    const double off = std::abs(std::remainder(yaw - facing, kTwoPi));
    if (off < best_off) {
      best_off = off;
      best = yaw;
    }
  }
  return best;
}

}  // namespace

UnionMap build_union_map4d(const std::vector<Pose>& T_world_tasks, const ReachabilityMap4d& map,
                           const UnionMapOptions& options) {
  if (T_world_tasks.empty()) {
    throw Error("union map: no task poses");
  }
  if (!options.task_of.empty() && options.task_of.size() != T_world_tasks.size()) {
    throw Error("union map: the task indices do not match the poses");
  }
  if (!options.floor.enabled) {
    throw Error("a 4-D map places upright bases on a floor (the vertical method)");
  }
  const Map4dGrid& g = map.grid;
  const double resolution = options.resolution_m > 0.0 ? options.resolution_m : g.position_step_m;
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error("union map: the resolution must be > 0 m");
  }
  const Pose T_placed_chainbase = options.T_armbase_base.inverse();
  const Eigen::Matrix3d& R = T_placed_chainbase.linear();
  if (std::abs(R(2, 2) - 1.0) > 1e-9) {
    throw Error("a 4-D map places upright bases, but the arm's base is tilted on the placed frame");
  }
  const double mount_yaw = std::atan2(R(1, 0), R(0, 0));
  const Vector3 axis_in_placed = T_placed_chainbase * map.symmetry.axis_point;
  const double slice = static_cast<double>(g.planar_cells) * g.planar_cells;
  if (static_cast<double>(T_world_tasks.size()) * slice > options.max_candidates) {
    throw Error("union map: " + std::to_string(T_world_tasks.size()) + " tasks x " +
                std::to_string(static_cast<std::uint64_t>(slice)) +
                " slice cells exceed the limit of " + std::to_string(options.max_candidates) +
                " candidate bases");
  }

  // Every candidate base, task by task.
  std::vector<Candidate> candidates;
  Map4dSymmetry at_origin = map.symmetry;
  at_origin.axis_point = Vector3::Zero();
  const double chainbase_z = options.floor.z_m + T_placed_chainbase.translation().z();
  for (std::size_t t = 0; t < T_world_tasks.size(); ++t) {
    Pose T = T_world_tasks[t];
    T.translation().z() -= chainbase_z;
    const Map4dCoordinates c = map4d_coordinates(at_origin, T);
    Map4dCoordinates probe = c;
    probe.x = 0.0;
    probe.y = 0.0;
    const std::optional<std::uint64_t> centre = map4d_cell(g, probe);
    if (!centre) {
      continue;  // the task's height is outside the map
    }
    Map4dCellPlace place = map4d_place(g, *centre);
    // Of a split cell, the sub-cells at the task's height, tilt (and roll): either half in x*, y*.
    const std::uint32_t fixed = map4d_subcell(g, probe) & ~0b1100U;
    std::uint32_t at_task = 0;
    for (const std::uint32_t planar : {0b0000U, 0b0100U, 0b1000U, 0b1100U}) {
      at_task |= std::uint32_t{1} << (fixed | planar);
    }
    const Vector3& p = T_world_tasks[t].translation();
    const double cos_psi = std::cos(c.azimuth);
    const double sin_psi = std::sin(c.azimuth);
    for (std::uint32_t ix = 0; ix < g.planar_cells; ++ix) {
      for (std::uint32_t iy = 0; iy < g.planar_cells; ++iy) {
        place.x = ix;
        place.y = iy;
        const std::uint64_t cell = map4d_index(g, place);
        const std::uint32_t mask = map.cells[cell];
        if (mask == 0 ||
            (!map.split_cells.empty() && (map4d_subcell_bits(map, cell) & at_task) == 0)) {
          continue;
        }
        const double xs = -g.planar_radius_m + (ix + 0.5) * g.position_step_m;
        const double ys = -g.planar_radius_m + (iy + 0.5) * g.position_step_m;
        const double ax = p.x() - (cos_psi * xs - sin_psi * ys);
        const double ay = p.y() - (sin_psi * xs + cos_psi * ys);
        const double facing = std::atan2(p.y() - ay, p.x() - ax);
        const double yaw = base_yaw(map, mask, c.azimuth, mount_yaw, facing);
        const double cy = std::cos(yaw);
        const double sy = std::sin(yaw);
        Candidate k;
        k.task = options.task_of.empty() ? static_cast<std::uint32_t>(t) : options.task_of[t];
        k.cell = ix * g.planar_cells + iy;
        k.x = ax - (cy * axis_in_placed.x() - sy * axis_in_placed.y());
        k.y = ay - (sy * axis_in_placed.x() + cy * axis_in_placed.y());
        k.yaw = yaw;
        if (options.region.contains(Vector3(k.x, k.y, options.floor.z_m)) &&
            options.region.contains_yaw(yaw)) {
          candidates.push_back(k);
        }
      }
    }
  }

  UnionMap um;
  um.resolution_m = resolution;
  um.task_count =
      options.task_of.empty() ? T_world_tasks.size() : std::size_t{options.task_of.back()} + 1;
  um.candidate_count = candidates.size();
  if (candidates.empty()) {
    return um;
  }
  double lo_x = candidates.front().x;
  double lo_y = candidates.front().y;
  double hi_x = lo_x;
  double hi_y = lo_y;
  for (const Candidate& k : candidates) {
    lo_x = std::min(lo_x, k.x);
    lo_y = std::min(lo_y, k.y);
    hi_x = std::max(hi_x, k.x);
    hi_y = std::max(hi_y, k.y);
  }
  um.origin =
      Vector3(std::floor(lo_x / resolution) * resolution,
              std::floor(lo_y / resolution) * resolution, options.floor.z_m - 0.5 * resolution);
  um.dims =
      Eigen::Vector3i(static_cast<int>(std::floor((hi_x - um.origin.x()) / resolution)) + 1,
                      static_cast<int>(std::floor((hi_y - um.origin.y()) / resolution)) + 1, 1);
  const auto cell_of = [&](const Candidate& k) {
    const int ix = std::clamp(static_cast<int>(std::floor((k.x - um.origin.x()) / resolution)), 0,
                              um.dims.x() - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((k.y - um.origin.y()) / resolution)), 0,
                              um.dims.y() - 1);
    return std::pair<int, int>(iy, ix);  // ordered with x fastest
  };
  // Candidates are ordered by task, then slice cell; a stable sort by voxel keeps that order.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [&](const Candidate& a, const Candidate& b) { return cell_of(a) < cell_of(b); });
  struct Voxel {
    std::pair<int, int> cell;
    std::size_t first = 0;
    std::size_t count = 0;
    std::size_t tasks = 0;
  };
  std::vector<Voxel> voxels;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto cell = cell_of(candidates[i]);
    if (voxels.empty() || voxels.back().cell != cell) {
      voxels.push_back({cell, i, 0, 0});
    }
    Voxel& v = voxels.back();
    if (v.count == 0 || candidates[i].task != candidates[i - 1].task) {
      ++v.tasks;
    }
    ++v.count;
  }
  um.occupied_voxels = voxels.size();
  um.min_count = voxels.front().count;
  um.max_count = voxels.front().count;
  for (const Voxel& v : voxels) {
    um.min_count = std::min(um.min_count, v.count);
    um.max_count = std::max(um.max_count, v.count);
  }
  const auto index_of = [](const Voxel& v) {
    return Eigen::Vector3i(v.cell.second, v.cell.first, 0);
  };
  const auto pbi = [&](std::size_t n) {
    return um.max_count == um.min_count ? 100.0
                                        : 100.0 * static_cast<double>(n - um.min_count) /
                                              static_cast<double>(um.max_count - um.min_count);
  };
  if (options.list_cells) {
    for (const Voxel& v : voxels) {
      um.cells.push_back({index_of(v), um.centre(index_of(v)), v.count, v.tasks, pbi(v.count)});
    }
  }
  std::vector<std::size_t> order(voxels.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (voxels[a].tasks != voxels[b].tasks) {
      return voxels[a].tasks > voxels[b].tasks;
    }
    return voxels[a].count > voxels[b].count;  // then the lowest cell (the stable order)
  });
  order.resize(std::min(order.size(), options.keep_voxels));
  for (const std::size_t i : order) {
    const Voxel& v = voxels[i];
    UnionVoxel& out = um.voxels.emplace_back();
    out.index = index_of(v);
    out.centre = um.centre(out.index);
    out.candidate_count = v.count;
    out.place_base_index = pbi(v.count);
    if (!options.collect_candidates) {
      continue;
    }
    for (std::size_t k = v.first; k < v.first + v.count; ++k) {
      const Candidate& c = candidates[k];
      if (out.tasks.empty() || out.tasks.back() != c.task) {
        out.tasks.push_back(c.task);
      }
      UnionCandidate& u = out.candidates.emplace_back();
      u.task = c.task;
      u.irm_pose = c.cell;
      u.position = Vector3(c.x, c.y, options.floor.z_m);
      u.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(c.yaw, Vector3::UnitZ()));
    }
  }
  return um;
}

}  // namespace reuleaux
