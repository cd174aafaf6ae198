// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/inverse_reachability.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace reuleaux {

ReachabilityMap invert_map(const ReachabilityMap& forward) {
  const double res = forward.resolution_m;
  if (!std::isfinite(res) || res <= 0.0) {
    throw Error("cannot invert a map of resolution " + std::to_string(res) + " (must be > 0)");
  }
  ReachabilityMap out;
  out.kind =
      forward.kind == MapKind::Reachability ? MapKind::InverseReachability : MapKind::Reachability;
  out.resolution_m = res;
  out.metadata = forward.metadata;
  const std::size_t n = forward.poses.size();
  if (n == 0) {
    out.joint_solutions.resize(forward.joint_solutions.rows(), 0);
    return out;
  }

  std::vector<MapPose> inverted(n);
  Vector3 k_lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 k_hi = -k_lo;
  for (std::size_t i = 0; i < n; ++i) {
    const MapPose& p = forward.poses[i];
    const Eigen::Quaterniond q_inv = p.orientation.normalized().conjugate();
    MapPose& r = inverted[i];
    r = p;
    r.position = -(q_inv * p.position);
    r.orientation = q_inv.w() < 0.0 ? Eigen::Quaterniond(-q_inv.coeffs()) : q_inv;
    // Nearest lattice index k (voxel [(k - 1/2) res, (k + 1/2) res)).
    const Vector3 k = (r.position / res + Vector3::Constant(0.5)).array().floor();
    k_lo = k_lo.cwiseMin(k);
    k_hi = k_hi.cwiseMax(k);
  }
  VoxelIndex dims{};
  for (int a = 0; a < 3; ++a) {
    dims[static_cast<std::size_t>(a)] = static_cast<std::int32_t>(k_hi[a] - k_lo[a] + 1.0);
  }
  const VoxelGrid grid((k_lo - Vector3::Constant(0.5)) * res, res, dims);

  std::vector<std::pair<std::size_t, std::size_t>> keyed(n);  // (voxel, pose)
  for (std::size_t i = 0; i < n; ++i) {
    VoxelIndex v = grid.voxel_of(inverted[i].position);
    // Rounding at a cell face can put a point one cell past the data's extent; clamp it back.
    for (std::size_t a = 0; a < 3; ++a) {
      v[a] = std::clamp(v[a], 0, dims[a] - 1);
    }
    keyed[i] = {grid.linear(v), i};
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });

  const bool joints = forward.joint_solutions.cols() == static_cast<Eigen::Index>(n);
  const bool all = forward.all_solution_first.size() == n + 1;
  out.poses.reserve(n);
  if (joints) {
    out.joint_solutions.resize(forward.joint_solutions.rows(), static_cast<Eigen::Index>(n));
  } else {
    out.joint_solutions.resize(forward.joint_solutions.rows(), 0);
  }
  if (all) {
    out.all_solutions.resize(forward.all_solutions.rows(), forward.all_solutions.cols());
    out.all_solution_first.reserve(n + 1);
    out.all_solution_first.push_back(0);
  }
  std::uint32_t samples = 0;
  for (const MapSphere& s : forward.spheres) {
    samples = std::max(samples, s.sampled);
  }
  for (std::size_t i = 0; i < n;) {
    const std::size_t voxel = keyed[i].first;
    MapSphere sphere;
    sphere.centre = grid.centre(grid.unlinear(voxel));
    sphere.sampled = samples;
    sphere.first_pose = out.poses.size();
    const auto s = static_cast<std::uint32_t>(out.spheres.size());
    for (; i < n && keyed[i].first == voxel; ++i) {
      const std::size_t src = keyed[i].second;
      MapPose p = inverted[src];
      p.sphere = s;
      const auto col = static_cast<Eigen::Index>(out.poses.size());
      if (joints) {
        out.joint_solutions.col(col) = forward.joint_solutions.col(static_cast<Eigen::Index>(src));
      }
      if (all) {
        const auto first = static_cast<Eigen::Index>(forward.all_solution_first[src]);
        const auto count = static_cast<Eigen::Index>(forward.all_solution_first[src + 1]) - first;
        const auto dst = static_cast<Eigen::Index>(out.all_solution_first.back());
        out.all_solutions.middleCols(dst, count) = forward.all_solutions.middleCols(first, count);
        out.all_solution_first.push_back(out.all_solution_first.back() +
                                         static_cast<std::uint64_t>(count));
      }
      out.poses.push_back(p);
      ++sphere.pose_count;
    }
    sphere.reachable = sphere.pose_count;
    out.spheres.push_back(sphere);
  }
  return out;
}

}  // namespace reuleaux
