// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Pictures of a reachability map (or an inverse one): a planar slice through its spheres drawn as
/// a heat map of the reachability index D, and the histogram of D over all spheres. Written as
/// PNG or SVG by the output file's extension, atomically (a partial file renamed when complete).

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/plot/picture.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux::plot {

enum class Axis { X, Y, Z };

/// A plane perpendicular to `axis` at coordinate `value_m` (m, in the map's frame).
struct SliceSpec {
  Axis axis = Axis::Z;
  double value_m = 0.0;
};

/// Parses "x=0.1", "y=-0.2" or "z=0.4" (axis letter in any case, value in metres). Throws
/// reuleaux::Error naming the text when it is not of that form or the value is not finite.
[[nodiscard]] SliceSpec parse_slice(std::string_view text);

/// "z=0.4"-style text of a slice.
[[nodiscard]] std::string to_string(const SliceSpec& slice);

/// The default slice of a map: the plane perpendicular to z through the layer of sphere centres
/// holding the most spheres (ties: the layer nearest to z = 0, then the lower one). Throws
/// reuleaux::Error when the map has no sphere or no positive resolution.
[[nodiscard]] SliceSpec default_slice(const ReachabilityMap& map);

/// How the spheres are coloured.
enum class ColourScale {
  Classes,     ///< the five classes of classify() (class_colour())
  Continuous,  ///< continuous_colour() of D
};

struct MapPlotOptions {
  PictureSize size;
  ColourScale colours = ColourScale::Classes;
  /// Names the map in error messages and in the picture's title (e.g. its file name).
  std::string map_name;
};

/// The spheres of a map in a slice.
struct MapSlice {
  SliceSpec spec;                    ///< as asked
  double plane_m = 0.0;              ///< coordinate of the layer of centres drawn
  Axis u_axis = Axis::X;             ///< the picture's horizontal axis
  Axis v_axis = Axis::Y;             ///< the picture's vertical axis
  std::vector<std::size_t> spheres;  ///< indices into map.spheres, ascending
};

/// The spheres whose centre lies within half a resolution of the slice plane: the layer of
/// centres nearest to the plane (the lower layer when the plane lies exactly half-way). Axes
/// drawn: a z slice shows x (right) and y (up), a y slice x and z, an x slice y and z.
/// Throws reuleaux::Error naming `map_name` and the slice when the plane lies outside the
/// map's spheres (more than half a resolution beyond the outermost centres) or no centre lies
/// within half a resolution of it; and when the map has no positive resolution.
[[nodiscard]] MapSlice slice_map(const ReachabilityMap& map, const SliceSpec& spec,
                                 std::string_view map_name);

/// Where a slice picture of `map` at size `size` draws the map: u and v in metres along the
/// slice's axes, equal scales, spanning all of the map's spheres (so that slices of one map line
/// up) plus half a resolution. Throws like slice_map for an empty map.
[[nodiscard]] PlotFrame slice_frame(const ReachabilityMap& map, const SliceSpec& spec,
                                    const PictureSize& size);

/// Draws the slice `spec` of `map` into `path` (.png or .svg): one square cell per sphere, of
/// edge one resolution, centred on the sphere's centre and coloured by its D; axes with metre
/// ticks; a title with the robot, the map kind, the slice and the resolution; a legend with
/// the number of spheres of each class in the slice. Throws reuleaux::Error as slice_map, for
/// an unknown extension (picture_format) or when the file cannot be written.
void plot_slice(const ReachabilityMap& map, const SliceSpec& spec, const MapPlotOptions& options,
                const std::filesystem::path& path);

/// Counts of spheres per bin of D: bin i holds bin_width * i <= D < bin_width * (i + 1); the
/// last bin also holds D equal to its upper edge. The bins reach 100 (or the largest D, rounded
/// up to a bin edge, for inverse maps whose D exceeds 100).
struct DHistogram {
  double bin_width_percent = 5.0;
  std::vector<std::size_t> counts;
};

/// The histogram of D over the spheres of `map`. Throws reuleaux::Error when the bin width is
/// not a divisor of 20 in (0, 20] (so that every bin lies in one class) or the map has no sphere.
[[nodiscard]] DHistogram d_histogram(const ReachabilityMap& map, double bin_width_percent = 5.0);

/// Where the histogram picture draws: u is D in percent ([0, bins * width]), v is a count of
/// spheres ([0, a rounded value above the largest count]).
[[nodiscard]] PlotFrame histogram_frame(const DHistogram& histogram, const PictureSize& size);

/// Draws the histogram of D of `map` (5 % bins) into `path` (.png or .svg): one bar per bin, its
/// height proportional to its count and coloured by the class of its bin; axes, a title and the
/// number of spheres of each class. Throws reuleaux::Error for a map without spheres, an unknown
/// extension or a file that cannot be written.
void plot_histogram(const ReachabilityMap& map, const MapPlotOptions& options,
                    const std::filesystem::path& path);

}  // namespace reuleaux::plot
