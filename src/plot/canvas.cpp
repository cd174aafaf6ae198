// SPDX-License-Identifier: BSD-3-Clause
#include "canvas.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"

#include <cairo-svg.h>

#include <string>
#include <system_error>

namespace reuleaux::plot::detail {

Canvas::Canvas(const std::filesystem::path& path, const PictureSize& size)
    : path_(path), partial_(io::partial_path(path)), format_(picture_format(path)) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(path.string() + ": is a folder; give a picture file name");
  }
  const std::filesystem::path folder = path.parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec)) {
    throw Error(path.string() + ": cannot create the picture: folder '" + folder.string() +
                "' does not exist");
  }
  if (format_ == PictureFormat::Png) {
    surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size.width_px, size.height_px));
  } else {
    surface_.reset(cairo_svg_surface_create(partial_.c_str(), size.width_px, size.height_px));
  }
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_.get()));
    std::filesystem::remove(partial_, ec);
    throw Error(path.string() + ": cannot create the picture (" + why +
                "; does its folder exist and is it writable?)");
  }
  cr_.reset(cairo_create(surface_.get()));
  cairo_set_source_rgb(cr_.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr_.get());
}

Canvas::~Canvas() {
  if (!finished_) {
    // Drawing was abandoned (an exception): no partial file stays behind.
    cr_.reset();
    surface_.reset();
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
  }
}

void Canvas::finish() {
  finished_ = true;
  cairo_status_t status = cairo_status(cr_.get());
  cr_.reset();
  if (status == CAIRO_STATUS_SUCCESS) {
    if (format_ == PictureFormat::Png) {
      cairo_surface_flush(surface_.get());
      status = cairo_surface_write_to_png(surface_.get(), partial_.c_str());
    } else {
      cairo_surface_finish(surface_.get());
      status = cairo_surface_status(surface_.get());
    }
  }
  surface_.reset();
  std::error_code ec;
  if (status != CAIRO_STATUS_SUCCESS) {
    std::filesystem::remove(partial_, ec);
    throw Error(path_.string() + ": cannot write the picture (" + cairo_status_to_string(status) +
                ")");
  }
  std::filesystem::rename(partial_, path_, ec);
  if (ec) {
    std::filesystem::remove(partial_, ec);
    throw Error(path_.string() + ": cannot move the finished picture into place");
  }
}

}  // namespace reuleaux::plot::detail
