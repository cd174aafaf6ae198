// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/plot/placement_plot.hpp"

#include "reuleaux/core/error.hpp"

#include "canvas.hpp"
#include "draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace reuleaux::plot {
namespace {

constexpr double kBaseRadiusPx = 8.0;
constexpr double kArrowPx = 30.0;
constexpr double kTaskPx = 7.0;
constexpr Rgb kInk{40, 40, 40};

std::string at(double x, double y) {
  return "(" + detail::fixed(x, 3) + ", " + detail::fixed(y, 3) + ")";
}

void validate(const PlacementPlotData& d) {
  if (d.T_world_tasks.empty()) {
    throw Error("placement picture: there is no task pose to draw");
  }
  for (std::size_t i = 0; i < d.T_world_tasks.size(); ++i) {
    if (!d.T_world_tasks[i].matrix().allFinite()) {
      throw Error("placement picture: task " + std::to_string(i) + " has a non-finite pose");
    }
  }
  if (!d.density.empty() && !(d.cell_m > 0.0 && std::isfinite(d.cell_m))) {
    throw Error("placement picture: density cell edge " + std::to_string(d.cell_m) +
                " m is not a positive number");
  }
  for (std::size_t i = 0; i < d.density.size(); ++i) {
    const DensityCell& c = d.density[i];
    if (!std::isfinite(c.x_m) || !std::isfinite(c.y_m) || !(c.count > 0.0) ||
        !std::isfinite(c.count)) {
      throw Error("placement picture: density cell " + std::to_string(i) + " at " +
                  at(c.x_m, c.y_m) + " has count " + std::to_string(c.count) +
                  " (expected finite coordinates and a positive count)");
    }
  }
  for (const Footprint& o : d.obstacles) {
    if (o.corners_m.size() < 3) {
      throw Error("placement picture: obstacle '" + o.name + "' has " +
                  std::to_string(o.corners_m.size()) + " corners (at least 3 needed)");
    }
    for (const Eigen::Vector2d& c : o.corners_m) {
      if (!c.allFinite()) {
        throw Error("placement picture: obstacle '" + o.name + "' has a non-finite corner");
      }
    }
  }
  for (std::size_t i = 0; i < d.bases.size(); ++i) {
    const PlotBase& b = d.bases[i];
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.yaw_rad)) {
      throw Error("placement picture: base " + std::to_string(i + 1) + " has a non-finite pose");
    }
    if (b.reached > d.T_world_tasks.size()) {
      throw Error("placement picture: base " + std::to_string(i + 1) + " reaches " +
                  std::to_string(b.reached) + " tasks of " +
                  std::to_string(d.T_world_tasks.size()));
    }
  }
}

void fill_diamond(cairo_t* cr, const Eigen::Vector2d& p, double r) {
  cairo_move_to(cr, p.x(), p.y() - r);
  cairo_line_to(cr, p.x() + r, p.y());
  cairo_line_to(cr, p.x(), p.y() + r);
  cairo_line_to(cr, p.x() - r, p.y());
  cairo_close_path(cr);
  cairo_fill_preserve(cr);
  detail::set_colour(cr, kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

// A line from `from` along the unit pixel direction `dir`, `length` long, with an arrowhead.
void draw_arrow(cairo_t* cr, const Eigen::Vector2d& from, const Eigen::Vector2d& dir, double length,
                double width) {
  const Eigen::Vector2d tip = from + length * dir;
  const Eigen::Vector2d side(-dir.y(), dir.x());
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, from.x(), from.y());
  cairo_line_to(cr, tip.x() - 6.0 * dir.x(), tip.y() - 6.0 * dir.y());
  cairo_stroke(cr);
  const Eigen::Vector2d a = tip - 8.0 * dir + 4.0 * side;
  const Eigen::Vector2d b = tip - 8.0 * dir - 4.0 * side;
  cairo_move_to(cr, tip.x(), tip.y());
  cairo_line_to(cr, a.x(), a.y());
  cairo_line_to(cr, b.x(), b.y());
  cairo_close_path(cr);
  cairo_fill(cr);
}

// The current path as an obstacle: lightened inside, dashed dark outline.
void fill_obstacle(cairo_t* cr) {
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.55);
  cairo_fill_preserve(cr);
  detail::set_colour(cr, kInk);
  cairo_set_line_width(cr, 2.0);
  const std::array<double, 2> dash{6.0, 3.0};
  cairo_set_dash(cr, dash.data(), static_cast<int>(dash.size()), 0.0);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void draw_density_bar(cairo_t* cr, double x, double y, double max_count) {
  constexpr double kWidth = 20.0;
  constexpr double kHeight = 110.0;
  detail::set_colour(cr, kInk);
  detail::draw_text(cr, x, y, "candidate bases per cell", detail::Align::Start,
                    detail::Align::Start, 12.5);
  const double y0 = y + 22.0;
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0.0, y0 + kHeight, 0.0, y0);
  for (const double t : {0.0, 1.0}) {
    const Rgb c = density_colour(t);
    cairo_pattern_add_color_stop_rgb(gradient, t, c.r / 255.0, c.g / 255.0, c.b / 255.0);
  }
  cairo_rectangle(cr, x, y0, kWidth, kHeight);
  cairo_set_source(cr, gradient);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(gradient);
  detail::set_colour(cr, kInk);
  cairo_set_line_width(cr, 0.75);
  cairo_stroke(cr);
  detail::draw_text(cr, x + kWidth + 8.0, y0, detail::fixed(max_count, 0), detail::Align::Start,
                    detail::Align::Centre, 12.0);
  detail::draw_text(cr, x + kWidth + 8.0, y0 + kHeight, "0", detail::Align::Start,
                    detail::Align::Centre, 12.0);
}

}  // namespace

