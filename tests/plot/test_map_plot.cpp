// SPDX-License-Identifier: BSD-3-Clause
// Slice and histogram pictures of a synthetic map whose D values are chosen, decoded again.

#include "reuleaux/core/error.hpp"
#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/map_plot.hpp"

#include "decode.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>

namespace reuleaux {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kRes = 0.1;
constexpr std::uint32_t kSampled = 20;

// D of the sphere at lattice cell (i, j) of the z = 0 layer: 5 % steps that cover every class
// and differ between mirror images, so a flipped or shifted picture shows the wrong colours.
std::uint32_t reachable_at(int i, int j) {
  return static_cast<std::uint32_t>((3 * (i + 4) + 7 * (j + 3)) % 21);
}

// Layer z = 0: 8 x 6 cells (x from -0.4 to 0.3, y from -0.3 to 0.2), one cell missing; layer
// z = 0.2: 3 spheres; no sphere at z = 0.1.
ReachabilityMap synthetic_map() {
  ReachabilityMap map;
  map.resolution_m = kRes;
  map.metadata.robot_name = "synthetic";
  for (int i = -4; i < 4; ++i) {
    for (int j = -3; j < 3; ++j) {
      if (i == 2 && j == 1) {
        continue;  // a hole
      }
      MapSphere s;
      s.centre = Vector3(kRes * i, kRes * j, 0.0);
      s.sampled = kSampled;
      s.reachable = reachable_at(i, j);
      map.spheres.push_back(s);
    }
  }
  for (int i = 0; i < 3; ++i) {
    MapSphere s;
    s.centre = Vector3(kRes * i, 0.0, 0.2);
    s.sampled = kSampled;
    s.reachable = kSampled;
    map.spheres.push_back(s);
  }
  return map;
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::path(::testing::TempDir()) / ("reuleaux_plot_" + name);
}

double coordinate(const Vector3& c, plot::Axis a) { return c[static_cast<int>(a)]; }

TEST(MapPlot, SlicePixelsHaveTheClassColourOfTheirSphere) {
  const ReachabilityMap map = synthetic_map();
  const plot::SliceSpec spec{plot::Axis::Z, 0.02};
  plot::MapPlotOptions options;
  options.size = {640, 480};
  const auto path = temp_file("slice_classes.png");
  plot::plot_slice(map, spec, options, path);

  const auto image = test::load_png(path);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->width, 640);
  EXPECT_EQ(image->height, 480);
  const plot::PlotFrame frame = plot::slice_frame(map, spec, options.size);
  std::size_t checked = 0;
  for (const MapSphere& s : map.spheres) {
    if (s.centre.z() != 0.0) {
      continue;
    }
    const Eigen::Vector2d p = frame.to_pixel(s.centre.x(), s.centre.y());
    EXPECT_EQ(image->at_point(p.x(), p.y()), plot::class_colour(classify(s.reachability_index())))
        << "sphere at " << s.centre.transpose() << " D " << s.reachability_index();
    ++checked;
  }
  EXPECT_EQ(checked, 47U);
  for (int c = 0; c < 5; ++c) {
    EXPECT_TRUE(image->contains(plot::class_colour(static_cast<ReachabilityClass>(c)))) << c;
  }
  // The hole at (0.2, 0.1) shows no class colour.
  const Eigen::Vector2d hole = frame.to_pixel(0.2, 0.1);
  for (int c = 0; c < 5; ++c) {
    EXPECT_NE(image->at_point(hole.x(), hole.y()),
              plot::class_colour(static_cast<ReachabilityClass>(c)));
  }
}

TEST(MapPlot, FrameShowsXRightYUpWithEqualScalesAroundEverySphere) {
  const ReachabilityMap map = synthetic_map();
  const plot::PictureSize size{640, 480};
  const plot::PlotFrame f = plot::slice_frame(map, {plot::Axis::Z, 0.0}, size);
  EXPECT_DOUBLE_EQ(f.u_scale, f.v_scale);
  EXPECT_GT(f.to_pixel(0.1, 0.0).x(), f.to_pixel(0.0, 0.0).x());
  EXPECT_LT(f.to_pixel(0.0, 0.1).y(), f.to_pixel(0.0, 0.0).y());
  // One resolution spans the same number of pixels on both axes.
  EXPECT_NEAR(f.to_pixel(kRes, 0.0).x() - f.to_pixel(0.0, 0.0).x(),
              f.to_pixel(0.0, 0.0).y() - f.to_pixel(0.0, kRes).y(), 1e-9);
  for (const MapSphere& s : map.spheres) {
    for (const double h : {-0.5 * kRes, 0.5 * kRes}) {
      const Eigen::Vector2d p = f.to_pixel(s.centre.x() + h, s.centre.y() + h);
      EXPECT_GE(p.x(), f.left_px - 1e-9);
      EXPECT_LE(p.x(), f.right_px + 1e-9);
      EXPECT_GE(p.y(), f.top_px - 1e-9);
      EXPECT_LE(p.y(), f.bottom_px + 1e-9);
    }
  }
  EXPECT_LE(f.right_px, size.width_px);
  EXPECT_LE(f.bottom_px, size.height_px);
}

