// SPDX-License-Identifier: BSD-3-Clause
// The histogram of D over a map's spheres.

#include "reuleaux/core/error.hpp"
#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/map_plot.hpp"

#include "canvas.hpp"
#include "draw.hpp"
#include "map_labels.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace reuleaux::plot {

DHistogram d_histogram(const ReachabilityMap& map, double bin_width_percent) {
  const double per_class = 20.0 / bin_width_percent;
  if (!(bin_width_percent > 0.0 && bin_width_percent <= 20.0) ||
      std::abs(per_class - std::round(per_class)) > 1e-9) {
    throw Error("histogram bin width " + std::to_string(bin_width_percent) +
                " % does not divide the 20 % of a class");
  }
  if (map.spheres.empty()) {
    throw Error("the map has no sphere: no histogram of D to draw");
  }
  double d_max = 100.0;
  for (const MapSphere& s : map.spheres) {
    d_max = std::max(d_max, s.reachability_index());
  }
  const auto bins = static_cast<std::size_t>(std::ceil(d_max / bin_width_percent - 1e-9));
  DHistogram h;
  h.bin_width_percent = bin_width_percent;
  h.counts.assign(bins, 0);
  for (const MapSphere& s : map.spheres) {
    const double bin = std::floor(s.reachability_index() / bin_width_percent);
    ++h.counts[std::min(static_cast<std::size_t>(std::max(bin, 0.0)), bins - 1)];
  }
  return h;
}

PlotFrame histogram_frame(const DHistogram& h, const PictureSize& size) {
  const std::size_t top =
      h.counts.empty() ? 1 : *std::max_element(h.counts.begin(), h.counts.end());
  const double headroom = 1.05 * static_cast<double>(std::max<std::size_t>(top, 1));
  const std::vector<double> ticks = detail::nice_ticks(0.0, headroom, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  const double v_max = std::max(1.0, std::ceil(headroom / step) * step);
  return detail::make_frame(0.0, h.bin_width_percent * static_cast<double>(h.counts.size()), 0.0,
                            v_max, size, detail::Margins{}, false);
}

void plot_histogram(const ReachabilityMap& map, const MapPlotOptions& options,
                    const std::filesystem::path& path) {
  (void)picture_format(path);
  if (map.spheres.empty()) {
    throw Error(options.map_name + ": the map has no sphere: no histogram of D to draw");
  }
  const DHistogram h = d_histogram(map);
  const PlotFrame frame = histogram_frame(h, options.size);
  detail::Canvas canvas(path, options.size);
  cairo_t* cr = canvas.cr();
  const bool snap = canvas.format() == PictureFormat::Png;
  constexpr int kUTicks = 10;
  constexpr int kVTicks = 6;

  detail::draw_plot_background(cr, frame, kUTicks, kVTicks);
  const double w = h.bin_width_percent;
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) {
      continue;
    }
    const double lo = w * static_cast<double>(i);
    detail::fill_data_rect(cr, frame, lo + 0.1 * w, 0.0, lo + 0.9 * w,
                           static_cast<double>(h.counts[i]), class_colour(classify(lo + 0.5 * w)),
                           snap);
  }
  detail::draw_axes(cr, frame, "reachability index D (%)", "spheres", kUTicks, kVTicks);
  std::array<std::size_t, 5> class_counts{};
  for (const MapSphere& s : map.spheres) {
    ++class_counts[static_cast<std::size_t>(classify(s.reachability_index()))];
  }
  detail::draw_title(cr, options.size, detail::map_title(map) + ": distribution of D",
                     detail::map_subtitle(map, options.map_name) + " · " +
                         std::to_string(map.spheres.size()) + " spheres in " + detail::fixed(w, 0) +
                         " % bins");
  detail::draw_class_legend(cr, frame.right_px + 30.0, frame.top_px, class_counts);
  canvas.finish();
}

}  // namespace reuleaux::plot
