// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/voxel_grid.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace reuleaux {
namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_resolution(double resolution_m) {
  if (!std::isfinite(resolution_m) || resolution_m <= 0.0) {
    throw Error("voxel resolution must be > 0, got " + format_number(resolution_m));
  }
}

std::int32_t checked_dim(double count, const char* what) {
  if (!(count >= 1.0) || count > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    throw Error(std::string("voxel grid: ") + what + " gives " + format_number(count) +
                " voxels per axis (expected 1 to 2^31 - 1)");
  }
  return static_cast<std::int32_t>(count);
}

}  // namespace

VoxelGrid::VoxelGrid(const Vector3& origin, double resolution_m, const VoxelIndex& dims)
    : origin_(origin), resolution_(resolution_m), dims_(dims), size_(0) {
  check_resolution(resolution_m);
  if (!origin.allFinite()) {
    throw Error("voxel grid origin must be finite");
  }
  double total = 1.0;
  for (const std::int32_t d : dims) {
    if (d < 1) {
      throw Error("voxel grid dimensions must be >= 1, got " + std::to_string(d));
    }
    total *= static_cast<double>(d);
  }
  if (total > static_cast<double>(std::numeric_limits<std::uint32_t>::max())) {
    throw Error("voxel grid of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                " x " + std::to_string(dims[2]) + " voxels is too large (more than 2^32 - 1)");
  }
  size_ = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
          static_cast<std::size_t>(dims[2]);
}

VoxelGrid VoxelGrid::centred_cube(const Vector3& centre, double half_width_m, double resolution_m) {
  check_resolution(resolution_m);
  if (!std::isfinite(half_width_m) || half_width_m <= 0.0) {
    throw Error("workspace radius must be > 0, got " + format_number(half_width_m));
  }
  // Centres k * res with |k res| <= half width; the small slack keeps e.g. 1.0 / 0.08 = 12.5
  // and 0.24 / 0.08 = 3 (rounding to 2.9999999) on the intended side.
  const double k_max = std::floor(half_width_m / resolution_m + 1e-9);
  const std::int32_t n = checked_dim(2.0 * k_max + 1.0, "the radius and resolution");
  const Vector3 origin = centre - Vector3::Constant((k_max + 0.5) * resolution_m);
  return VoxelGrid(origin, resolution_m, {n, n, n});
}

VoxelGrid VoxelGrid::lattice(double lo_m, double hi_m, double resolution_m) {
  check_resolution(resolution_m);
  if (!std::isfinite(lo_m) || !std::isfinite(hi_m) || hi_m < lo_m) {
    throw Error("lattice bounds must be finite with lo <= hi, got [" + format_number(lo_m) + ", " +
                format_number(hi_m) + "]");
  }
  const double k_max = std::floor((hi_m - lo_m) / resolution_m + 1e-9);
  const std::int32_t n = checked_dim(k_max + 1.0, "the lattice bounds and resolution");
  const Vector3 origin = Vector3::Constant(lo_m - 0.5 * resolution_m);
  return VoxelGrid(origin, resolution_m, {n, n, n});
}

bool VoxelGrid::contains(const VoxelIndex& v) const noexcept {
  return v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < dims_[0] && v[1] < dims_[1] &&
         v[2] < dims_[2];
}

std::size_t VoxelGrid::linear(const VoxelIndex& v) const noexcept {
  assert(contains(v));
  return (static_cast<std::size_t>(v[0]) * static_cast<std::size_t>(dims_[1]) +
          static_cast<std::size_t>(v[1])) *
             static_cast<std::size_t>(dims_[2]) +
         static_cast<std::size_t>(v[2]);
}

VoxelIndex VoxelGrid::unlinear(std::size_t n) const noexcept {
  assert(n < size_);
  const auto nz = static_cast<std::size_t>(dims_[2]);
  const auto ny = static_cast<std::size_t>(dims_[1]);
  return {static_cast<std::int32_t>(n / (ny * nz)), static_cast<std::int32_t>((n / nz) % ny),
          static_cast<std::int32_t>(n % nz)};
}

Vector3 VoxelGrid::centre(const VoxelIndex& v) const noexcept {
  return {origin_.x() + (static_cast<double>(v[0]) + 0.5) * resolution_,
          origin_.y() + (static_cast<double>(v[1]) + 0.5) * resolution_,
          origin_.z() + (static_cast<double>(v[2]) + 0.5) * resolution_};
}

VoxelIndex VoxelGrid::voxel_of(const Vector3& p) const noexcept {
  VoxelIndex v{};
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor((p[a] - origin_[a]) / resolution_);
    // Clamp far-away points into the int32 range; they are outside the grid either way.
    constexpr double kLimit = 2.0e9;
    v[static_cast<std::size_t>(a)] =
        static_cast<std::int32_t>(std::isnan(f) ? -kLimit : std::clamp(f, -kLimit, kLimit));
  }
  return v;
}

std::optional<std::size_t> VoxelGrid::find(const Vector3& p) const noexcept {
  const VoxelIndex v = voxel_of(p);
  if (!contains(v)) {
    return std::nullopt;
  }
  return linear(v);
}

std::vector<std::size_t> region_voxels(const VoxelGrid& grid, RegionShape shape,
                                       const Vector3& centre, double radius_m) {
  std::vector<std::size_t> out;
  if (shape == RegionShape::Cube) {
    out.resize(grid.size());
    for (std::size_t n = 0; n < grid.size(); ++n) {
      out[n] = n;
    }
    return out;
  }
  if (!std::isfinite(radius_m) || radius_m <= 0.0) {
    throw Error("workspace radius must be > 0, got " + format_number(radius_m));
  }
  const double r2 = (radius_m + 1e-9) * (radius_m + 1e-9);
  for (std::size_t n = 0; n < grid.size(); ++n) {
    if ((grid.centre(grid.unlinear(n)) - centre).squaredNorm() <= r2) {
      out.push_back(n);
    }
  }
  return out;
}

VoxelGrid grid_of_centres(const std::vector<Vector3>& centres, double resolution_m) {
  check_resolution(resolution_m);
  if (centres.empty()) {
    throw Error("cannot build a voxel grid around no centres");
  }
  Vector3 lo = centres.front();
  Vector3 hi = centres.front();
  for (const Vector3& c : centres) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  VoxelIndex dims{};
  for (int a = 0; a < 3; ++a) {
    dims[static_cast<std::size_t>(a)] =
        checked_dim(std::round((hi[a] - lo[a]) / resolution_m) + 1.0, "the map's centres");
  }
  return VoxelGrid(lo - Vector3::Constant(0.5 * resolution_m), resolution_m, dims);
}

}  // namespace reuleaux
