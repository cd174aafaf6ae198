// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The colours of the pictures: the five reachability classes, a continuous scale of the
/// reachability index D, and the scale of union-map densities.

#include "reuleaux/core/reachability_map.hpp"

#include <cstdint>

namespace reuleaux::plot {

/// An sRGB colour with 8 bits per channel, as stored in a PNG picture's pixels.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  [[nodiscard]] bool operator==(const Rgb&) const = default;
};

/// Colour of a reachability class, in the paper's order of increasing reachability: red
/// (220, 40, 40), yellow (240, 200, 30), green (50, 160, 70), sky blue (100, 180, 230), blue
/// (30, 70, 180).
[[nodiscard]] Rgb class_colour(ReachabilityClass c) noexcept;

/// Colour of D (percent) on the continuous scale: the class colours placed at the middle of
/// their classes (D = 10, 30, 50, 70, 90), linearly interpolated in between (rounded to the
/// nearest 8-bit value) and constant below 10 and above 90 (inverse maps may exceed 100).
[[nodiscard]] Rgb continuous_colour(double d_percent) noexcept;

/// Colour of a union-map density as a fraction of the densest cell, clamped to [0, 1]: from a
/// pale lilac (0) to a dark purple (1), linearly interpolated.
[[nodiscard]] Rgb density_colour(double fraction) noexcept;

}  // namespace reuleaux::plot
