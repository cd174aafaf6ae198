// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/union_map.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <string>

namespace reuleaux {

bool BaseRegion::contains_yaw(double yaw_rad) const noexcept {
  if (full_yaw()) {
    return true;
  }
  const double two_pi = 2.0 * std::numbers::pi;
  // Measure the yaw from yaw_min going counter-clockwise and compare with the range's width.
  const double width =
      yaw_max_rad >= yaw_min_rad ? yaw_max_rad - yaw_min_rad : yaw_max_rad - yaw_min_rad + two_pi;
  double d = std::fmod(yaw_rad - yaw_min_rad, two_pi);
  if (d < 0.0) {
    d += two_pi;
  }
  return d <= width + 1e-12 || d >= two_pi - 1e-12;
}

double yaw_of(const Eigen::Matrix3d& R_world_frame) noexcept {
  return std::atan2(R_world_frame(1, 0), R_world_frame(0, 0));
}

namespace {

constexpr std::uint32_t kNoVoxel = 0xFFFFFFFFU;
// Memory allowed for the per-block count arrays of the first pass.
constexpr std::size_t kMaxBlockBytes = std::size_t{1} << 29;

struct Grid {
  Vector3 origin = Vector3::Zero();
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  double resolution = 0.0;
  bool floor = false;

  [[nodiscard]] std::size_t size() const noexcept {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
  [[nodiscard]] Eigen::Vector3i cell(std::uint32_t key) const noexcept {
    const auto nx = static_cast<std::uint32_t>(dims.x());
    const auto ny = static_cast<std::uint32_t>(dims.y());
    return {static_cast<int>(key % nx), static_cast<int>((key / nx) % ny),
            static_cast<int>(key / (nx * ny))};
  }
};

// Everything one candidate-key pass needs, shared read-only by the workers.
struct KeyContext {
  const std::vector<Pose>* tasks = nullptr;
  const UnionMapSource* irm = nullptr;
  const UnionMapOptions* options = nullptr;
  Grid grid;
  double floor_tolerance = 0.0;
  double min_up = 0.0;  // cos(tilt tolerance)
  bool check_region = false;
  bool check_yaw = false;
};

// task_keys without a base region or yaw range: the same arithmetic, branch-free, so that the
// compiler computes several poses at a time.
template <typename Key>
void plain_task_keys(const KeyContext& c, const Eigen::Matrix3d& R, const Vector3& p0,
                     Key* keys) noexcept {
  constexpr Key kNone = std::numeric_limits<Key>::max();
  const UnionMapSource& inv = *c.irm;
  const Grid& g = c.grid;
  const std::size_t n = inv.size();
  const double* px = inv.position[0].data();
  const double* py = inv.position[1].data();
  const double* pz = inv.position[2].data();
  const double r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2);
  const double r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2);
  const double r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
  const double inv_res = 1.0 / g.resolution;
  const double dx = g.dims.x();
  const double dy = g.dims.y();
  const double dz = g.dims.z();
  const auto nx = static_cast<std::uint32_t>(g.dims.x());
  const auto nxy = nx * static_cast<std::uint32_t>(g.dims.y());
  if (!g.floor) {
    for (std::size_t j = 0; j < n; ++j) {
      const double fx = (r00 * px[j] + r01 * py[j] + r02 * pz[j] + p0.x() - g.origin.x()) * inv_res;
      const double fy = (r10 * px[j] + r11 * py[j] + r12 * pz[j] + p0.y() - g.origin.y()) * inv_res;
      const double fz = (r20 * px[j] + r21 * py[j] + r22 * pz[j] + p0.z() - g.origin.z()) * inv_res;
      const bool inside =
          (fx >= 0.0) & (fy >= 0.0) & (fz >= 0.0) & (fx < dx) & (fy < dy) & (fz < dz);
      const auto ix = static_cast<std::uint32_t>(inside ? fx : 0.0);
      const auto iy = static_cast<std::uint32_t>(inside ? fy : 0.0);
      const auto iz = static_cast<std::uint32_t>(inside ? fz : 0.0);
      keys[j] = inside ? static_cast<Key>(ix + nx * iy + nxy * iz) : kNone;
    }
    return;
  }
  const double* zx = inv.z_axis[0].data();
  const double* zy = inv.z_axis[1].data();
  const double* zz = inv.z_axis[2].data();
  const double floor_z = c.options->floor.z_m;
  for (std::size_t j = 0; j < n; ++j) {
    const double wz = r20 * px[j] + r21 * py[j] + r22 * pz[j] + p0.z();
    const double up = r20 * zx[j] + r21 * zy[j] + r22 * zz[j];
    const double fx = (r00 * px[j] + r01 * py[j] + r02 * pz[j] + p0.x() - g.origin.x()) * inv_res;
    const double fy = (r10 * px[j] + r11 * py[j] + r12 * pz[j] + p0.y() - g.origin.y()) * inv_res;
    const bool inside = (std::abs(wz - floor_z) <= c.floor_tolerance) & (up >= c.min_up) &
                        (fx >= 0.0) & (fy >= 0.0) & (fx < dx) & (fy < dy);
    const auto ix = static_cast<std::uint32_t>(inside ? fx : 0.0);
    const auto iy = static_cast<std::uint32_t>(inside ? fy : 0.0);
    keys[j] = inside ? static_cast<Key>(ix + nx * iy) : kNone;
  }
}

// Voxel key of every candidate of task t, written to keys[0, P); the largest Key where the
// candidate falls outside the grid or is not allowed.
template <typename Key>
void task_keys(const KeyContext& c, std::size_t t, Key* keys) noexcept {
  constexpr Key kNone = std::numeric_limits<Key>::max();
  const Pose& T = (*c.tasks)[t];
  const Eigen::Matrix3d R = T.linear();
  const Vector3 p0 = T.translation();
  const UnionMapSource& inv = *c.irm;
  const BaseRegion& region = c.options->region;
  const Grid& g = c.grid;
  const double inv_res = 1.0 / g.resolution;
  const std::size_t n = inv.size();
  if (!c.check_region && !c.check_yaw) {
    plain_task_keys(c, R, p0, keys);
    return;
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Vector3 p = R * inv.position_of(j) + p0;
    keys[j] = kNone;
    if (c.check_region && !region.contains(p)) {
      continue;
    }
    if (g.floor) {
      if (std::abs(p.z() - c.options->floor.z_m) > c.floor_tolerance ||
          R.row(2).dot(Vector3(inv.z_axis[0][j], inv.z_axis[1][j], inv.z_axis[2][j])) < c.min_up) {
        continue;
      }
    }
    if (c.check_yaw) {
      const Vector3 x = R * inv.x_axis[j];
      if (!region.contains_yaw(std::atan2(x.y(), x.x()))) {
        continue;
      }
    }
    // The cell: floor(f) within [0, dims) is f within [0, dims), and truncation is floor there
    // (NaN fails the tests).
    const Vector3 f = (p - g.origin) * inv_res;
    const double fz = g.floor ? 0.0 : f.z();
    if (!(f.x() >= 0.0 && f.y() >= 0.0 && fz >= 0.0 && f.x() < g.dims.x() && f.y() < g.dims.y() &&
          fz < g.dims.z())) {
      continue;
    }
    const auto ix = static_cast<std::uint32_t>(f.x());
    const auto iy = static_cast<std::uint32_t>(f.y());
    const auto iz = static_cast<std::uint32_t>(fz);
    keys[j] = static_cast<Key>(ix + static_cast<std::uint32_t>(g.dims.x()) *
                                        (iy + static_cast<std::uint32_t>(g.dims.y()) * iz));
  }
}

}  // namespace

