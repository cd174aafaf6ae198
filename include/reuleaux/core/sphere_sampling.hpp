// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Deterministic tool poses on the sphere around a voxel centre (paper section III-B).
///
/// A scheme yields `sample_count()` offsets: pose k of a voxel with centre c is the tool frame
/// with rotation `rotation[k]` at position c + radius * direction[k], where direction[k] is a unit
/// vector from the centre to the sphere point. The offsets do not depend on the voxel, so they are
/// computed once and each pose costs one vector addition.
///
/// Schemes:
/// - Reuleaux50, the original tool's 50 poses, for comparability: sample k = 5 a + p for azimuth
///   phi = a * 36 deg (a = 0..9) and polar angle theta = p * 36 deg (p = 0..4; theta = 180 deg is
///   never sampled, theta = 0 appears 10 times with different yaw). Direction
///   (cos phi sin theta, sin phi sin theta, cos theta); rotation RPY(0, pi/2 + theta, phi) =
///   Rz(phi) Ry(pi/2 + theta), whose x-axis points at the centre.
/// - Fibonacci: N near-uniform points of the golden-angle (Fibonacci) spiral, point i at height
///   z_i = 1 - (2 i + 1) / N and azimuth phi_i = i * pi (3 - sqrt 5). The frame's z-axis points at
///   the centre (as in the paper), its x-axis along the azimuth tangent (-sin phi, cos phi, 0),
///   y = z x x. With K rotations, every point carries K frames turned about their z-axis by
///   2 pi j / K (j = 0..K-1): sample k = K i + j.

#include "reuleaux/core/types.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux {

enum class SamplingScheme { Reuleaux50, Fibonacci };

struct SphereSampling {
  SamplingScheme scheme = SamplingScheme::Reuleaux50;
  std::size_t points = 50;    ///< Fibonacci: points on the sphere (>= 1)
  std::size_t rotations = 1;  ///< Fibonacci: frames per point about its z-axis (>= 1)
};

/// Poses per sphere: 50 for Reuleaux50, points * rotations for Fibonacci.
[[nodiscard]] std::size_t sample_count(const SphereSampling& sampling) noexcept;

/// Parses "reuleaux50", "fibonacci:N" or "fibonacci:N,rotations=K". Throws reuleaux::Error
/// naming the text when it is not one of these or N, K are not integers >= 1 (N <= 100000,
/// K <= 360).
[[nodiscard]] SphereSampling parse_sampling(std::string_view text);

/// Throws reuleaux::Error when a Fibonacci scheme's counts are outside parse_sampling's ranges.
void validate_sampling(const SphereSampling& sampling);

/// The canonical text of a scheme, accepted by parse_sampling: "reuleaux50" or
/// "fibonacci:N,rotations=K".
[[nodiscard]] std::string to_string(const SphereSampling& sampling);

/// The per-sphere offsets of a scheme (see the file comment).
struct SphereOffsets {
  std::vector<Vector3> direction;               ///< unit vectors, centre -> sphere point
  std::vector<Eigen::Matrix3d> rotation;        ///< tool orientation of each sample
  std::vector<Eigen::Quaterniond> orientation;  ///< the same as unit quaternions (w >= 0)
  /// Approach direction of each sample (the axis pointing at the centre: x for Reuleaux50, z for
  /// Fibonacci) = -direction.
  std::vector<Vector3> approach;
};

/// Offsets of `sampling`. Throws reuleaux::Error for counts outside parse_sampling's ranges.
[[nodiscard]] SphereOffsets sphere_offsets(const SphereSampling& sampling);

/// The sampled pose k on the sphere of radius `radius_m` (m) around `centre`.
[[nodiscard]] Pose sample_pose(const SphereOffsets& offsets, std::size_t k, const Vector3& centre,
                               double radius_m) noexcept;

}  // namespace reuleaux
