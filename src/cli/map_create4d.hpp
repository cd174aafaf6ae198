// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "map_options.hpp"
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace reuleaux::cli {

/// The options of `map create` that choose and shape a 4-D map.
struct Map4dArgs {
  std::string type = "6d";
  double tilt_step_deg = 5.0;
  double roll_step_deg = 30.0;
  std::uint64_t configurations = 0;
  double per_cell = 8.0;
  std::uint64_t seed = 1;
  std::string refine = "auto";  ///< auto (closed-form solvers), on, off
  /// auto (on with a solver that returns every solution, else off), on, once, off, probe: split
  /// the edge cells the refinement leaves
  std::string split_edges = "auto";
};

void add_map4d_options(CLI::App& app, Map4dArgs& args);

/// Builds the 4-D map described by `build` and `args` and writes it to `output`; the position
/// step is --resolution when given, else the 4-D default. Returns the exit code.
int create_map4d(const MapBuildArgs& build, const Map4dArgs& args, const std::string& output,
                 bool resolution_given);

}  // namespace reuleaux::cli