Rgb base_colour(std::size_t reached, std::size_t task_count) noexcept {
  if (reached > 0 && reached >= task_count) {
    return {40, 170, 60};
  }
  return reached > 0 ? Rgb{240, 150, 30} : Rgb{210, 40, 40};
}

Rgb task_colour() noexcept { return {200, 30, 200}; }

PlotFrame placement_frame(const PlacementPlotData& data, const PictureSize& size) {
  validate(data);
  double x_lo = std::numeric_limits<double>::infinity();
  double x_hi = -x_lo;
  double y_lo = x_lo;
  double y_hi = x_hi;
  const auto grow = [&](double x, double y, double r) {
    x_lo = std::min(x_lo, x - r);
    x_hi = std::max(x_hi, x + r);
    y_lo = std::min(y_lo, y - r);
    y_hi = std::max(y_hi, y + r);
  };
  for (const Pose& T : data.T_world_tasks) {
    grow(T.translation().x(), T.translation().y(), 0.0);
  }
  for (const DensityCell& c : data.density) {
    grow(c.x_m, c.y_m, 0.5 * data.cell_m);
  }
  for (const PlotBase& b : data.bases) {
    grow(b.x_m, b.y_m, 0.0);
  }
  for (const Footprint& o : data.obstacles) {
    for (const Eigen::Vector2d& c : o.corners_m) {
      grow(c.x(), c.y(), 0.0);
    }
  }
  // Room around the outermost items for the markers and arrows; at least 0.5 m shown.
  const double margin = std::max({0.08 * std::max(x_hi - x_lo, y_hi - y_lo), 0.1,
                                  0.25 - 0.5 * (x_hi - x_lo), 0.25 - 0.5 * (y_hi - y_lo)});
  return detail::make_frame(x_lo - margin, x_hi + margin, y_lo - margin, y_hi + margin, size,
                            detail::Margins{}, true);
}

