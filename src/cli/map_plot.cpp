// SPDX-License-Identifier: BSD-3-Clause
// reuleaux map plot: a slice of a map as a heat map of D, or the histogram of D (PNG or SVG).

#include "reuleaux/plot/map_plot.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"

#include "map_commands.hpp"

#include <iostream>
#include <memory>
#include <optional>

namespace reuleaux::cli {
namespace {

struct PlotArgs {
  std::string file;
  std::string output;
  std::string slice;
  bool histogram = false;
  std::string colours = "classes";
  std::string size = "900x700";
};

int run_plot(const PlotArgs& a) {
  (void)plot::picture_format(a.output);  // refuse a bad name before reading the map
  plot::MapPlotOptions options;
  options.size = plot::parse_picture_size(a.size);
  options.colours =
      a.colours == "continuous" ? plot::ColourScale::Continuous : plot::ColourScale::Classes;
  options.map_name = a.file;
  const std::optional<plot::SliceSpec> asked =
      a.slice.empty() ? std::nullopt : std::optional(plot::parse_slice(a.slice));
  const ReachabilityMap map = io::load_map(a.file);
  if (a.histogram) {
    plot::plot_histogram(map, options, a.output);
    std::cout << "wrote " << a.output << ": histogram of D over " << map.spheres.size()
              << " spheres\n";
    return 0;
  }
  if (map.spheres.empty()) {
    throw Error(a.file + ": the map has no sphere to draw");
  }
  const plot::SliceSpec slice = asked ? *asked : plot::default_slice(map);
  plot::plot_slice(map, slice, options, a.output);
  const plot::MapSlice drawn = plot::slice_map(map, slice, a.file);
  std::cout << "wrote " << a.output << ": slice " << plot::to_string(slice) << ", "
            << drawn.spheres.size() << " spheres\n";
  return 0;
}

}  // namespace

void add_map_plot(CLI::App& map, Action& run) {
  auto a = std::make_shared<PlotArgs>();
  CLI::App* sub = map.add_subcommand(
      "plot",
      "Picture of a map (PNG or SVG by the extension): a slice coloured by D, or the "
      "histogram of D");
  sub->add_option("file", a->file, "Map file (HDF5): reachability or inverse reachability")
      ->required();
  sub->add_option("-o,--output", a->output, "Picture file: .png or .svg")->required();
  CLI::Option* slice = sub->add_option(
      "--slice", a->slice,
      "Plane AXIS=VALUE (m), e.g. z=0.4, x=0.1; the spheres whose centre lies within half a "
      "resolution of it are drawn (default: the z layer with the most spheres)");
  sub->add_flag("--histogram", a->histogram, "Draw the histogram of D instead of a slice")
      ->excludes(slice);
  sub->add_option("--colors", a->colours,
                  "classes: the five colour classes of D; continuous: a continuous scale")
      ->check(CLI::IsMember({"classes", "continuous"}))
      ->capture_default_str();
  sub->add_option("--size", a->size, "Picture size WIDTHxHEIGHT in pixels")->capture_default_str();
  sub->callback([&run, a] { run = [a] { return run_plot(*a); }; });
}

}  // namespace reuleaux::cli