TEST(MapPlot, ContinuousScaleColoursEachSphereByItsD) {
  const ReachabilityMap map = synthetic_map();
  const plot::SliceSpec spec{plot::Axis::Z, 0.0};
  plot::MapPlotOptions options;
  options.colours = plot::ColourScale::Continuous;
  const auto path = temp_file("slice_continuous.png");
  plot::plot_slice(map, spec, options, path);
  const auto image = test::load_png(path);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->width, options.size.width_px);
  const plot::PlotFrame frame = plot::slice_frame(map, spec, options.size);
  for (const MapSphere& s : map.spheres) {
    if (s.centre.z() == 0.0) {
      const Eigen::Vector2d p = frame.to_pixel(s.centre.x(), s.centre.y());
      EXPECT_EQ(image->at_point(p.x(), p.y()), plot::continuous_colour(s.reachability_index()))
          << s.centre.transpose();
    }
  }
}

TEST(MapPlot, VerticalSlicesShowTheirLayer) {
  const ReachabilityMap map = synthetic_map();
  for (const auto& [axis, value] : {std::pair{plot::Axis::X, 0.1}, {plot::Axis::Y, -0.2}}) {
    const plot::SliceSpec spec{axis, value};
    const plot::MapSlice slice = plot::slice_map(map, spec, "synthetic.h5");
    EXPECT_EQ(slice.v_axis, plot::Axis::Z);
    std::size_t expected = 0;
    for (const MapSphere& s : map.spheres) {
      expected += std::abs(coordinate(s.centre, axis) - value) < 1e-9 ? 1U : 0U;
    }
    ASSERT_EQ(slice.spheres.size(), expected);
    plot::MapPlotOptions options;
    const auto path = temp_file("slice_vertical.png");
    plot::plot_slice(map, spec, options, path);
    const auto image = test::load_png(path);
    ASSERT_TRUE(image.has_value());
    const plot::PlotFrame frame = plot::slice_frame(map, spec, options.size);
    for (const std::size_t i : slice.spheres) {
      const MapSphere& s = map.spheres[i];
      const Eigen::Vector2d p =
          frame.to_pixel(coordinate(s.centre, slice.u_axis), coordinate(s.centre, slice.v_axis));
      EXPECT_EQ(image->at_point(p.x(), p.y()), plot::class_colour(classify(s.reachability_index())))
          << s.centre.transpose();
    }
  }
}

TEST(MapPlot, SliceTakesTheNearestLayerWithinHalfAResolution) {
  const ReachabilityMap map = synthetic_map();
  EXPECT_EQ(plot::slice_map(map, {plot::Axis::Z, 0.049}, "m").plane_m, 0.0);
  EXPECT_EQ(plot::slice_map(map, {plot::Axis::Z, 0.151}, "m").plane_m, 0.2);
  EXPECT_EQ(plot::slice_map(map, {plot::Axis::Z, -0.05}, "m").spheres.size(), 47U);
  // Half-way between two layers of x: the lower one.
  EXPECT_NEAR(plot::slice_map(map, {plot::Axis::X, 0.05}, "m").plane_m, 0.0, 1e-12);
}

TEST(MapPlot, DefaultSliceIsTheFullestZLayer) {
  ReachabilityMap map = synthetic_map();
  const plot::SliceSpec d = plot::default_slice(map);
  EXPECT_EQ(d.axis, plot::Axis::Z);
  EXPECT_EQ(d.value_m, 0.0);
  // With the z = 0.2 layer made the fullest, it is chosen.
  for (int i = 0; i < 60; ++i) {
    MapSphere s;
    s.centre = Vector3(kRes * (i % 10), kRes * (i / 10), 0.2);
    s.sampled = kSampled;
    s.reachable = 1;
    map.spheres.push_back(s);
  }
  EXPECT_NEAR(plot::default_slice(map).value_m, 0.2, 1e-12);
}

