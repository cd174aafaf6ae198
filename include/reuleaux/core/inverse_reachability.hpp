// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The inverse reachability map (paper section IV): every reachable tool pose T_base_tool of a
/// forward map, inverted to T_tool_base = T_base_tool^-1, i.e. the chain's base frame expressed in
/// the tool frame. Inverting a map twice gives back the forward map's poses.
///
/// Binning: the inverted positions are binned into cubic voxels of the forward map's resolution
/// on the lattice whose voxel centres are the integer multiples k * res (so the tool frame's
/// origin is a voxel centre), over the bounding box of the data: no fixed extent, nothing is lost
/// (the original tool used a fixed +-2.25 m box). Each pose keeps its own inverted position and
/// orientation (not the voxel centre), as in the original tool. A sphere's N is the forward map's
/// samples per sphere and R the number of inverted poses in the voxel, so D = 100 R / N may exceed
/// 100. Spheres are ordered by voxel (x slowest, z fastest), poses within a sphere in forward-map
/// order; solution counts, manipulability and joint solutions travel with their poses.

#include "reuleaux/core/reachability_map.hpp"

namespace reuleaux {

/// The inverse of `forward` (of kind Reachability). The result has kind InverseReachability and
/// the forward map's metadata; inverting an inverse map gives a map of kind Reachability. Throws
/// reuleaux::Error when the map's resolution is not > 0.
[[nodiscard]] ReachabilityMap invert_map(const ReachabilityMap& forward);

}  // namespace reuleaux
