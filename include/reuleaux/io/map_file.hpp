// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reachability, inverse reachability and capability maps in HDF5 files (layout in
/// docs/file-format.md). Files keep the original Reuleaux layout (/Poses/poses_dataset,
/// /Spheres/sphere_dataset with its Resolution attribute, /Capability/capability_dataset), so
/// the original tool's readers still read them, plus this library's data and metadata in the
/// compressed group /Reuleaux. Files written by the original tool (no /Reuleaux group, float or
/// double poses) are read too.
///
/// Writing is atomic (io/atomic_file.hpp): the file is written under a temporary name beside the
/// target, flushed to disk and renamed onto it only when complete, so the target name never
/// holds a half-written file.

#include "reuleaux/core/capability_map.hpp"
#include "reuleaux/core/map4d.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/io/atomic_file.hpp"  // check_writable

#include <filesystem>

namespace reuleaux::io {

/// Writes `map` to `path`, compressing its data on `threads` threads (0: all cores). Throws
/// reuleaux::Error naming the file when it cannot be written (the target is then left as it was)
/// or when the map is inconsistent (spheres' poses not stored contiguously in sphere order, joint
/// matrices of the wrong size).
void save_map(const ReachabilityMap& map, const std::filesystem::path& path,
              std::size_t threads = 0);

/// Reads a map written by save_map or by the original tool. For original files the sphere of
/// each pose is found by exact match of its float centre with a sphere row, N = round(100 R / RI),
/// the kind is InverseReachability when the file name contains "inv" (any case), and the sample
/// index is recovered when every pose matches one of the 50 original orientations (metadata
/// sampling "reuleaux50"). Throws reuleaux::Error naming the file when it is missing, not HDF5,
/// corrupt, truncated or not a map.
[[nodiscard]] ReachabilityMap load_map(const std::filesystem::path& path);

/// Writes a capability map (atomically and on `threads` threads, as save_map).
void save_capability_map(const CapabilityMap& map, const std::filesystem::path& path,
                         std::size_t threads = 0);

/// Reads a capability map written by save_capability_map or by the original tool (there, the
/// half-angle comes from the cone parameter alpha and the axis from the row's quaternion applied
/// to +x).
[[nodiscard]] CapabilityMap load_capability_map(const std::filesystem::path& path);

/// True when `path` is an HDF5 file holding /Capability/capability_dataset. Throws like load_map
/// when it is not a readable HDF5 file.
[[nodiscard]] bool is_capability_file(const std::filesystem::path& path);

/// Writes a 4-D map (core/map4d.hpp; layout in docs/file-format.md) atomically. Throws
/// reuleaux::Error naming the file when the map is inconsistent or cannot be written.
void save_map4d(const ReachabilityMap4d& map, const std::filesystem::path& path,
                std::size_t threads = 0);

/// Reads a 4-D map written by save_map4d, checking the grid, the symmetry and every cell's mask.
/// Throws reuleaux::Error naming the file when it is not a 4-D map or is inconsistent.
[[nodiscard]] ReachabilityMap4d load_map4d(const std::filesystem::path& path);

/// True when `path` is an HDF5 file holding a 4-D map. Throws like load_map when it is not a
/// readable HDF5 file.
[[nodiscard]] bool is_map4d_file(const std::filesystem::path& path);

}  // namespace reuleaux::io
