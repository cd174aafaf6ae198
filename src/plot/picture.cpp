// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/plot/picture.hpp"

#include "reuleaux/core/error.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

namespace reuleaux::plot {

PictureFormat picture_format(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") {
    return PictureFormat::Png;
  }
  if (ext == ".svg") {
    return PictureFormat::Svg;
  }
  throw Error(path.string() + ": unknown picture format '" + (ext.empty() ? "(none)" : ext) +
              "' (expected .png or .svg)");
}

namespace {

bool parse_edge(std::string_view text, int& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc{} && ptr == end;
}

}  // namespace

PictureSize parse_picture_size(std::string_view text) {
  const std::size_t x = text.find_first_of("xX");
  PictureSize size;
  if (x == std::string_view::npos || !parse_edge(text.substr(0, x), size.width_px) ||
      !parse_edge(text.substr(x + 1), size.height_px)) {
    throw Error("picture size '" + std::string(text) +
                "': expected WIDTHxHEIGHT in pixels, e.g. "
                "900x700");
  }
  for (const int edge : {size.width_px, size.height_px}) {
    if (edge < kMinPictureEdgePx || edge > kMaxPictureEdgePx) {
      throw Error("picture size '" + std::string(text) + "': " + std::to_string(edge) +
                  " px is outside [" + std::to_string(kMinPictureEdgePx) + ", " +
                  std::to_string(kMaxPictureEdgePx) + "]");
    }
  }
  return size;
}

}  // namespace reuleaux::plot
