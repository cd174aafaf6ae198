// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map: reachability, inverse reachability and capability maps.

#include "commands.hpp"
#include "map_commands.hpp"

namespace reuleaux::cli {

void add_map_command(CLI::App& app, Action& run) {
  CLI::App* map = app.add_subcommand(
      "map", "Reachability, inverse reachability and capability maps (HDF5 files)");
  map->require_subcommand(1);
  add_map_create(*map, run);
  add_map_inverse(*map, run);
  add_map_capability(*map, run);
  add_map_info(*map, run);
  add_map_export(*map, run);
  add_map_query(*map, run);
  add_map_evaluate(*map, run);
  add_map_plot(*map, run);
}

}  // namespace reuleaux::cli
