// SPDX-License-Identifier: BSD-3-Clause
#include "decode.hpp"

#include <cairo.h>
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

namespace reuleaux::test {

plot::Rgb Image::at(int x, int y) const {
  const std::uint32_t p = argb[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                               static_cast<std::size_t>(x)];
  return {static_cast<std::uint8_t>((p >> 16U) & 0xFFU),
          static_cast<std::uint8_t>((p >> 8U) & 0xFFU), static_cast<std::uint8_t>(p & 0xFFU)};
}

plot::Rgb Image::at_point(double x, double y) const {
  return at(static_cast<int>(std::floor(x)), static_cast<int>(std::floor(y)));
}

bool Image::contains(const plot::Rgb& c) const {
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (at(x, y) == c) {
        return true;
      }
    }
  }
  return false;
}

std::optional<Image> load_png(const std::filesystem::path& path) {
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> s(
      cairo_image_surface_create_from_png(path.c_str()), &cairo_surface_destroy);
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS) {
    return std::nullopt;
  }
  const cairo_format_t format = cairo_image_surface_get_format(s.get());
  if (format != CAIRO_FORMAT_ARGB32 && format != CAIRO_FORMAT_RGB24) {
    return std::nullopt;
  }
  cairo_surface_flush(s.get());
  Image image;
  image.width = cairo_image_surface_get_width(s.get());
  image.height = cairo_image_surface_get_height(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  image.argb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(
        image.argb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width),
        data + static_cast<std::ptrdiff_t>(y) * stride,
        static_cast<std::size_t>(image.width) * sizeof(std::uint32_t));
  }
  return image;
}

namespace {

// "fill:rgb(86.27451%,15.686275%,15.686275%)" in a style attribute.
std::optional<plot::Rgb> fill_of(const std::string& style) {
  const std::size_t at = style.find("fill:rgb(");
  if (at == std::string::npos) {
    return std::nullopt;
  }
  std::istringstream in(style.substr(at + 9));
  std::array<double, 3> percent{};
  char sep = 0;
  in >> percent[0] >> sep >> sep >> percent[1] >> sep >> sep >> percent[2];
  if (!in) {
    return std::nullopt;
  }
  const auto byte = [](double p) { return static_cast<std::uint8_t>(std::lround(p * 2.55)); };
  return plot::Rgb{byte(percent[0]), byte(percent[1]), byte(percent[2])};
}

}  // namespace

std::optional<SvgPicture> load_svg(const std::filesystem::path& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    return std::nullopt;
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "svg") != 0) {
    return std::nullopt;
  }
  SvgPicture svg;
  svg.width = std::atof(root->Attribute("width") != nullptr ? root->Attribute("width") : "0");
  svg.height = std::atof(root->Attribute("height") != nullptr ? root->Attribute("height") : "0");
  // Depth-first over every element: cairo nests drawing in groups.
  std::vector<const tinyxml2::XMLElement*> stack{root};
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr;
         c = c->NextSiblingElement()) {
      stack.push_back(c);
    }
    if (std::strcmp(e->Name(), "path") != 0 || e->Attribute("style") == nullptr ||
        e->Attribute("d") == nullptr) {
      continue;
    }
    const std::optional<plot::Rgb> colour = fill_of(e->Attribute("style"));
    if (!colour) {
      continue;
    }
    SvgFill f;
    f.colour = *colour;
    f.x_min = f.y_min = std::numeric_limits<double>::infinity();
    f.x_max = f.y_max = -std::numeric_limits<double>::infinity();
    std::istringstream d(e->Attribute("d"));
    std::string token;
    std::vector<double> numbers;
    while (d >> token) {
      if (std::isalpha(static_cast<unsigned char>(token[0])) == 0) {
        numbers.push_back(std::atof(token.c_str()));
      }
    }
    for (std::size_t i = 0; i + 1 < numbers.size(); i += 2) {
      f.x_min = std::min(f.x_min, numbers[i]);
      f.x_max = std::max(f.x_max, numbers[i]);
      f.y_min = std::min(f.y_min, numbers[i + 1]);
      f.y_max = std::max(f.y_max, numbers[i + 1]);
    }
    svg.fills.push_back(f);
  }
  return svg;
}

}  // namespace reuleaux::test
