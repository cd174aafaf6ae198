// SPDX-License-Identifier: BSD-3-Clause
#include "canvas.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include <cairo-svg.h>

#include <string>
#include <system_error>

namespace reuleaux::plot::detail {
namespace {

/// cairo's stream writer: appends to the std::string passed as closure.
cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Canvas::Canvas(const std::filesystem::path& path, const PictureSize& size)
    : path_(path), format_(picture_format(path)) {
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
    surface_.reset(
        cairo_svg_surface_create_for_stream(append, &encoded_, size.width_px, size.height_px));
  }
  if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS) {
    throw Error(path.string() + ": cannot create the picture (" +
                cairo_status_to_string(cairo_surface_status(surface_.get())) + ")");
  }
  cr_.reset(cairo_create(surface_.get()));
  cairo_set_source_rgb(cr_.get(), 1.0, 1.0, 1.0);
  cairo_paint(cr_.get());
}

Canvas::~Canvas() = default;

void Canvas::finish() {
  cairo_status_t status = cairo_status(cr_.get());
  cr_.reset();
  if (status == CAIRO_STATUS_SUCCESS) {
    if (format_ == PictureFormat::Png) {
      cairo_surface_flush(surface_.get());
      status = cairo_surface_write_to_png_stream(surface_.get(), append, &encoded_);
    } else {
      cairo_surface_finish(surface_.get());
      status = cairo_surface_status(surface_.get());
    }
  }
  surface_.reset();
  if (status != CAIRO_STATUS_SUCCESS) {
    throw Error(path_.string() + ": cannot write the picture (" + cairo_status_to_string(status) +
                ")");
  }
  io::write_text_file_atomically(path_, encoded_);
}

}  // namespace reuleaux::plot::detail
