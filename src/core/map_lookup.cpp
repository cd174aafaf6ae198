// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/map_lookup.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace reuleaux {
namespace {

double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) noexcept {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

/// The nearest sample over every centre (see the file comment): one candidate centre per sample,
/// the lattice point nearest to p - r d_k. Samples whose rotation alone is farther than the best
/// so far are skipped by comparing |q . q_k| with the cosine of the half angle that would tie.
void nearest_sample(const ReachabilityMap& map, const MapLookup& lookup,
                    const SphereOffsets& offsets, const Pose& T, MapEstimate& e) {
  const double r = map.resolution_m;
  const Vector3 p = T.translation();
  const Eigen::Quaterniond q(T.linear());
  double best = std::numeric_limits<double>::infinity();  // squared combined distance
  double min_dot = -1.0;  // |q . q_k| must exceed this for sample k to beat `best`
  for (std::size_t k = 0; k < offsets.orientation.size(); ++k) {
    const double dot = std::abs(q.dot(offsets.orientation[k]));
    if (dot <= min_dot) {
      continue;
    }
    const double angle = 2.0 * std::acos(std::min(1.0, dot));
    const Vector3 own_centre = p - r * offsets.direction[k];
    const Vector3 c = lookup.lattice_centre(own_centre);
    const double d2 = (own_centre - c).squaredNorm() + r * r * angle * angle;
    if (d2 < best) {
      best = d2;
      e.nearest_sample = static_cast<std::uint32_t>(k);
      e.centre = c;
      e.nearest_position_m = (own_centre - c).norm();
      e.nearest_angle_rad = angle;
      // Any better sample has r * angle < sqrt(best): |dot| > cos(sqrt(best) / (2 r)).
      const double half = std::sqrt(best) / (2.0 * r);
      min_dot = half < std::numbers::pi / 2.0 ? std::cos(half) : -1.0;
    }
  }
  if (!e.nearest_sample) {
    return;
  }
  e.nearest_distance_m = std::sqrt(best);
  e.sphere = lookup.sphere_at(e.centre);
  if (!e.sphere) {
    return;
  }
  e.reachability_index = map.spheres[*e.sphere].reachability_index();
  e.nearest_pose = lookup.stored_pose(*e.sphere, *e.nearest_sample);
  e.predicted_reachable = e.nearest_pose.has_value();
  if (e.nearest_pose) {
    e.nearest_pose_angle_rad = rotation_angle(q, map.poses[*e.nearest_pose].orientation);
  }
}

/// The nearest stored pose among the spheres of the 27 voxels around T's position.
void nearest_stored_pose(const ReachabilityMap& map, const MapLookup& lookup, const Pose& T,
                         MapEstimate& e) {
  const double r = map.resolution_m;
  const Vector3 p = T.translation();
  const Eigen::Quaterniond q(T.linear());
  const Vector3 c0 = lookup.lattice_centre(p);
  double best = std::numeric_limits<double>::infinity();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto s = lookup.sphere_at(c0 + r * Vector3(dx, dy, dz));
        if (!s) {
          continue;
        }
        const MapSphere& sphere = map.spheres[*s];
        for (std::uint64_t i = sphere.first_pose; i < sphere.first_pose + sphere.pose_count; ++i) {
          const MapPose& pose = map.poses[i];
          const double d = pose_distance(p, q, pose.position, pose.orientation, r);
          if (d < best) {
            best = d;
            e.sphere = s;
            e.nearest_pose = i;
          }
        }
      }
    }
  }
  if (!e.nearest_pose) {
    return;
  }
  const MapPose& pose = map.poses[*e.nearest_pose];
  e.centre = map.spheres[*e.sphere].centre;
  e.reachability_index = map.spheres[*e.sphere].reachability_index();
  e.nearest_distance_m = best;
  e.nearest_position_m = (p - pose.position).norm();
  e.nearest_pose_angle_rad = rotation_angle(q, pose.orientation);
  e.nearest_angle_rad = e.nearest_pose_angle_rad;
  e.predicted_reachable = best <= r;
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
  by_sample_.resize(map.poses.size());
  for (std::uint64_t i = 0; i < by_sample_.size(); ++i) {
    by_sample_[i] = i;
  }
  for (const MapSphere& s : map.spheres) {
    if (s.first_pose + s.pose_count > by_sample_.size()) {
      throw Error("map sphere at " + std::to_string(s.first_pose) + " holds " +
                  std::to_string(s.pose_count) + " poses, beyond the " +
                  std::to_string(map.poses.size()) + " poses of the map");
    }
    const auto begin = by_sample_.begin() + static_cast<std::ptrdiff_t>(s.first_pose);
    std::sort(begin, begin + s.pose_count, [&](std::uint64_t a, std::uint64_t b) {
      return map.poses[a].sample < map.poses[b].sample;
    });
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

Vector3 MapLookup::lattice_centre(const Vector3& p) const noexcept {
  return grid_ ? grid_->centre(grid_->voxel_of(p)) : p;
}

std::optional<std::uint64_t> MapLookup::stored_pose(std::uint32_t sphere,
                                                    std::uint32_t sample) const {
  if (sphere >= map_->spheres.size()) {
    return std::nullopt;
  }
  const MapSphere& s = map_->spheres[sphere];
  const auto begin = by_sample_.begin() + static_cast<std::ptrdiff_t>(s.first_pose);
  const auto end = begin + s.pose_count;
  const auto it = std::lower_bound(begin, end, sample, [&](std::uint64_t i, std::uint32_t k) {
    return map_->poses[i].sample < k;
  });
  if (it == end || map_->poses[*it].sample != sample) {
    return std::nullopt;
  }
  return *it;
}

double pose_distance(const Vector3& p, const Eigen::Quaterniond& q, const Vector3& p_ref,
                     const Eigen::Quaterniond& q_ref, double radius_m) noexcept {
  const double a = radius_m * rotation_angle(q, q_ref);
  return std::sqrt((p - p_ref).squaredNorm() + a * a);
}

MapEstimate estimate_pose(const ReachabilityMap& map, const MapLookup& lookup,
                          const SphereOffsets* offsets, const Pose& T) {
  MapEstimate e;
  if (offsets != nullptr && map.kind == MapKind::Reachability) {
    nearest_sample(map, lookup, *offsets, T, e);
  } else {
    nearest_stored_pose(map, lookup, T, e);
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
