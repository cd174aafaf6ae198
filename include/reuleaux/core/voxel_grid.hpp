// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A regular grid of cubic voxels (paper section III-A: workspace voxelization).
///
/// Convention: `origin` is the minimum corner of voxel (0, 0, 0) and voxel (i, j, k) spans
/// [origin + (i, j, k) res, origin + (i + 1, j + 1, k + 1) res). Its centre is
///   centre(i, j, k) = origin + ((i, j, k) + 0.5) * res,
/// computed by exactly that expression, so every caller gets bit-identical centres. A point p lies
/// in voxel floor((p - origin) / res) (half-open cells: a point on a face belongs to the voxel
/// above it). Since a centre sits half a voxel from every face, voxel_of(centre(v)) == v always
/// holds.

#include "reuleaux/core/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace reuleaux {

/// Integer voxel coordinates (i, j, k) along x, y, z.
using VoxelIndex = std::array<std::int32_t, 3>;

class VoxelGrid {
 public:
  /// A grid of dims[0] x dims[1] x dims[2] voxels of edge `resolution_m` (m) whose minimum corner
  /// is `origin` (m). Throws reuleaux::Error when the resolution is not a finite number > 0, a
  /// dimension is < 1, or the voxel count exceeds 2^32 - 1.
  VoxelGrid(const Vector3& origin, double resolution_m, const VoxelIndex& dims);

  /// The grid whose voxel centres are the integer multiples k * res (k integer) with
  /// |k res| <= half_width_m on each axis, i.e. a cube centred on `centre` (the chain's base
  /// frame origin when `centre` is zero) that always has a voxel centred exactly there. Throws
  /// reuleaux::Error for a resolution or half-width that is not finite and > 0.
  [[nodiscard]] static VoxelGrid centred_cube(const Vector3& centre, double half_width_m,
                                              double resolution_m);

  /// The original Reuleaux lattice: centres at lo + k * res on each axis for every k >= 0 with
  /// lo + k res <= hi (up to 1e-9 m of rounding), e.g. lo = -1.5, hi = 1.5, res = 0.08 gives
  /// 38 centres per axis (54,872 voxels).
  [[nodiscard]] static VoxelGrid lattice(double lo_m, double hi_m, double resolution_m);

  [[nodiscard]] const Vector3& origin() const noexcept { return origin_; }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const VoxelIndex& dims() const noexcept { return dims_; }
  /// Number of voxels, dims[0] * dims[1] * dims[2].
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

  /// True when every coordinate is within [0, dims).
  [[nodiscard]] bool contains(const VoxelIndex& v) const noexcept;
  /// Row-major linear index (x slowest, z fastest). Precondition: contains(v) (asserted).
  [[nodiscard]] std::size_t linear(const VoxelIndex& v) const noexcept;
  /// Inverse of linear(). Precondition: n < size() (asserted).
  [[nodiscard]] VoxelIndex unlinear(std::size_t n) const noexcept;
  /// origin + (v + 0.5) * resolution (any v, also outside the grid).
  [[nodiscard]] Vector3 centre(const VoxelIndex& v) const noexcept;
  /// The voxel containing p (possibly outside the grid). O(1).
  [[nodiscard]] VoxelIndex voxel_of(const Vector3& p) const noexcept;
  /// Linear index of the voxel containing p, or nothing when p is outside the grid. O(1).
  [[nodiscard]] std::optional<std::size_t> find(const Vector3& p) const noexcept;

 private:
  Vector3 origin_;
  double resolution_;
  VoxelIndex dims_;
  std::size_t size_;
};

/// Which voxels of a grid to sample.
enum class RegionShape {
  Cube,  ///< every voxel of the grid
  Ball,  ///< voxels whose centre is within `radius_m` of `centre`
};

/// Linear indices (increasing) of the voxels of `grid` in the region: all of them for a cube,
/// those whose centre c has |c - centre| <= radius_m (+1e-9 m) for a ball.
[[nodiscard]] std::vector<std::size_t> region_voxels(const VoxelGrid& grid, RegionShape shape,
                                                     const Vector3& centre, double radius_m);

/// The grid of the same resolution that contains `centres` (points on a lattice of that
/// resolution, such as the sphere centres of a map): its origin is the smallest centre minus half a
/// voxel on each axis. Throws reuleaux::Error when `centres` is empty or the resolution is bad.
[[nodiscard]] VoxelGrid grid_of_centres(const std::vector<Vector3>& centres, double resolution_m);

}  // namespace reuleaux