std::size_t union_key_bytes(std::size_t grid_voxels) noexcept {
  return grid_voxels < std::numeric_limits<std::uint16_t>::max() ? 2 : 4;
}

UnionMapSource prepare_union_source(const ReachabilityMap& irm, const Pose& T_armbase_base) {
  if (irm.kind != MapKind::InverseReachability) {
    throw Error(
        "union map: the map is a forward reachability map; an inverse reachability map "
        "is needed");
  }
  if (irm.poses.empty()) {
    throw Error("union map: the inverse reachability map has no poses");
  }
  if (irm.poses.size() >= kNoVoxel) {
    throw Error("union map: too many map poses (" + std::to_string(irm.poses.size()) + ")");
  }
  UnionMapSource out;
  out.irm = &irm;
  out.T_armbase_base = T_armbase_base;
  out.resolution_m = irm.resolution_m;
  const std::size_t n = irm.poses.size();
  for (std::size_t a = 0; a < 3; ++a) {
    out.position[a].resize(n);
    out.z_axis[a].resize(n);
  }
  out.x_axis.resize(n);
  out.orientation.resize(n);
  // Composed as quaternions (no matrix-to-quaternion step).
  const Eigen::Quaterniond q_armbase_base(T_armbase_base.linear());
  const Vector3 p_armbase_base = T_armbase_base.translation();
  for (std::size_t j = 0; j < n; ++j) {
    const MapPose& m = irm.poses[j];
    const Eigen::Quaterniond q = (m.orientation * q_armbase_base).normalized();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Vector3 p = m.orientation * p_armbase_base + m.position;
    for (std::size_t a = 0; a < 3; ++a) {
      const auto i = static_cast<Eigen::Index>(a);
      out.position[a][j] = p[i];
      out.z_axis[a][j] = R(i, 2);
    }
    out.x_axis[j] = R.col(0);
    out.orientation[j] = q;
    out.extent = std::max(out.extent, p.norm());
  }
  return out;
}

