// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Capability maps (Zacharias et al. 2007; the original tool's capability map): for each voxel of
/// a reachability map, the set of directions from which the tool can approach the voxel centre,
/// summarised by a cone (axis, opening half-angle) or, when almost every direction is reachable,
/// a sphere.
///
/// Fit: the sampled approach directions of a voxel (the axis of each sampled frame that points at
/// the centre) are grouped into distinct directions; a direction is reachable when any sample
/// along it is. The cone axis is the normalised mean of the reachable directions (the principal
/// eigenvector of their scatter matrix when the mean nearly vanishes). The half-angle is chosen to
/// minimise the misclassified directions (reachable outside + unreachable inside); among equally
/// good angles the smallest, placed midway between the last included and the first excluded
/// direction. A voxel becomes a sphere when its reachable fraction of directions is at least
/// `sphere_fraction`, or when the best cone includes every direction.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/sphere_sampling.hpp"

#include <cstdint>
#include <vector>

namespace reuleaux {

/// Shape types, numbered as in the original file format.
enum class CapabilityType : std::uint8_t { Cone = 1, Sphere = 2 };

struct CapabilityShape {
  Vector3 centre = Vector3::Zero();  ///< voxel centre (m)
  CapabilityType type = CapabilityType::Sphere;
  Vector3 axis = Vector3::UnitZ();  ///< unit cone axis (approach direction); sphere: +z
  double half_angle_rad = 0.0;      ///< cone opening half-angle; sphere: pi
  double reachability_index = 0.0;  ///< D of the voxel (percent)
  std::uint32_t directions = 0;     ///< distinct sampled directions
  std::uint32_t reachable_directions = 0;
  std::uint32_t misclassified = 0;  ///< directions the shape gets wrong
};

struct CapabilityOptions {
  double sphere_fraction = 0.9;  ///< reachable fraction of directions at which a voxel is a sphere
};

struct CapabilityMap {
  double resolution_m = 0.0;
  std::vector<CapabilityShape> shapes;
  MapMetadata metadata;
};

/// The shape of one voxel from its sampled approach directions (unit vectors) and whether each
/// is reachable (same length). Precondition: at least one reachable direction (asserted).
[[nodiscard]] CapabilityShape fit_capability(const std::vector<Vector3>& approach,
                                             const std::vector<bool>& reachable,
                                             const CapabilityOptions& options = {});

/// One shape per sphere of `map` (a forward map whose poses carry their sample indices into
/// `offsets`, the offsets of the map's sampling). Throws reuleaux::Error when the map is an
/// inverse map or a sample index is out of range.
[[nodiscard]] CapabilityMap make_capability_map(const ReachabilityMap& map,
                                                const SphereOffsets& offsets,
                                                const CapabilityOptions& options = {});

/// The original format's cone parameter alpha for a half-angle: its cones spread pi / (2 alpha)
/// per unit length, so alpha = pi / (2 tan(half_angle)); 0 for half-angles >= pi/2.
[[nodiscard]] double original_cone_alpha(double half_angle_rad) noexcept;

/// Inverse of original_cone_alpha (pi/2 for alpha <= 0).
[[nodiscard]] double half_angle_from_alpha(double alpha) noexcept;

}  // namespace reuleaux
