// SPDX-License-Identifier: BSD-3-Clause
// Slices of a map: parsing, choosing and drawing them.

#include "reuleaux/core/error.hpp"
#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/map_plot.hpp"

#include "canvas.hpp"
#include "draw.hpp"
#include "map_labels.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>

namespace reuleaux::plot {
namespace {

int index_of(Axis a) noexcept { return static_cast<int>(a); }

char letter(Axis a) noexcept { return "xyz"[index_of(a)]; }

// The picture's axes of a slice: z shows x and y, y shows x and z, x shows y and z.
std::array<Axis, 2> in_plane(Axis a) noexcept {
  switch (a) {
    case Axis::X:
      return {Axis::Y, Axis::Z};
    case Axis::Y:
      return {Axis::X, Axis::Z};
    case Axis::Z:
      break;
  }
  return {Axis::X, Axis::Y};
}

double resolution_of(const ReachabilityMap& map, std::string_view map_name) {
  if (!(map.resolution_m > 0.0) || !std::isfinite(map.resolution_m)) {
    throw Error(std::string(map_name) + ": the map's resolution " +
                std::to_string(map.resolution_m) + " m is not a positive number");
  }
  if (map.spheres.empty()) {
    throw Error(std::string(map_name) + ": the map has no sphere to draw");
  }
  return map.resolution_m;
}

// Smallest and largest centre coordinate along `a`.
std::pair<double, double> centre_range(const ReachabilityMap& map, Axis a) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const MapSphere& s : map.spheres) {
    lo = std::min(lo, s.centre[index_of(a)]);
    hi = std::max(hi, s.centre[index_of(a)]);
  }
  return {lo, hi};
}

std::string metres(double v) { return detail::fixed(v, std::abs(v) < 1e-3 ? 2 : 3); }

}  // namespace

SliceSpec parse_slice(std::string_view text) {
  const auto bad = [&](const std::string& why) {
    return Error("--slice '" + std::string(text) + "': " + why);
  };
  if (text.size() < 3 || text[1] != '=') {
    throw bad("expected AXIS=VALUE, e.g. z=0.4 (axis x, y or z, value in metres)");
  }
  SliceSpec spec;
  switch (text[0]) {
    case 'x':
    case 'X':
      spec.axis = Axis::X;
      break;
    case 'y':
    case 'Y':
      spec.axis = Axis::Y;
      break;
    case 'z':
    case 'Z':
      spec.axis = Axis::Z;
      break;
    default:
      throw bad("unknown axis '" + std::string(1, text[0]) + "' (expected x, y or z)");
  }
  const std::string value(text.substr(2));
  char* end = nullptr;
  spec.value_m = std::strtod(value.c_str(), &end);
  if (end != value.c_str() + value.size() || !std::isfinite(spec.value_m)) {
    throw bad("value '" + value + "' is not a finite number of metres");
  }
  return spec;
}

std::string to_string(const SliceSpec& slice) {
  return std::string(1, letter(slice.axis)) + "=" + metres(slice.value_m);
}

SliceSpec default_slice(const ReachabilityMap& map) {
  const double res = resolution_of(map, "map");
  const double z0 = centre_range(map, Axis::Z).first;
  // Layers of centres by their index above the lowest one.
  std::map<long, std::pair<std::size_t, double>> layers;
  for (const MapSphere& s : map.spheres) {
    auto& [count, z] = layers[std::lround((s.centre.z() - z0) / res)];
    ++count;
    z = s.centre.z();
  }
  SliceSpec best{Axis::Z, 0.0};
  std::size_t best_count = 0;
  for (const auto& [layer, entry] : layers) {
    const auto& [count, z] = entry;
    // Layers come lowest first, so among equally full and equally near layers the lower stays.
    if (count > best_count ||
        (count == best_count && std::abs(z) < std::abs(best.value_m) - 1e-3 * res)) {
      best.value_m = z;
      best_count = count;
    }
  }
  return best;
}

