// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// `reuleaux place --plot FILE`: the top view of a placement (tasks, union-map density, bases).

#include "reuleaux/analysis/base_placement.hpp"
#include "reuleaux/core/reachability_map.hpp"

#include <filesystem>
#include <string>

namespace reuleaux::cli {

/// Throws reuleaux::Error when `path` is not empty and not a .png or .svg file name: checked
/// before the placement runs.
void check_placement_plot_path(const std::filesystem::path& path);

/// Draws the top view of `result` into `path` (PNG or SVG). The union map's density is that of
/// the placement: built again from `problem`, `irm` and `union_map` (the placement's options,
/// PlacementSetup::union_map_options) with every occupied voxel kept and summed over z; none
/// when `union_map` is null (the user method). The objects of `scene_file` (when not
/// empty) placed in the world frame are drawn as the convex hulls of their outlines seen from
/// above. `title` heads the picture.
void write_placement_plot(const std::filesystem::path& path, const PlacementProblem& problem,
                          const ReachabilityMap& irm, const UnionMapOptions* union_map,
                          const PlacementResult& result, const std::string& scene_file,
                          const std::string& title);

}  // namespace reuleaux::cli