void plot_placement(const PlacementPlotData& data, const PictureSize& size,
                    const std::filesystem::path& path) {
  (void)picture_format(path);
  const PlotFrame frame = placement_frame(data, size);
  detail::Canvas canvas(path, size);
  cairo_t* cr = canvas.cr();
  const bool snap = canvas.format() == PictureFormat::Png;
  constexpr int kTicks = 8;
  detail::draw_plot_background(cr, frame, kTicks, kTicks);

  double max_count = 0.0;
  for (const DensityCell& c : data.density) {
    max_count = std::max(max_count, c.count);
  }
  const double h = 0.5 * data.cell_m;
  for (const DensityCell& c : data.density) {
    detail::fill_data_rect(cr, frame, c.x_m - h, c.y_m - h, c.x_m + h, c.y_m + h,
                           density_colour(c.count / max_count), snap);
  }

  for (const Footprint& o : data.obstacles) {
    Eigen::Vector2d top_left(std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity());
    for (const Eigen::Vector2d& c : o.corners_m) {
      const Eigen::Vector2d p = frame.to_pixel(c.x(), c.y());
      cairo_line_to(cr, p.x(), p.y());
      top_left = top_left.cwiseMin(p);
    }
    cairo_close_path(cr);
    fill_obstacle(cr);
    detail::set_colour(cr, kInk);
    detail::draw_text(cr, top_left.x() + 4.0, top_left.y() + 4.0, o.name, detail::Align::Start,
                      detail::Align::Start, 12.0);
  }

  for (const Pose& T : data.T_world_tasks) {
    const Eigen::Vector2d p = frame.to_pixel(T.translation().x(), T.translation().y());
    // The tool's approach (z) axis seen from above, when it is not vertical.
    const Eigen::Vector3d z = T.linear().col(2);
    const Eigen::Vector2d dir(z.x(), -z.y());
    if (dir.norm() > 0.2) {
      detail::set_colour(cr, task_colour());
      draw_arrow(cr, p + (kTaskPx + 1.0) * dir.normalized(), dir.normalized(),
                 0.8 * kArrowPx * dir.norm(), 1.5);
    }
    detail::set_colour(cr, task_colour());
    fill_diamond(cr, p, kTaskPx);
  }

  const std::size_t n_tasks = data.T_world_tasks.size();
  for (std::size_t k = data.bases.size(); k-- > 0;) {  // the best base drawn last, on top
    const PlotBase& b = data.bases[k];
    const Eigen::Vector2d p = frame.to_pixel(b.x_m, b.y_m);
    const Eigen::Vector2d dir(std::cos(b.yaw_rad), -std::sin(b.yaw_rad));
    detail::set_colour(cr, kInk);
    draw_arrow(cr, p + kBaseRadiusPx * dir, dir, kArrowPx, 2.0);
    cairo_arc(cr, p.x(), p.y(), kBaseRadiusPx, 0.0, 2.0 * std::numbers::pi);
    detail::set_colour(cr, base_colour(b.reached, n_tasks));
    cairo_fill_preserve(cr);
    detail::set_colour(cr, kInk);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    // The rank beside the disc, on the side away from the heading arrow.
    const Eigen::Vector2d label = p - (kBaseRadiusPx + 9.0) * dir;
    detail::draw_text(cr, label.x(), label.y(), std::to_string(k + 1), detail::Align::Centre,
                      detail::Align::Centre, 13.0, true);
  }

  detail::draw_axes(cr, frame, "world x (m)", "world y (m)", kTicks, kTicks);
  std::string subtitle =
      std::to_string(n_tasks) + " task poses · " + std::to_string(data.bases.size()) + " bases";
  if (!data.bases.empty()) {
    subtitle += " · best reaches " + std::to_string(data.bases.front().reached) + " of " +
                std::to_string(n_tasks);
  }
  if (!data.density.empty()) {
    subtitle += " · union map cells " + detail::fixed(data.cell_m, 3) + " m";
  }
  detail::draw_title(cr, size, data.title, subtitle);

  // Legend.
  const double x = frame.right_px + 30.0;
  double y = frame.top_px;
  detail::set_colour(cr, task_colour());
  fill_diamond(cr, {x + 7.0, y + 7.0}, kTaskPx);
  detail::draw_text(cr, x + 22.0, y + 7.0, "task pose", detail::Align::Start, detail::Align::Centre,
                    12.5);
  y += detail::kLegendStepPx;
  detail::draw_swatch(cr, x, y, base_colour(n_tasks, n_tasks), "base: all tasks reached");
  y += detail::kLegendStepPx;
  if (n_tasks > 1) {
    detail::draw_swatch(cr, x, y, base_colour(1, n_tasks), "base: some tasks");
    y += detail::kLegendStepPx;
  }
  detail::draw_swatch(cr, x, y, base_colour(0, n_tasks), "base: no task");
  y += detail::kLegendStepPx;
  if (!data.obstacles.empty()) {
    cairo_rectangle(cr, x, y, 14.0, 14.0);
    fill_obstacle(cr);
    detail::set_colour(cr, kInk);
    detail::draw_text(cr, x + 22.0, y + 7.0, "obstacle (scene)", detail::Align::Start,
                      detail::Align::Centre, 12.5);
    y += detail::kLegendStepPx;
  }
  detail::set_colour(cr, kInk);
  detail::draw_text(cr, x, y, "arrow: base heading (x axis)", detail::Align::Start,
                    detail::Align::Start, 11.5);
  y += detail::kLegendStepPx + 10.0;
  if (!data.density.empty()) {
    draw_density_bar(cr, x, y, max_count);
  }
  canvas.finish();
}

}  // namespace reuleaux::plot
