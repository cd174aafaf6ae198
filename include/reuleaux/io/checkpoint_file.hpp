// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Checkpoints of a reachability-map build: the chunks done so far and their results, in an HDF5
/// file (layout in docs/file-format.md), written atomically (io/atomic_file.hpp). A
/// checkpoint carries a fingerprint of everything the results depend on (robot, chain, solver,
/// validity checks, grid, sampling, chunking); it is only resumed into a build with the same
/// fingerprint.

#include "reuleaux/core/map_build.hpp"

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace reuleaux::io {

/// Writes the chunks `done` of `state` (each must be complete) for a chain of `dof` joints.
/// Throws reuleaux::Error naming the file when it cannot be written (an earlier checkpoint under
/// that name is then kept).
void save_checkpoint(const std::filesystem::path& path, const BuildPlan& plan,
                     const BuildState& state, std::span<const std::size_t> done,
                     const std::string& fingerprint, std::size_t dof);

/// Fills `state` (from make_build_state(plan)) with the chunks of the checkpoint, after removing
/// temporary files of `path` left by a checkpoint write that was killed. Throws
/// reuleaux::Error naming the file when it is unreadable, was made for another fingerprint (the
/// message names both), or does not fit the plan.
void load_checkpoint(const std::filesystem::path& path, const BuildPlan& plan, BuildState& state,
                     const std::string& fingerprint, std::size_t dof);

}  // namespace reuleaux::io
