// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Reading pictures back for the tests: PNG pixels decoded by cairo, SVG filled paths parsed with
// tinyxml2.

#include "reuleaux/plot/colour.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace reuleaux::test {

/// A decoded PNG picture (opaque pixels as drawn).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> argb;  ///< row by row, top row first

  [[nodiscard]] plot::Rgb at(int x, int y) const;
  /// The pixel containing picture point (x, y) (pixel i covers [i, i + 1)).
  [[nodiscard]] plot::Rgb at_point(double x, double y) const;
  /// True when some pixel has colour `c`.
  [[nodiscard]] bool contains(const plot::Rgb& c) const;
};

/// Decodes `path` with cairo; nothing when it is not a readable PNG file.
[[nodiscard]] std::optional<Image> load_png(const std::filesystem::path& path);

/// A filled path of an SVG picture: its fill colour and the bounding box of its points.
struct SvgFill {
  plot::Rgb colour;
  double x_min = 0.0;
  double y_min = 0.0;
  double x_max = 0.0;
  double y_max = 0.0;
};

/// The root element's width and height and the filled <path> elements of an SVG file; nothing
/// when it does not parse as XML with an <svg> root.
struct SvgPicture {
  double width = 0.0;
  double height = 0.0;
  std::vector<SvgFill> fills;
};
[[nodiscard]] std::optional<SvgPicture> load_svg(const std::filesystem::path& path);

}  // namespace reuleaux::test
