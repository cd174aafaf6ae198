// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A cairo drawing surface that becomes a PNG or SVG file: drawn and encoded in memory, then
// written atomically (io::write_text_file_atomically) by finish().

#include "reuleaux/plot/picture.hpp"

#include <cairo.h>

#include <filesystem>
#include <memory>
#include <string>

namespace reuleaux::plot::detail {

class Canvas {
 public:
  /// A blank white canvas of `size` for `path`. Throws reuleaux::Error for an unknown
  /// extension, a folder, or a folder that does not exist.
  Canvas(const std::filesystem::path& path, const PictureSize& size);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  Canvas(Canvas&&) = delete;
  Canvas& operator=(Canvas&&) = delete;

  [[nodiscard]] cairo_t* cr() const noexcept { return cr_.get(); }
  [[nodiscard]] PictureFormat format() const noexcept { return format_; }

  /// Encodes the picture and writes it to the output path. Throws reuleaux::Error naming the
  /// file when drawing or writing failed.
  void finish();

 private:
  struct SurfaceDeleter {
    void operator()(cairo_surface_t* s) const noexcept { cairo_surface_destroy(s); }
  };
  struct ContextDeleter {
    void operator()(cairo_t* c) const noexcept { cairo_destroy(c); }
  };

  std::filesystem::path path_;
  PictureFormat format_;
  std::string encoded_;  ///< the file's bytes, as cairo writes them
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
  std::unique_ptr<cairo_t, ContextDeleter> cr_;
};

}  // namespace reuleaux::plot::detail