UnionMap build_union_map(const std::vector<Pose>& T_world_tasks, const ReachabilityMap& irm,
                         const UnionMapOptions& options) {
  return build_union_map(T_world_tasks, prepare_union_source(irm, options.T_armbase_base), options);
}

UnionMap build_union_map(const std::vector<Pose>& T_world_tasks, const UnionMapSource& inv,
                         const UnionMapOptions& options) {
  if (inv.size() == 0) {
    throw Error("union map: the inverse reachability map has no poses");
  }
  if (!inv.T_armbase_base.isApprox(options.T_armbase_base, 1e-12)) {
    throw Error("union map: the prepared inverse map places another frame than the options'");
  }
  if (T_world_tasks.empty()) {
    throw Error("union map: no task poses");
  }
  if (T_world_tasks.size() >= kNoVoxel) {
    throw Error("union map: too many tasks (" + std::to_string(T_world_tasks.size()) + ")");
  }
  const double res = options.resolution_m > 0.0 ? options.resolution_m : inv.resolution_m;
  if (!(res > 0.0) || !std::isfinite(res)) {
    throw Error("union map: resolution must be > 0, got " + std::to_string(res) + " m");
  }
  if (options.floor.enabled && !(options.floor.tilt_tolerance_rad >= 0.0)) {
    throw Error("union map: floor tilt tolerance must be >= 0, got " +
                std::to_string(options.floor.tilt_tolerance_rad) + " rad");
  }

  const std::vector<std::uint32_t>& task_of = options.task_of;
  if (!task_of.empty()) {
    if (task_of.size() != T_world_tasks.size()) {
      throw Error("union map: " + std::to_string(task_of.size()) + " task indices for " +
                  std::to_string(T_world_tasks.size()) + " poses");
    }
    for (std::size_t t = 1; t < task_of.size(); ++t) {
      if (task_of[t] < task_of[t - 1]) {
        throw Error("union map: the poses' task indices must not decrease");
      }
    }
  }
  const auto task_at = [&task_of](std::size_t t) {
    return task_of.empty() ? static_cast<std::uint32_t>(t) : task_of[t];
  };

  UnionMap out;
  out.resolution_m = res;
  out.task_count = task_of.empty() ? T_world_tasks.size() : std::size_t{task_of.back()} + 1;

  // The grid spans the tasks' bounding box grown by the map's extent (no candidate can lie
  // outside it), clipped to the region; cells are aligned to multiples of the resolution.
  Vector3 lo = T_world_tasks.front().translation();
  Vector3 hi = lo;
  for (const Pose& T : T_world_tasks) {
    lo = lo.cwiseMin(T.translation());
    hi = hi.cwiseMax(T.translation());
  }
  lo = (lo.array() - inv.extent - res).matrix().cwiseMax(options.region.lower);
  hi = (hi.array() + inv.extent + res).matrix().cwiseMin(options.region.upper);
  KeyContext ctx;
  ctx.tasks = &T_world_tasks;
  ctx.irm = &inv;
  ctx.options = &options;
  ctx.check_region = options.region.bounded();
  ctx.check_yaw = !options.region.full_yaw();
  Grid& g = ctx.grid;
  g.resolution = res;
  g.floor = options.floor.enabled;
  if (g.floor) {
    ctx.floor_tolerance = options.floor.tolerance_m > 0.0 ? options.floor.tolerance_m : 0.5 * res;
    ctx.min_up = std::cos(options.floor.tilt_tolerance_rad);
    lo.z() = std::max(lo.z(), options.floor.z_m - ctx.floor_tolerance);
    hi.z() = std::min(hi.z(), options.floor.z_m + ctx.floor_tolerance);
  }
  if ((lo.array() > hi.array()).any()) {
    return out;  // the region leaves no place within reach of the tasks
  }
  for (int a = 0; a < 3; ++a) {
    g.origin[a] = std::floor(lo[a] / res) * res;
    const double cells = std::floor((hi[a] - g.origin[a]) / res) + 1.0;
    if (cells > 1e9) {
      throw Error("union map: grid too large along axis " + std::to_string(a));
    }
    g.dims[a] = static_cast<int>(cells);
  }
  if (g.floor) {
    g.origin.z() = options.floor.z_m - 0.5 * res;
    g.dims.z() = 1;
  }
  out.origin = g.origin;
  out.dims = g.dims;
  const std::size_t cells = g.size();
  if (cells > options.max_grid_voxels || cells >= kNoVoxel) {
    throw Error("union map: the grid around the tasks would have " + std::to_string(cells) +
                " voxels (limit " + std::to_string(options.max_grid_voxels) +
                "); choose a coarser resolution, a base region, or place far-apart task groups "
                "separately");
  }

  const std::size_t P = inv.size();
  const std::size_t T = T_world_tasks.size();
  const double candidates = static_cast<double>(P) * static_cast<double>(T);
  if (!(candidates <= options.max_candidates)) {
    const auto text = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", v);
      return std::string(buf);
    };
    throw Error("union map: " + std::to_string(T) + " tasks x " + std::to_string(P) +
                " inverse-map poses give " + text(candidates) +
                " candidate bases, more than the limit of " + text(options.max_candidates) +
                "; use fewer tasks (a larger path step) or a sparser inverse map");
  }
  // Each block of consecutive tasks is binned into its own count arrays; blocks are merged by
  // summing (their task sets are disjoint, so per-cell task counts add up too). Fewer blocks
  // when the per-block arrays would take too much memory. The candidates' keys are kept for the
  // second pass when they fit in options.key_memory_bytes, and computed again otherwise.
  std::size_t blocks = parallel_worker_count(T, ParallelOptions{.threads = options.threads});
  while (blocks > 1 && blocks * cells * 3 * sizeof(std::uint32_t) > kMaxBlockBytes) {
    --blocks;
  }
  // Blocks start where a task does: the poses of one task count in one block.
  std::vector<std::size_t> starts(blocks + 1, T);
  for (std::size_t b = 0; b < blocks; ++b) {
    std::size_t at = std::max(b * T / blocks, b > 0 ? starts[b - 1] : 0);
    while (at > 0 && at < T && task_at(at) == task_at(at - 1)) {
      ++at;
    }
    starts[b] = at;
  }
  auto block_begin = [&](std::size_t b) { return starts[b]; };
  // Keys are 16 bits wide when the grid has fewer voxels than that allows, 32 otherwise. Without
  // a region or yaw range they cost less to compute again than to keep (a few arithmetic
  // operations per candidate, several at a time, against a write and a read of memory). The
  // kept keys are not initialised: pass 1 writes every one.
  const std::size_t key_bytes = union_key_bytes(cells);
  const bool keep_keys =
      options.collect_candidates && (ctx.check_region || ctx.check_yaw) &&
      candidates * static_cast<double>(key_bytes) <= static_cast<double>(options.key_memory_bytes);
  std::unique_ptr<std::uint16_t[]> stored16;
  std::unique_ptr<std::uint32_t[]> stored32;
  if (keep_keys) {
    if (key_bytes == 2) {
      stored16 = std::make_unique_for_overwrite<std::uint16_t[]>(P * T);
    } else {
      stored32 = std::make_unique_for_overwrite<std::uint32_t[]>(P * T);
    }
  }
  // Calls f with a value of the key type, and the kept keys of that type (null if none).
  const auto with_keys = [&](auto&& f) {
    if (key_bytes == 2) {
      f(std::uint16_t{}, stored16.get());
    } else {
      f(std::uint32_t{}, stored32.get());
    }
  };

  struct BlockCounts {
    std::vector<std::uint32_t> count;
    std::vector<std::uint32_t> tasks;
  };
  std::vector<BlockCounts> per_block(blocks);
  with_keys([&](auto key_type, auto* stored) {
    using Key = decltype(key_type);
    constexpr Key kNone = std::numeric_limits<Key>::max();
    parallel_for(blocks, ParallelOptions{.threads = blocks},
                 [&](std::size_t /*worker*/, std::size_t b) {
                   BlockCounts& bc = per_block[b];
                   bc.count.assign(cells, 0);
                   bc.tasks.assign(cells, 0);
                   std::vector<std::uint32_t> stamp(cells, kNoVoxel);
                   std::vector<Key> row(stored != nullptr ? 0 : P);
                   for (std::size_t t = block_begin(b); t < block_begin(b + 1); ++t) {
                     Key* keys = stored != nullptr ? stored + t * P : row.data();
                     task_keys(ctx, t, keys);
                     const std::uint32_t tt = task_at(t);
                     for (std::size_t j = 0; j < P; ++j) {
                       const Key v = keys[j];
                       if (v == kNone) {
                         continue;
                       }
                       ++bc.count[v];
                       // Tasks are visited in order, so a per-cell stamp of the last task counts
                       // each once.
                       if (stamp[v] != tt) {
                         stamp[v] = tt;
                         ++bc.tasks[v];
                       }
                     }
                   }
                 });
  });
  // The per-block counts stay for the second pass: they give each block's place in a voxel's
  // candidate list.
  std::vector<std::uint32_t> count = per_block[0].count;
  std::vector<std::uint32_t> task_count = std::move(per_block[0].tasks);
  for (std::size_t b = 1; b < blocks; ++b) {
    for (std::size_t v = 0; v < cells; ++v) {
      count[v] += per_block[b].count[v];
      task_count[v] += per_block[b].tasks[v];
    }
    per_block[b].tasks = {};
  }

  std::vector<std::uint32_t> occupied;
  for (std::size_t v = 0; v < cells; ++v) {
    if (count[v] > 0) {
      occupied.push_back(static_cast<std::uint32_t>(v));
      out.candidate_count += count[v];
    }
  }
  out.occupied_voxels = occupied.size();
  if (occupied.empty()) {
    return out;
  }
  const auto [min_it, max_it] =
      std::minmax_element(occupied.begin(), occupied.end(),
                          [&](std::uint32_t a, std::uint32_t b) { return count[a] < count[b]; });
  out.min_count = count[*min_it];
  out.max_count = count[*max_it];

  const std::size_t keep = std::min(options.keep_voxels, occupied.size());
  auto better = [&](std::uint32_t a, std::uint32_t b) {
    if (task_count[a] != task_count[b]) {
      return task_count[a] > task_count[b];
    }
    if (count[a] != count[b]) {
      return count[a] > count[b];
    }
    return a < b;
  };
  const double span = static_cast<double>(out.max_count - out.min_count);
  auto place_base_index = [&](std::uint32_t v) {
    return span > 0.0 ? 100.0 * static_cast<double>(count[v] - out.min_count) / span : 100.0;
  };
  if (options.list_cells) {
    out.cells.reserve(out.occupied_voxels);
    for (std::size_t v = 0; v < cells; ++v) {
      if (count[v] > 0) {
        const auto key = static_cast<std::uint32_t>(v);
        UnionCell& c = out.cells.emplace_back();
        c.index = g.cell(key);
        c.centre = out.centre(c.index);
        c.candidate_count = count[v];
        c.task_count = task_count[v];
        c.place_base_index = place_base_index(key);
      }
    }
  }
  std::partial_sort(occupied.begin(), occupied.begin() + static_cast<std::ptrdiff_t>(keep),
                    occupied.end(), better);
  occupied.resize(keep);

  std::vector<std::uint32_t> slot(cells, kNoVoxel);
  out.voxels.resize(keep);
  for (std::size_t s = 0; s < keep; ++s) {
    const std::uint32_t v = occupied[s];
    slot[v] = static_cast<std::uint32_t>(s);
    UnionVoxel& vox = out.voxels[s];
    vox.index = g.cell(v);
    vox.centre = out.centre(vox.index);
    vox.candidate_count = count[v];
    vox.place_base_index = place_base_index(v);
  }

  if (!options.collect_candidates) {
    return out;
  }
  // Pass 2: each block writes the candidates of the kept cells straight into their places (the
  // blocks' tasks ascend, so each voxel's list is ordered by task, then inverse-map pose).
  std::vector<std::vector<std::uint32_t>> cursor(blocks, std::vector<std::uint32_t>(keep, 0));
  std::vector<std::uint32_t> sizes(keep, 0);
  for (std::size_t k = 0; k < keep; ++k) {
    const std::uint32_t v = occupied[k];
    std::uint32_t at = 0;
    for (std::size_t b = 0; b < blocks; ++b) {
      cursor[b][k] = at;
      at += per_block[b].count[v];
    }
    sizes[k] = at;
  }
  // The lists are made (and their memory first touched) on the workers: tens of MB for many
  // tasks.
  parallel_for(
      keep, ParallelOptions{.threads = options.threads},
      [&](std::size_t /*worker*/, std::size_t k) { out.voxels[k].candidates.resize(sizes[k]); });
  per_block.clear();
  with_keys([&](auto key_type, const auto* stored) {
    using Key = decltype(key_type);
    constexpr Key kNone = std::numeric_limits<Key>::max();
    parallel_for(blocks, ParallelOptions{.threads = blocks},
                 [&](std::size_t /*worker*/, std::size_t b) {
                   std::vector<Key> row(stored != nullptr ? 0 : P);
                   std::vector<std::uint32_t>& next = cursor[b];
                   for (std::size_t t = block_begin(b); t < block_begin(b + 1); ++t) {
                     const Key* keys = stored != nullptr ? stored + t * P : row.data();
                     if (stored == nullptr) {
                       task_keys(ctx, t, row.data());
                     }
                     const Pose& Tt = T_world_tasks[t];
                     const Eigen::Quaterniond q_task(Tt.linear());
                     for (std::size_t j = 0; j < P; ++j) {
                       const Key v = keys[j];
                       if (v == kNone || slot[v] == kNoVoxel) {
                         continue;
                       }
                       const std::uint32_t k = slot[v];
                       UnionCandidate& c = out.voxels[k].candidates[next[k]++];
                       c.task = task_at(t);
                       c.irm_pose = static_cast<std::uint32_t>(j);
                       c.position = Tt.linear() * inv.position_of(j) + Tt.translation();
                       c.orientation = (q_task * inv.orientation[j]).normalized();
                     }
                   }
                 });
  });
  for (std::size_t k = 0; k < keep; ++k) {
    UnionVoxel& vox = out.voxels[k];
    vox.tasks.reserve(task_count[occupied[k]]);
    for (const UnionCandidate& c : vox.candidates) {
      if (vox.tasks.empty() || vox.tasks.back() != c.task) {
        vox.tasks.push_back(c.task);
      }
    }
  }
  return out;
}

}  // namespace reuleaux
