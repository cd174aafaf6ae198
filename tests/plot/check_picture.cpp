// SPDX-License-Identifier: BSD-3-Clause
// Checks a picture written by the reuleaux command: it decodes (PNG with cairo, SVG as XML), has
// the expected size, and shows at least MIN of the given kind of colours.
// Usage: check_picture FILE WIDTH HEIGHT classes|placement MIN

#include "reuleaux/plot/colour.hpp"
#include "reuleaux/plot/placement_plot.hpp"

#include "decode.hpp"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace reuleaux;
  if (argc != 6) {
    std::cerr << "usage: check_picture FILE WIDTH HEIGHT classes|placement MIN\n";
    return 2;
  }
  const std::string file = argv[1];
  const int width = std::atoi(argv[2]);
  const int height = std::atoi(argv[3]);
  const std::string kind = argv[4];
  const int min_colours = std::atoi(argv[5]);
  std::vector<plot::Rgb> colours;
  if (kind == "classes") {
    for (int c = 0; c < 5; ++c) {
      colours.push_back(plot::class_colour(static_cast<ReachabilityClass>(c)));
    }
  } else {
    colours = {plot::task_colour(), plot::base_colour(1, 1), plot::density_colour(1.0)};
  }
  int found = 0;
  if (file.ends_with(".svg")) {
    const auto svg = test::load_svg(file);
    if (!svg) {
      std::cerr << file << ": not an SVG picture\n";
      return 1;
    }
    if (static_cast<int>(svg->width) != width || static_cast<int>(svg->height) != height) {
      std::cerr << file << ": size " << svg->width << "x" << svg->height << '\n';
      return 1;
    }
    for (const plot::Rgb& c : colours) {
      for (const test::SvgFill& f : svg->fills) {
        if (f.colour == c) {
          ++found;
          break;
        }
      }
    }
  } else {
    const auto image = test::load_png(file);
    if (!image) {
      std::cerr << file << ": not a PNG picture\n";
      return 1;
    }
    if (image->width != width || image->height != height) {
      std::cerr << file << ": size " << image->width << "x" << image->height << '\n';
      return 1;
    }
    for (const plot::Rgb& c : colours) {
      found += image->contains(c) ? 1 : 0;
    }
  }
  if (found < min_colours) {
    std::cerr << file << ": " << found << " of the expected colours, wanted " << min_colours
              << '\n';
    return 1;
  }
  std::cout << file << ": " << width << "x" << height << ", " << found << " colours\n";
  return 0;
}
