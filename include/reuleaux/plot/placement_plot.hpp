// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The top view of a base placement: the task poses, the union map's density of candidate bases
/// and the returned bases with their headings, seen from above (world x right, y up). Written as
/// PNG or SVG by the output file's extension, atomically.

#include "reuleaux/core/types.hpp"
#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/picture.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace reuleaux::plot {

/// A column of the union map seen from above: the candidates of its voxels summed over z.
struct DensityCell {
  double x_m = 0.0;    ///< centre, m, world frame
  double y_m = 0.0;    ///< centre, m, world frame
  double count = 0.0;  ///< candidate bases in the column (> 0)
};

/// A returned base.
struct PlotBase {
  double x_m = 0.0;         ///< m, world frame
  double y_m = 0.0;         ///< m, world frame
  double yaw_rad = 0.0;     ///< heading of the base's x axis in the world xy plane
  std::size_t reached = 0;  ///< tasks it reaches
};

/// An obstacle seen from above: the polygon of its outline (world x, y, m), e.g. the convex hull
/// of its projected shape.
struct Footprint {
  std::string name;
  std::vector<Eigen::Vector2d> corners_m;  ///< at least 3, in order around the outline
};

struct PlacementPlotData {
  std::vector<Pose> T_world_tasks;   ///< the task poses (tool frames), world frame
  std::vector<DensityCell> density;  ///< may be empty (no union map, e.g. user bases)
  double cell_m = 0.0;               ///< edge of a density cell, m (> 0 with density)
  std::vector<PlotBase> bases;       ///< best first
  std::vector<Footprint> obstacles;  ///< scene objects seen from above, drawn over the density
  std::string title;                 ///< first line of the title (e.g. the robot and method)
};

/// Where the top view draws: u = world x, v = world y, metres, equal scales, spanning the
/// tasks, the density cells and the bases with a margin. Throws like plot_placement for
/// invalid data.
[[nodiscard]] PlotFrame placement_frame(const PlacementPlotData& data, const PictureSize& size);

/// Draws the top view into `path` (.png or .svg): density cells (squares of edge cell_m coloured
/// by density_colour(count / largest count)), obstacles lightened inside a dashed outline with
/// their name, tasks as magenta diamonds with the direction of their tool z axis, bases as discs
/// (green: every task reached, orange: some, red: none) with an arrow along their heading and their
/// rank (1 = best); axes in metres and a legend. Throws reuleaux::Error naming the item and the
/// value when there are no tasks, a value is not finite, a density count is not positive, an
/// obstacle has fewer than 3 corners, the cell edge is not positive with density cells, a base
/// reaches more tasks than there are, for an unknown extension or a file that cannot be written.
void plot_placement(const PlacementPlotData& data, const PictureSize& size,
                    const std::filesystem::path& path);

/// Colour of a base disc: reached == task_count: green (40, 170, 60); 0 < reached: orange
/// (240, 150, 30); none: red (210, 40, 40).
[[nodiscard]] Rgb base_colour(std::size_t reached, std::size_t task_count) noexcept;

/// Colour of the task markers, magenta (200, 30, 200).
[[nodiscard]] Rgb task_colour() noexcept;

}  // namespace reuleaux::plot
