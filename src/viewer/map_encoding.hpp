// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Maps as compact binary for the browser (GET /api/map/N): a 16-byte header, then one row of
/// little-endian float32 per item.
///
///     bytes 0..3   "RXMP"
///     uint32       format version (1)
///     uint32       item count
///     uint32       floats per item: 4 for spheres (x y z D), 8 for capability shapes
///                  (x y z D axis_x axis_y axis_z half_angle); m, percent, rad
///
/// Positions are in the map's frame (the chain base for forward and capability maps, the tool
/// for inverse maps, the world for union maps).

#include "reuleaux/core/capability_map.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/core/union_map.hpp"

#include <cstdint>
#include <string>

namespace reuleaux::viewer {

inline constexpr std::uint32_t kMapFormatVersion = 1;
inline constexpr std::uint32_t kSphereFloats = 4;
inline constexpr std::uint32_t kCapabilityFloats = 8;

/// Spheres of a reachability or inverse reachability map.
[[nodiscard]] std::string encode_spheres(const ReachabilityMap& map);

/// Voxels of a union map as spheres, D = their place-base index (world frame).
[[nodiscard]] std::string encode_union(const UnionMap& map);

/// Shapes of a capability map.
[[nodiscard]] std::string encode_capability(const CapabilityMap& map);

}  // namespace reuleaux::viewer
