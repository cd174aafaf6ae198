// SPDX-License-Identifier: BSD-3-Clause
#include "map_labels.hpp"

#include "reuleaux/plot/colour.hpp"

#include "draw.hpp"

#include <filesystem>

namespace reuleaux::plot::detail {

std::string map_title(const ReachabilityMap& map) {
  const std::string robot = map.metadata.robot_name.empty() ? "" : map.metadata.robot_name + " ";
  return robot +
         (map.kind == MapKind::Reachability ? "reachability map" : "inverse reachability map");
}

std::string map_subtitle(const ReachabilityMap& map, std::string_view map_name) {
  const std::string file =
      map_name.empty() ? "" : std::filesystem::path(map_name).filename().string() + " · ";
  return file + "resolution " + fixed(map.resolution_m, 3) + " m";
}

namespace {

constexpr std::array<const char*, 5> kClassLabels{"D < 20", "20 ≤ D < 40", "40 ≤ D < 60",
                                                  "60 ≤ D < 80", "D ≥ 80"};

}  // namespace

void draw_class_legend(cairo_t* cr, double x, double top,
                       const std::array<std::size_t, 5>& class_counts) {
  set_colour(cr, Rgb{40, 40, 40});
  draw_text(cr, x, top, "reachability D (%)", Align::Start, Align::Start, 13.0, true);
  // Highest class first, as the colour bar puts high D at the top.
  for (std::size_t k = 0; k < class_counts.size(); ++k) {
    const std::size_t c = class_counts.size() - 1 - k;
    draw_swatch(cr, x, top + 24.0 + kLegendStepPx * static_cast<double>(k),
                class_colour(static_cast<ReachabilityClass>(c)),
                std::string(kClassLabels[c]) + "   (" + std::to_string(class_counts[c]) + ")");
  }
}

void draw_colour_bar(cairo_t* cr, double x, double top) {
  constexpr double kWidth = 20.0;
  constexpr double kHeight = 220.0;
  set_colour(cr, Rgb{40, 40, 40});
  draw_text(cr, x, top, "reachability D (%)", Align::Start, Align::Start, 13.0, true);
  const double y0 = top + 24.0;
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0.0, y0 + kHeight, 0.0, y0);
  for (const double d : {0.0, 10.0, 30.0, 50.0, 70.0, 90.0, 100.0}) {
    const Rgb c = continuous_colour(d);
    cairo_pattern_add_color_stop_rgb(gradient, d / 100.0, c.r / 255.0, c.g / 255.0, c.b / 255.0);
  }
  cairo_rectangle(cr, x, y0, kWidth, kHeight);
  cairo_set_source(cr, gradient);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(gradient);
  set_colour(cr, Rgb{40, 40, 40});
  cairo_set_line_width(cr, 0.75);
  cairo_stroke(cr);
  for (int d = 0; d <= 100; d += 20) {
    const double y = y0 + kHeight * (1.0 - d / 100.0);
    cairo_move_to(cr, x + kWidth, y);
    cairo_line_to(cr, x + kWidth + 4.0, y);
    cairo_stroke(cr);
    draw_text(cr, x + kWidth + 8.0, y, std::to_string(d), Align::Start, Align::Centre, 12.0);
  }
}

}  // namespace reuleaux::plot::detail
