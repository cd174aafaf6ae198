// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Titles and legends of the map pictures (slice and histogram).

#include "reuleaux/core/reachability_map.hpp"

#include <cairo.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace reuleaux::plot::detail {

/// "ur5_like reachability map" (or "inverse reachability map"; "map" when unnamed).
[[nodiscard]] std::string map_title(const ReachabilityMap& map);

/// "FILE · resolution 0.1 m" (without the file when `map_name` is empty).
[[nodiscard]] std::string map_subtitle(const ReachabilityMap& map, std::string_view map_name);

/// The five class swatches with their D ranges and counts, heading at (x, top).
void draw_class_legend(cairo_t* cr, double x, double top,
                       const std::array<std::size_t, 5>& class_counts);

/// The continuous D scale as a vertical bar from 0 (bottom) to 100 (top), heading at (x, top).
void draw_colour_bar(cairo_t* cr, double x, double top);

}  // namespace reuleaux::plot::detail
