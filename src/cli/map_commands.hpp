// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The `reuleaux map` subcommands, one per file, registered by add_map_command.

#include "commands.hpp"

namespace reuleaux::cli {

void add_map_create(CLI::App& map, Action& run);
void add_map_inverse(CLI::App& map, Action& run);
void add_map_capability(CLI::App& map, Action& run);
void add_map_info(CLI::App& map, Action& run);
void add_map_export(CLI::App& map, Action& run);
void add_map_query(CLI::App& map, Action& run);
void add_map_evaluate(CLI::App& map, Action& run);
void add_map_plot(CLI::App& map, Action& run);

}  // namespace reuleaux::cli
