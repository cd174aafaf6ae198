// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/map_lookup.hpp"

#include "reuleaux/core/error.hpp"

#include <cmath>
#include <string>

namespace reuleaux {
namespace {

double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

}  // namespace

MapLookup::MapLookup(const ReachabilityMap& map) : map_(&map) {
  if (!std::isfinite(map.resolution_m) || map.resolution_m <= 0.0) {
    throw Error("map resolution must be > 0, got " + std::to_string(map.resolution_m));
  }
  if (map.spheres.empty()) {
    return;
  }
  std::vector<Vector3> centres;
  centres.reserve(map.spheres.size());
  for (const MapSphere& s : map.spheres) {
    centres.push_back(s.centre);
  }
  grid_.emplace(grid_of_centres(centres, map.resolution_m));
  sphere_of_voxel_.reserve(map.spheres.size());
  for (std::size_t s = 0; s < map.spheres.size(); ++s) {
    if (const auto v = grid_->find(map.spheres[s].centre)) {
      sphere_of_voxel_.emplace(*v, static_cast<std::uint32_t>(s));
    }
  }
}

std::optional<std::uint32_t> MapLookup::sphere_at(const Vector3& p) const {
  if (!grid_) {
    return std::nullopt;
  }
  const auto v = grid_->find(p);
  if (!v) {
    return std::nullopt;
  }
  const auto it = sphere_of_voxel_.find(*v);
  if (it == sphere_of_voxel_.end()) {
    return std::nullopt;
  }
  return it->second;
}

MapEstimate estimate_pose(const ReachabilityMap& map, const MapLookup& lookup,
                          const SphereOffsets* offsets, const Pose& T, double max_angle_rad) {
  MapEstimate e;
  e.sphere = lookup.sphere_at(T.translation());
  if (!e.sphere) {
    return e;
  }
  const MapSphere& sphere = map.spheres[*e.sphere];
  e.reachability_index = sphere.reachability_index();
  const Eigen::Quaterniond q(T.linear());
  double best = 10.0;
  for (std::uint64_t p = sphere.first_pose; p < sphere.first_pose + sphere.pose_count; ++p) {
    const double a = rotation_angle(q, map.poses[p].orientation);
    if (a < best) {
      best = a;
      e.nearest_pose = p;
    }
  }
  e.nearest_pose_angle_rad = best;
  if (offsets == nullptr) {
    e.predicted_reachable = e.nearest_pose.has_value() && best <= max_angle_rad;
    return e;
  }
  double nearest = 10.0;
  for (std::size_t k = 0; k < offsets->orientation.size(); ++k) {
    const double a = rotation_angle(q, offsets->orientation[k]);
    if (a < nearest) {
      nearest = a;
      e.nearest_sample = static_cast<std::uint32_t>(k);
    }
  }
  e.nearest_angle_rad = nearest;
  for (std::uint64_t p = sphere.first_pose; p < sphere.first_pose + sphere.pose_count; ++p) {
    if (map.poses[p].sample == *e.nearest_sample) {
      e.predicted_reachable = true;
    }
  }
  return e;
}

std::vector<std::size_t> class_histogram(const ReachabilityMap& map) {
  std::vector<std::size_t> counts(5, 0);
  for (const MapSphere& s : map.spheres) {
    ++counts[static_cast<std::size_t>(classify(s.reachability_index()))];
  }
  return counts;
}

}  // namespace reuleaux
