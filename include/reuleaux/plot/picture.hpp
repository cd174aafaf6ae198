// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// What every picture has in common: its file format (chosen by the file's extension), its size
/// in pixels, and the frame that maps data coordinates to pixels.

#include <Eigen/Core>

#include <filesystem>
#include <string_view>

namespace reuleaux::plot {

enum class PictureFormat { Png, Svg };

/// The format of `path` by its extension: .png or .svg (any case). Throws reuleaux::Error
/// naming the file and the extension otherwise.
[[nodiscard]] PictureFormat picture_format(const std::filesystem::path& path);

/// A picture's size in pixels (SVG: in points of the same number).
struct PictureSize {
  int width_px = 900;
  int height_px = 700;
};

/// Smallest and largest accepted picture edge, px.
inline constexpr int kMinPictureEdgePx = 200;
inline constexpr int kMaxPictureEdgePx = 8000;

/// Parses "WxH" (e.g. "900x700") into a size. Throws reuleaux::Error naming the text when it is
/// not two integers separated by 'x' or an edge lies outside [kMinPictureEdgePx,
/// kMaxPictureEdgePx].
[[nodiscard]] PictureSize parse_picture_size(std::string_view text);

/// Where data lands in a picture. Data coordinates (u, v) in [u_min, u_max] x [v_min, v_max]
/// fill the plot area [left_px, right_px] x [top_px, bottom_px]: u grows to the right, v upwards,
///   pixel = (left_px + u_scale (u - u_min), bottom_px - v_scale (v - v_min)).
/// Pixel coordinates are those of cairo and of the PNG rows: pixel (i, j) covers [i, i + 1) x
/// [j, j + 1), row 0 at the top.
struct PlotFrame {
  double u_min = 0.0;
  double u_max = 1.0;
  double v_min = 0.0;
  double v_max = 1.0;
  double left_px = 0.0;
  double top_px = 0.0;
  double right_px = 1.0;
  double bottom_px = 1.0;
  double u_scale = 1.0;  ///< pixels per unit of u
  double v_scale = 1.0;  ///< pixels per unit of v

  /// The pixel position of data point (u, v).
  [[nodiscard]] Eigen::Vector2d to_pixel(double u, double v) const noexcept {
    return {left_px + u_scale * (u - u_min), bottom_px - v_scale * (v - v_min)};
  }
};

}  // namespace reuleaux::plot