TEST(MapPlot, SvgParsesAndHasOneCellPerSphereOfTheSlice) {
  const ReachabilityMap map = synthetic_map();
  const plot::SliceSpec spec{plot::Axis::Z, 0.0};
  plot::MapPlotOptions options;
  options.size = {700, 500};
  const auto path = temp_file("slice.svg");
  plot::plot_slice(map, spec, options, path);
  const auto svg = test::load_svg(path);
  ASSERT_TRUE(svg.has_value());
  EXPECT_DOUBLE_EQ(svg->width, 700.0);
  EXPECT_DOUBLE_EQ(svg->height, 500.0);
  const plot::PlotFrame frame = plot::slice_frame(map, spec, options.size);
  const double edge = kRes * frame.u_scale;
  std::map<std::pair<long, long>, plot::Rgb> cells;  // by pixel centre
  for (const test::SvgFill& f : svg->fills) {
    const bool is_class = [&] {
      for (int c = 0; c < 5; ++c) {
        if (f.colour == plot::class_colour(static_cast<ReachabilityClass>(c))) {
          return true;
        }
      }
      return false;
    }();
    if (is_class && std::abs(f.x_max - f.x_min - edge) < 0.01 &&
        std::abs(f.y_max - f.y_min - edge) < 0.01) {
      cells[{std::lround(f.x_min + f.x_max), std::lround(f.y_min + f.y_max)}] = f.colour;
    }
  }
  ASSERT_EQ(cells.size(), 47U);
  for (const MapSphere& s : map.spheres) {
    if (s.centre.z() == 0.0) {
      const Eigen::Vector2d p = frame.to_pixel(s.centre.x(), s.centre.y());
      const auto it = cells.find({std::lround(2.0 * p.x()), std::lround(2.0 * p.y())});
      ASSERT_NE(it, cells.end()) << s.centre.transpose();
      EXPECT_EQ(it->second, plot::class_colour(classify(s.reachability_index())));
    }
  }
}

TEST(MapPlot, HistogramCountsEveryBin) {
  const ReachabilityMap map = synthetic_map();
  const plot::DHistogram h = plot::d_histogram(map);
  ASSERT_EQ(h.counts.size(), 20U);
  // D = 5 R exactly: R reachable of 20 falls into bin R (R = 20 into the last bin).
  std::array<std::size_t, 20> expected{};
  for (const MapSphere& s : map.spheres) {
    ++expected[std::min<std::size_t>(s.reachable, 19)];
  }
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(h.counts[i], expected[i]) << "bin " << i;
  }
  EXPECT_THAT([&] { (void)plot::d_histogram(map, 7.0); },
              ThrowsMessage<Error>(HasSubstr("bin width 7")));
}

TEST(MapPlot, HistogramBarHeightsAreProportionalToCounts) {
  const ReachabilityMap map = synthetic_map();
  plot::MapPlotOptions options;
  options.size = {800, 600};
  const auto path = temp_file("histogram.png");
  plot::plot_histogram(map, options, path);
  const auto image = test::load_png(path);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->width, 800);
  EXPECT_EQ(image->height, 600);
  const plot::DHistogram h = plot::d_histogram(map);
  const plot::PlotFrame frame = plot::histogram_frame(h, options.size);
  std::size_t largest = 0;
  for (const std::size_t c : h.counts) {
    largest = std::max(largest, c);
  }
  double largest_px = 0.0;
  std::vector<double> heights(h.counts.size(), 0.0);
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    const double centre_d = h.bin_width_percent * (static_cast<double>(i) + 0.5);
    const plot::Rgb colour = plot::class_colour(classify(centre_d));
    const int x = static_cast<int>(std::floor(frame.to_pixel(centre_d, 0.0).x()));
    int y = static_cast<int>(std::lround(frame.bottom_px)) - 1;
    int run = 0;
    while (y >= 0 && image->at(x, y) == colour) {
      ++run;
      --y;
    }
    heights[i] = run;
    EXPECT_NEAR(run, static_cast<double>(h.counts[i]) * frame.v_scale, 1.0) << "bin " << i;
    if (h.counts[i] == largest) {
      largest_px = run;
    }
  }
  ASSERT_GT(largest_px, 100.0);
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    EXPECT_NEAR(heights[i] / largest_px,
                static_cast<double>(h.counts[i]) / static_cast<double>(largest), 2.0 / largest_px);
  }
}