MapSlice slice_map(const ReachabilityMap& map, const SliceSpec& spec, std::string_view map_name) {
  const double res = resolution_of(map, map_name);
  const int a = index_of(spec.axis);
  const auto [lo, hi] = centre_range(map, spec.axis);
  const std::string name = std::string(map_name) + ": slice " + to_string(spec);
  if (spec.value_m < lo - 0.5 * res - 1e-9 || spec.value_m > hi + 0.5 * res + 1e-9) {
    throw Error(name + " lies outside the map (sphere centres span " + letter(spec.axis) +
                " from " + metres(lo) + " to " + metres(hi) + " m, resolution " + metres(res) +
                " m)");
  }
  // The nearest layer of centres; the lower one when the plane lies half-way.
  const double tol = 1e-3 * res;
  double plane = std::numeric_limits<double>::quiet_NaN();
  double best = std::numeric_limits<double>::infinity();
  for (const MapSphere& s : map.spheres) {
    const double c = s.centre[a];
    const double d = std::abs(c - spec.value_m);
    if (d < best - tol || (d <= best + tol && c < plane - tol)) {
      best = d;
      plane = c;
    }
  }
  if (best > 0.5 * res + 1e-9) {
    throw Error(name + " is empty: no sphere centre lies within half a resolution (" +
                metres(0.5 * res) + " m) of the plane; the nearest layer is at " +
                letter(spec.axis) + "=" + metres(plane));
  }
  MapSlice slice;
  slice.spec = spec;
  slice.plane_m = plane;
  slice.u_axis = in_plane(spec.axis)[0];
  slice.v_axis = in_plane(spec.axis)[1];
  for (std::size_t i = 0; i < map.spheres.size(); ++i) {
    if (std::abs(map.spheres[i].centre[a] - plane) <= tol) {
      slice.spheres.push_back(i);
    }
  }
  return slice;
}

PlotFrame slice_frame(const ReachabilityMap& map, const SliceSpec& spec, const PictureSize& size) {
  const double res = resolution_of(map, "map");
  const auto [u, v] = in_plane(spec.axis);
  const auto [u_lo, u_hi] = centre_range(map, u);
  const auto [v_lo, v_hi] = centre_range(map, v);
  return detail::make_frame(u_lo - 0.5 * res, u_hi + 0.5 * res, v_lo - 0.5 * res, v_hi + 0.5 * res,
                            size, detail::Margins{}, true);
}

void plot_slice(const ReachabilityMap& map, const SliceSpec& spec, const MapPlotOptions& options,
                const std::filesystem::path& path) {
  (void)picture_format(path);
  const MapSlice slice = slice_map(map, spec, options.map_name);
  const PlotFrame frame = slice_frame(map, spec, options.size);
  detail::Canvas canvas(path, options.size);
  cairo_t* cr = canvas.cr();
  const bool snap = canvas.format() == PictureFormat::Png;
  const double res = map.resolution_m;
  constexpr int kTicks = 8;

  detail::draw_plot_background(cr, frame, kTicks, kTicks);
  std::array<std::size_t, 5> class_counts{};
  for (const std::size_t i : slice.spheres) {
    const MapSphere& s = map.spheres[i];
    const double d = s.reachability_index();
    const double u = s.centre[index_of(slice.u_axis)];
    const double v = s.centre[index_of(slice.v_axis)];
    ++class_counts[static_cast<std::size_t>(classify(d))];
    const Rgb colour =
        options.colours == ColourScale::Classes ? class_colour(classify(d)) : continuous_colour(d);
    detail::fill_data_rect(cr, frame, u - 0.5 * res, v - 0.5 * res, u + 0.5 * res, v + 0.5 * res,
                           colour, snap);
  }
  detail::draw_axes(cr, frame, std::string(1, letter(slice.u_axis)) + " (m)",
                    std::string(1, letter(slice.v_axis)) + " (m)", kTicks, kTicks);
  detail::draw_title(cr, options.size,
                     detail::map_title(map) + ": slice " + letter(spec.axis) + " = " +
                         metres(slice.plane_m) + " m",
                     detail::map_subtitle(map, options.map_name) + " · " +
                         std::to_string(slice.spheres.size()) + " of " +
                         std::to_string(map.spheres.size()) + " spheres in the slice");
  const double x = frame.right_px + 30.0;
  if (options.colours == ColourScale::Classes) {
    detail::draw_class_legend(cr, x, frame.top_px, class_counts);
  } else {
    detail::draw_colour_bar(cr, x, frame.top_px);
  }
  canvas.finish();
}

}  // namespace reuleaux::plot
