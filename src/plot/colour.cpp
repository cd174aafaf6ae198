// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/plot/colour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace reuleaux::plot {
namespace {

constexpr std::array<Rgb, 5> kClassColours{Rgb{220, 40, 40}, Rgb{240, 200, 30}, Rgb{50, 160, 70},
                                           Rgb{100, 180, 230}, Rgb{30, 70, 180}};

std::uint8_t mix(std::uint8_t a, std::uint8_t b, double t) noexcept {
  return static_cast<std::uint8_t>(std::lround(a + (static_cast<double>(b) - a) * t));
}

Rgb mix(const Rgb& a, const Rgb& b, double t) noexcept {
  return {mix(a.r, b.r, t), mix(a.g, b.g, t), mix(a.b, b.b, t)};
}

}  // namespace

Rgb class_colour(ReachabilityClass c) noexcept {
  return kClassColours[static_cast<std::size_t>(c)];
}

Rgb continuous_colour(double d_percent) noexcept {
  if (!(d_percent > 10.0)) {  // also NaN
    return kClassColours.front();
  }
  if (d_percent >= 90.0) {
    return kClassColours.back();
  }
  const double t = (d_percent - 10.0) / 20.0;
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), kClassColours.size() - 2);
  return mix(kClassColours[k], kClassColours[k + 1], t - static_cast<double>(k));
}

Rgb density_colour(double fraction) noexcept {
  const double t = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0);
  return mix(Rgb{225, 215, 240}, Rgb{70, 20, 110}, t);
}

}  // namespace reuleaux::plot