TEST(MapPlot, ErrorsNameTheFileAndTheValue) {
  const ReachabilityMap map = synthetic_map();
  const plot::MapPlotOptions options{{}, plot::ColourScale::Classes, "robot_map.h5"};
  const auto jpg = temp_file("slice.jpg");
  EXPECT_THAT([&] { plot::plot_slice(map, {}, options, jpg); },
              ThrowsMessage<Error>(AllOf(HasSubstr("slice.jpg"), HasSubstr("'.jpg'"))));
  EXPECT_THAT([&] { plot::plot_histogram(map, options, temp_file("hist")); },
              ThrowsMessage<Error>(HasSubstr("unknown picture format '(none)'")));
  EXPECT_THAT(
      [&] {
        plot::plot_slice(map, {plot::Axis::Z, 5.0}, options, temp_file("o.png"));
      },
      ThrowsMessage<Error>(
          AllOf(HasSubstr("robot_map.h5: slice z=5.000"), HasSubstr("outside the map"))));
  EXPECT_THAT(
      [&] {
        plot::plot_slice(map, {plot::Axis::X, -0.46}, options, temp_file("o.png"));
      },
      ThrowsMessage<Error>(HasSubstr("slice x=-0.460 lies outside")));
  EXPECT_THAT(
      [&] {
        plot::plot_slice(map, {plot::Axis::Z, 0.1}, options, temp_file("o.png"));
      },
      ThrowsMessage<Error>(AllOf(HasSubstr("robot_map.h5: slice z=0.100 is empty"),
                                 HasSubstr("nearest layer is at z="))));
  EXPECT_THAT([&] { (void)plot::parse_slice("w=0.4"); },
              ThrowsMessage<Error>(HasSubstr("--slice 'w=0.4': unknown axis 'w'")));
  EXPECT_THAT([&] { (void)plot::parse_slice("z=high"); },
              ThrowsMessage<Error>(HasSubstr("value 'high' is not a finite number")));
  EXPECT_THAT([&] { (void)plot::parse_slice("z0.4"); },
              ThrowsMessage<Error>(HasSubstr("expected AXIS=VALUE")));
  EXPECT_THAT([&] { (void)plot::parse_picture_size("900by700"); },
              ThrowsMessage<Error>(HasSubstr("picture size '900by700'")));
  EXPECT_THAT([&] { (void)plot::parse_picture_size("50x700"); },
              ThrowsMessage<Error>(HasSubstr("50 px is outside")));
  const auto missing = std::filesystem::path(::testing::TempDir()) / "no_such_folder" / "a.png";
  EXPECT_THAT([&] { plot::plot_slice(map, {}, options, missing); },
              ThrowsMessage<Error>(HasSubstr("no_such_folder' does not exist")));
  ReachabilityMap empty;
  empty.resolution_m = kRes;
  EXPECT_THAT([&] { plot::plot_histogram(empty, options, temp_file("e.png")); },
              ThrowsMessage<Error>(HasSubstr("robot_map.h5: the map has no sphere")));
}

TEST(MapPlot, ParsesSlicesAndSizes) {
  const plot::SliceSpec s = plot::parse_slice("Y=-0.25");
  EXPECT_EQ(s.axis, plot::Axis::Y);
  EXPECT_DOUBLE_EQ(s.value_m, -0.25);
  const plot::PictureSize size = plot::parse_picture_size("1024x768");
  EXPECT_EQ(size.width_px, 1024);
  EXPECT_EQ(size.height_px, 768);
  EXPECT_EQ(plot::picture_format("A.SVG"), plot::PictureFormat::Svg);
}

TEST(MapPlot, WritesAtomicallyAndReplacesAnOldPicture) {
  const ReachabilityMap map = synthetic_map();
  const auto path = temp_file("replaced.png");
  plot::MapPlotOptions options;
  options.size = {300, 300};
  plot::plot_histogram(map, options, path);
  options.size = {400, 350};
  plot::plot_slice(map, {}, options, path);
  const auto image = test::load_png(path);
  ASSERT_TRUE(image.has_value());
  EXPECT_EQ(image->width, 400);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
  // A failed picture leaves the old one and no partial file.
  EXPECT_THROW(plot::plot_slice(map, {plot::Axis::Z, 0.1}, options, path), Error);
  EXPECT_EQ(test::load_png(path)->width, 400);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".partial"));
}

}  // namespace
}  // namespace reuleaux
