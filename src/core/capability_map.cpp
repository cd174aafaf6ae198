// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/capability_map.hpp"

#include "reuleaux/core/error.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

namespace reuleaux {
namespace {

constexpr double kPi = std::numbers::pi;

/// Distinct directions (to 1e-9) and whether any sample along each is reachable.
void group_directions(const std::vector<Vector3>& approach, const std::vector<bool>& reachable,
                      std::vector<Vector3>& dirs, std::vector<bool>& reach) {
  dirs.clear();
  reach.clear();
  for (std::size_t i = 0; i < approach.size(); ++i) {
    std::size_t k = 0;
    while (k < dirs.size() && (dirs[k] - approach[i]).squaredNorm() > 1e-18) {
      ++k;
    }
    if (k == dirs.size()) {
      dirs.push_back(approach[i]);
      reach.push_back(reachable[i]);
    } else if (reachable[i]) {
      reach[k] = true;
    }
  }
}

}  // namespace

CapabilityShape fit_capability(const std::vector<Vector3>& approach,
                               const std::vector<bool>& reachable,
                               const CapabilityOptions& options) {
  assert(approach.size() == reachable.size());
  std::vector<Vector3> dirs;
  std::vector<bool> reach;
  group_directions(approach, reachable, dirs, reach);
  CapabilityShape shape;
  shape.directions = static_cast<std::uint32_t>(dirs.size());
  Vector3 mean = Vector3::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  std::uint32_t r = 0;
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    if (reach[k]) {
      mean += dirs[k];
      scatter += dirs[k] * dirs[k].transpose();
      ++r;
    }
  }
  assert(r > 0);
  shape.reachable_directions = r;
  const double fraction = static_cast<double>(r) / static_cast<double>(dirs.size());

  Vector3 axis;
  if (mean.norm() > 1e-6 * static_cast<double>(r)) {
    axis = mean.normalized();
  } else {
    // Reachable directions balance out (e.g. two opposite ones): take their principal axis,
    // oriented towards the side holding more of them.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    axis = eig.eigenvectors().col(2).normalized();
    int balance = 0;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
      if (reach[k]) {
        balance += dirs[k].dot(axis) >= 0.0 ? 1 : -1;
      }
    }
    if (balance < 0) {
      axis = -axis;
    }
  }

  // Sweep the half-angle over the directions sorted by their angle to the axis: including every
  // direction up to position j misclassifies the unreachable ones inside and reachable ones
  // outside.
  std::vector<std::pair<double, bool>> by_angle(dirs.size());
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    by_angle[k] = {std::acos(std::clamp(axis.dot(dirs[k]), -1.0, 1.0)), reach[k]};
  }
  std::sort(by_angle.begin(), by_angle.end());
  std::uint32_t best_error = r;  // the empty cone
  std::size_t best_count = 0;    // directions inside the best cone
  std::uint32_t error = r;
  for (std::size_t j = 0; j < by_angle.size();) {
    // Directions at the same angle enter together.
    std::size_t e = j;
    while (e < by_angle.size() && by_angle[e].first - by_angle[j].first <= 1e-12) {
      error = by_angle[e].second ? error - 1 : error + 1;
      ++e;
    }
    if (error < best_error) {
      best_error = error;
      best_count = e;
    }
    j = e;
  }
  if (fraction >= options.sphere_fraction || best_count == by_angle.size()) {
    shape.type = CapabilityType::Sphere;
    shape.axis = Vector3::UnitZ();
    shape.half_angle_rad = kPi;
    shape.misclassified = static_cast<std::uint32_t>(dirs.size()) - r;
    return shape;
  }
  shape.type = CapabilityType::Cone;
  shape.axis = axis;
  const double inside = best_count == 0 ? 0.0 : by_angle[best_count - 1].first;
  shape.half_angle_rad = 0.5 * (inside + by_angle[best_count].first);
  shape.misclassified = best_error;
  return shape;
}

CapabilityMap make_capability_map(const ReachabilityMap& map, const SphereOffsets& offsets,
                                  const CapabilityOptions& options) {
  if (map.kind != MapKind::Reachability) {
    throw Error("a capability map needs a reachability map, not an inverse reachability map");
  }
  CapabilityMap out;
  out.resolution_m = map.resolution_m;
  out.metadata = map.metadata;
  out.shapes.reserve(map.spheres.size());
  const std::size_t n = offsets.approach.size();
  std::vector<bool> reachable(n);
  for (const MapSphere& s : map.spheres) {
    std::fill(reachable.begin(), reachable.end(), false);
    bool any = false;
    for (std::uint64_t p = s.first_pose; p < s.first_pose + s.pose_count; ++p) {
      const std::uint32_t k = map.poses[p].sample;
      if (k >= n) {
        throw Error("map pose " + std::to_string(p) + " has sample index " + std::to_string(k) +
                    " but the sampling has " + std::to_string(n) + " samples");
      }
      reachable[k] = true;
      any = true;
    }
    if (!any) {
      continue;
    }
    CapabilityShape shape = fit_capability(offsets.approach, reachable, options);
    shape.centre = s.centre;
    shape.reachability_index = s.reachability_index();
    out.shapes.push_back(shape);
  }
  return out;
}

double original_cone_alpha(double half_angle_rad) noexcept {
  if (half_angle_rad >= kPi / 2.0) {
    return 0.0;
  }
  return kPi / (2.0 * std::tan(std::max(half_angle_rad, 1e-9)));
}

double half_angle_from_alpha(double alpha) noexcept {
  if (alpha <= 0.0) {
    return kPi / 2.0;
  }
  return std::atan(kPi / (2.0 * alpha));
}

}  // namespace reuleaux
