// SPDX-License-Identifier: BSD-3-Clause
// The placement top view, decoded again: density cells, tasks and bases where they belong.

#include "reuleaux/core/base_placement.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/placement_plot.hpp"

#include "decode.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

plot::PlacementPlotData example() {
  plot::PlacementPlotData d;
  d.title = "example";
  d.T_world_tasks = {upright_pose(1.5, 0.3, 0.8, 0.0), upright_pose(1.5, -0.3, 0.8, 0.0)};
  d.cell_m = 0.1;
  // A 6 x 5 block of cells from (0.3, -0.2) with counts 1 .. 30, densest at the far corner.
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 5; ++j) {
      d.density.push_back({0.3 + 0.1 * i, -0.2 + 0.1 * j, static_cast<double>(1 + i * 5 + j)});
    }
  }
  d.bases = {{0.45, 0.0, 0.0, 2}, {0.25, -0.6, std::numbers::pi / 2.0, 1}, {-0.2, 0.5, 3.0, 0}};
  return d;
}

TEST(PlacementPlot, DrawsDensityTasksAndBasesWhereTheyAre) {
  const plot::PlacementPlotData data = example();
  const plot::PictureSize size{800, 600};
  const auto path = std::filesystem::path(::testing::TempDir()) / "reuleaux_placement.png";
  plot::plot_placement(data, size, path);
  const auto image = test::load_png(path);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->width, 800);
  EXPECT_EQ(image->height, 600);
  const plot::PlotFrame f = plot::placement_frame(data, size);
  EXPECT_DOUBLE_EQ(f.u_scale, f.v_scale);
  const std::size_t n = data.T_world_tasks.size();
  for (const plot::PlotBase& b : data.bases) {
    const Eigen::Vector2d p = f.to_pixel(b.x_m, b.y_m);
    EXPECT_EQ(image->at_point(p.x(), p.y()), plot::base_colour(b.reached, n)) << b.x_m;
  }
  EXPECT_NE(plot::base_colour(2, 2), plot::base_colour(1, 2));
  EXPECT_NE(plot::base_colour(1, 2), plot::base_colour(0, 2));
  for (const Pose& T : data.T_world_tasks) {
    const Eigen::Vector2d p = f.to_pixel(T.translation().x(), T.translation().y());
    EXPECT_EQ(image->at_point(p.x(), p.y()), plot::task_colour());
  }
  // Density cells away from the base drawn on them (0.45, 0): colour by count / largest (30).
  std::size_t checked = 0;
  for (const plot::DensityCell& c : data.density) {
    if (std::abs(c.x_m - 0.45) < 0.16 && std::abs(c.y_m) < 0.16) {
      continue;
    }
    const Eigen::Vector2d p = f.to_pixel(c.x_m, c.y_m);
    EXPECT_EQ(image->at_point(p.x(), p.y()), plot::density_colour(c.count / 30.0))
        << c.x_m << ' ' << c.y_m;
    ++checked;
  }
  EXPECT_GT(checked, 15U);
  // Every item lies inside the plot area.
  for (const plot::PlotBase& b : data.bases) {
    const Eigen::Vector2d p = f.to_pixel(b.x_m, b.y_m);
    EXPECT_GT(p.x(), f.left_px);
    EXPECT_LT(p.x(), f.right_px);
    EXPECT_GT(p.y(), f.top_px);
    EXPECT_LT(p.y(), f.bottom_px);
  }
}

TEST(PlacementPlot, ObstaclesShadeTheirOutline) {
  plot::PlacementPlotData data = example();
  const plot::PictureSize size{800, 600};
  const auto dir = std::filesystem::path(::testing::TempDir());
  plot::plot_placement(data, size, dir / "reuleaux_no_obstacle.png");
  // A 0.3 m square around (1.0, 0.6), where no density cell lies.
  data.obstacles.push_back({"box", {{0.85, 0.45}, {1.15, 0.45}, {1.15, 0.75}, {0.85, 0.75}}});
  plot::plot_placement(data, size, dir / "reuleaux_obstacle.png");
  const auto without = test::load_png(dir / "reuleaux_no_obstacle.png");
  const auto with = test::load_png(dir / "reuleaux_obstacle.png");
  ASSERT_TRUE(without.has_value() && with.has_value());
  const plot::PlotFrame f = plot::placement_frame(data, size);
  EXPECT_DOUBLE_EQ(plot::placement_frame(example(), size).u_scale, f.u_scale);
  const Eigen::Vector2d inside = f.to_pixel(1.0, 0.6);
  const plot::Rgb a = without->at_point(inside.x(), inside.y());
  const plot::Rgb b = with->at_point(inside.x(), inside.y());
  // Lighter than the background, towards white.
  EXPECT_GT(b.r, a.r);
  EXPECT_GT(b.g, a.g);
  EXPECT_GE(b.b, a.b);
  const Eigen::Vector2d outside = f.to_pixel(1.0, 0.9);
  EXPECT_EQ(with->at_point(outside.x(), outside.y()), without->at_point(outside.x(), outside.y()));
  data.obstacles.front().corners_m.resize(2);
  EXPECT_THAT([&] { plot::plot_placement(data, size, dir / "reuleaux_obstacle.png"); },
              ThrowsMessage<Error>(HasSubstr("obstacle 'box' has 2 corners")));
}

TEST(PlacementPlot, SvgParses) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "reuleaux_placement.svg";
  plot::plot_placement(example(), {640, 480}, path);
  const auto svg = test::load_svg(path);
  ASSERT_TRUE(svg.has_value());
  EXPECT_DOUBLE_EQ(svg->width, 640.0);
  std::size_t cells = 0;
  for (const test::SvgFill& fill : svg->fills) {
    for (int k = 1; k <= 30; ++k) {
      if (fill.colour == plot::density_colour(k / 30.0) && fill.x_max - fill.x_min > 10.0) {
        ++cells;
        break;
      }
    }
  }
  EXPECT_EQ(cells, 30U);
}

TEST(PlacementPlot, RejectsInvalidData) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "reuleaux_bad.png";
  plot::PlacementPlotData d = example();
  d.T_world_tasks.clear();
  EXPECT_THAT([&] { plot::plot_placement(d, {}, path); },
              ThrowsMessage<Error>(HasSubstr("no task pose")));
  d = example();
  d.density[3].count = -1.0;
  EXPECT_THAT([&] { plot::plot_placement(d, {}, path); },
              ThrowsMessage<Error>(HasSubstr("density cell 3 at (0.300, 0.100) has count -1")));
  d = example();
  d.bases[1].reached = 3;
  EXPECT_THAT([&] { plot::plot_placement(d, {}, path); },
              ThrowsMessage<Error>(HasSubstr("base 2 reaches 3 tasks of 2")));
  d = example();
  d.cell_m = 0.0;
  EXPECT_THAT([&] { plot::plot_placement(d, {}, path); },
              ThrowsMessage<Error>(HasSubstr("cell edge 0.000000 m")));
  EXPECT_THAT([&] { plot::plot_placement(example(), {}, "top.gif"); },
              ThrowsMessage<Error>(HasSubstr("top.gif: unknown picture format '.gif'")));
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace reuleaux
