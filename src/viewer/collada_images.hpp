// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The texture images of a COLLADA mesh as the browser receives them. A `.dae` file names its
/// images in `<library_images>` (`<image><init_from>file.png</init_from>` in COLLADA 1.4,
/// `<init_from><ref>file.png</ref></init_from>` in 1.5), relative to the file, as an absolute
/// path or as a `file://` URI, percent-encoded. The viewer serves each image it can read under a
/// URL of its own and writes that URL into the document, so the browser never names a file on the
/// server's disk and asks for nothing the server did not choose to publish.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux::viewer {

/// The local file an `<init_from>` reference names, resolved against the document's folder:
/// percent escapes decoded, `file://` (and `file://localhost`) stripped. Empty when the reference
/// names something else (`http:` and other URL schemes, an empty name).
[[nodiscard]] std::filesystem::path collada_image_file(std::string_view reference,
                                                       const std::filesystem::path& dae_folder);

/// Why an image file may not be served, or nothing when it may: it must be a regular file (not
/// a symbolic link), with a .png, .jpg or .jpeg name and the signature of that format, and no
/// larger than `max_bytes`.
[[nodiscard]] std::optional<std::string> image_file_problem(const std::filesystem::path& file,
                                                            std::size_t max_bytes);

/// Serves an image file: returns its URL, or nothing with the reason in `why` when it may not be
/// served.
using ImagePublisher =
    std::function<std::optional<std::string>(const std::filesystem::path& file, std::string& why)>;

/// Rewrites every image reference of the COLLADA document `xml` (read from `dae_file`) to the URL
/// `publish` gives. An image it gives none is removed from the document (the mesh is then drawn
/// without that texture), with a line in `warnings` naming `what`, the reference and the reason.
/// Comments are removed (they may name folders on the server). Throws reuleaux::Error naming
/// `what` when the XML does not parse.
[[nodiscard]] std::string rewrite_collada_images(std::string_view xml,
                                                 const std::filesystem::path& dae_file,
                                                 const std::string& what,
                                                 const ImagePublisher& publish,
                                                 std::vector<std::string>& warnings);

}  // namespace reuleaux::viewer
