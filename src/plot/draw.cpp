// SPDX-License-Identifier: BSD-3-Clause
#include "draw.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace reuleaux::plot::detail {

PlotFrame make_frame(double u_min, double u_max, double v_min, double v_max,
                     const PictureSize& size, const Margins& margins, bool equal_scales) {
  PlotFrame f;
  f.u_min = u_min;
  f.u_max = u_max;
  f.v_min = v_min;
  f.v_max = v_max;
  const double area_w = std::max(1.0, size.width_px - margins.left - margins.right);
  const double area_h = std::max(1.0, size.height_px - margins.top - margins.bottom);
  const double du = std::max(u_max - u_min, 1e-12);
  const double dv = std::max(v_max - v_min, 1e-12);
  f.u_scale = area_w / du;
  f.v_scale = area_h / dv;
  double w = area_w;
  double h = area_h;
  if (equal_scales) {
    const double s = std::min(f.u_scale, f.v_scale);
    f.u_scale = s;
    f.v_scale = s;
    w = s * du;
    h = s * dv;
  }
  f.left_px = margins.left + 0.5 * (area_w - w);
  f.right_px = f.left_px + w;
  f.top_px = margins.top + 0.5 * (area_h - h);
  f.bottom_px = f.top_px + h;
  return f;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || target < 1) {
    return ticks;
  }
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) {
      break;
    }
  }
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step; k += 1.0) {
    const double t = k * step;
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string fixed(double value, int decimals) {
  std::array<char, 48> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
  return buffer.data();
}

std::string tick_label(double value, double step) {
  return fixed(value, step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

void set_colour(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
}

void draw_text(cairo_t* cr, double x, double y, const std::string& text, Align h, Align v,
               double size_px, bool bold) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  double left = x;
  if (h == Align::Centre) {
    left = x - 0.5 * e.x_advance;
  } else if (h == Align::End) {
    left = x - e.x_advance;
  }
  // Vertical placement by the font's cap height, so that labels of one row line up whatever
  // their letters.
  const double cap = 0.72 * size_px;
  double baseline = y + cap;
  if (v == Align::Centre) {
    baseline = y + 0.5 * cap;
  } else if (v == Align::End) {
    baseline = y;
  }
  cairo_move_to(cr, left, baseline);
  cairo_show_text(cr, text.c_str());
}

namespace {

constexpr Rgb kAreaColour{244, 244, 246};
constexpr Rgb kGridColour{255, 255, 255};
constexpr Rgb kInkColour{40, 40, 40};

std::vector<double> ticks_of(double lo, double hi, int target, double& step) {
  std::vector<double> t = nice_ticks(lo, hi, target);
  step = t.size() > 1 ? t[1] - t[0] : 1.0;
  return t;
}

}  // namespace

void draw_plot_background(cairo_t* cr, const PlotFrame& f, int u_ticks, int v_ticks) {
  set_colour(cr, kAreaColour);
  cairo_rectangle(cr, f.left_px, f.top_px, f.right_px - f.left_px, f.bottom_px - f.top_px);
  cairo_fill(cr);
  set_colour(cr, kGridColour);
  cairo_set_line_width(cr, 1.0);
  double step = 1.0;
  for (const double u : ticks_of(f.u_min, f.u_max, u_ticks, step)) {
    const double x = std::round(f.to_pixel(u, f.v_min).x()) + 0.5;
    cairo_move_to(cr, x, f.top_px);
    cairo_line_to(cr, x, f.bottom_px);
  }
  for (const double v : ticks_of(f.v_min, f.v_max, v_ticks, step)) {
    const double y = std::round(f.to_pixel(f.u_min, v).y()) + 0.5;
    cairo_move_to(cr, f.left_px, y);
    cairo_line_to(cr, f.right_px, y);
  }
  cairo_stroke(cr);
}

void draw_axes(cairo_t* cr, const PlotFrame& f, const std::string& u_name,
               const std::string& v_name, int u_ticks, int v_ticks) {
  set_colour(cr, kInkColour);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, std::round(f.left_px) - 0.5, std::round(f.top_px) - 0.5,
                  std::round(f.right_px) - std::round(f.left_px) + 1.0,
                  std::round(f.bottom_px) - std::round(f.top_px) + 1.0);
  cairo_stroke(cr);
  constexpr double kTick = 5.0;
  constexpr double kFont = 12.0;
  double step = 1.0;
  for (const double u : ticks_of(f.u_min, f.u_max, u_ticks, step)) {
    const double x = std::round(f.to_pixel(u, f.v_min).x()) + 0.5;
    cairo_move_to(cr, x, f.bottom_px + 0.5);
    cairo_line_to(cr, x, f.bottom_px + 0.5 + kTick);
    cairo_stroke(cr);
    draw_text(cr, x, f.bottom_px + kTick + 4.0, tick_label(u, step), Align::Centre, Align::Start,
              kFont);
  }
  for (const double v : ticks_of(f.v_min, f.v_max, v_ticks, step)) {
    const double y = std::round(f.to_pixel(f.u_min, v).y()) + 0.5;
    cairo_move_to(cr, f.left_px - 0.5, y);
    cairo_line_to(cr, f.left_px - 0.5 - kTick, y);
    cairo_stroke(cr);
    draw_text(cr, f.left_px - kTick - 4.0, y, tick_label(v, step), Align::End, Align::Centre,
              kFont);
  }
  draw_text(cr, 0.5 * (f.left_px + f.right_px), f.bottom_px + kTick + 22.0, u_name, Align::Centre,
            Align::Start, 13.0);
  cairo_save(cr);
  cairo_translate(cr, f.left_px - 52.0, 0.5 * (f.top_px + f.bottom_px));
  cairo_rotate(cr, -std::numbers::pi / 2.0);
  draw_text(cr, 0.0, 0.0, v_name, Align::Centre, Align::Centre, 13.0);
  cairo_restore(cr);
}

void draw_title(cairo_t* cr, const PictureSize& size, const std::string& title,
                const std::string& subtitle) {
  set_colour(cr, kInkColour);
  draw_text(cr, 0.5 * size.width_px, 12.0, title, Align::Centre, Align::Start, 16.0, true);
  draw_text(cr, 0.5 * size.width_px, 36.0, subtitle, Align::Centre, Align::Start, 12.5);
}

void fill_data_rect(cairo_t* cr, const PlotFrame& frame, double u0, double v0, double u1, double v1,
                    const Rgb& colour, bool snap) {
  Eigen::Vector2d a = frame.to_pixel(u0, v0);
  Eigen::Vector2d b = frame.to_pixel(u1, v1);
  if (snap) {
    a = a.array().round();
    b = b.array().round();
  }
  set_colour(cr, colour);
  cairo_rectangle(cr, std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::abs(b.x() - a.x()),
                  std::abs(b.y() - a.y()));
  cairo_fill(cr);
}

void draw_swatch(cairo_t* cr, double x, double y, const Rgb& colour, const std::string& label) {
  constexpr double kEdge = 14.0;
  set_colour(cr, colour);
  cairo_rectangle(cr, x, y, kEdge, kEdge);
  cairo_fill_preserve(cr);
  set_colour(cr, kInkColour);
  cairo_set_line_width(cr, 0.75);
  cairo_stroke(cr);
  draw_text(cr, x + kEdge + 8.0, y + 0.5 * kEdge, label, Align::Start, Align::Centre, 12.5);
}

}  // namespace reuleaux::plot::detail
