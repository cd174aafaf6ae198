// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Drawing pieces shared by the pictures: the frame of a plot area, axes with ticks, text,
// cells, legend entries.

#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/picture.hpp"

#include <cairo.h>

#include <string>
#include <vector>

namespace reuleaux::plot::detail {

/// Space around the plot area, px.
struct Margins {
  double left = 75.0;
  double top = 62.0;
  double right = 200.0;
  double bottom = 55.0;
};

/// The frame showing [u_min, u_max] x [v_min, v_max] in the picture minus the margins. With
/// `equal_scales` both axes get the same pixels per unit and the data is centred in the area.
[[nodiscard]] PlotFrame make_frame(double u_min, double u_max, double v_min, double v_max,
                                   const PictureSize& size, const Margins& margins,
                                   bool equal_scales);

/// Tick values: multiples of 1, 2 or 5 x 10^k in [lo, hi], about `target` of them.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int target);

/// `value` with `decimals` digits after the point.
[[nodiscard]] std::string fixed(double value, int decimals);

/// A tick label with as many decimals as the tick step needs.
[[nodiscard]] std::string tick_label(double value, double step);

void set_colour(cairo_t* cr, const Rgb& c);

enum class Align { Start, Centre, End };

/// Text at (x, y): horizontally aligned by `h`, vertically by `v` (Start = top), size in px.
void draw_text(cairo_t* cr, double x, double y, const std::string& text, Align h, Align v,
               double size_px, bool bold = false);

/// The plot area's background and grid lines at the ticks (drawn before the data).
void draw_plot_background(cairo_t* cr, const PlotFrame& frame, int u_ticks, int v_ticks);

/// The plot area's border, the ticks and their labels, and the axis names (after the data).
void draw_axes(cairo_t* cr, const PlotFrame& frame, const std::string& u_name,
               const std::string& v_name, int u_ticks, int v_ticks);

/// A title line (bold) and a second line below it, centred over the picture.
void draw_title(cairo_t* cr, const PictureSize& size, const std::string& title,
                const std::string& subtitle);

/// A filled rectangle from data corner (u0, v0) to (u1, v1). With `snap` its edges are rounded
/// to whole pixels, so that neighbouring cells share edges without seams and every pixel of a
/// cell has exactly its colour.
void fill_data_rect(cairo_t* cr, const PlotFrame& frame, double u0, double v0, double u1, double v1,
                    const Rgb& colour, bool snap);

/// A legend entry: a square swatch of `colour` with its top-left corner at (x, y) and a label
/// to its right.
void draw_swatch(cairo_t* cr, double x, double y, const Rgb& colour, const std::string& label);

/// Vertical distance between legend entries, px.
inline constexpr double kLegendStepPx = 24.0;

}  // namespace reuleaux::plot::detail
