// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Everything the viewer serves, held in memory under the URL path it is served at. The server
/// answers a request only by looking its path up here, so no request path ever reaches the file
/// system.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace reuleaux::viewer {

/// One served document.
struct Resource {
  std::string content_type;
  std::string body;
};

/// URL path (e.g. "/api/scene") to resource.
using ResourceTable = std::map<std::string, Resource, std::less<>>;

/// The MIME type the viewer serves a file of this extension (".js", ".stl", ...) as;
/// "application/octet-stream" for unknown extensions.
[[nodiscard]] std::string content_type_for(std::string_view extension);

/// `text` with ASCII capitals made small (file extensions, URI schemes).
[[nodiscard]] std::string ascii_lower(std::string_view text);

/// The extension of `file` in small letters, with its dot (".dae"); empty when it has none.
[[nodiscard]] std::string lower_extension(const std::filesystem::path& file);

/// Reads a whole file. Throws reuleaux::Error naming `what` and the file when it cannot be read
/// or is larger than `max_bytes`.
[[nodiscard]] std::string read_file_bytes(const std::filesystem::path& file,
                                          const std::string& what, std::size_t max_bytes);

/// Adds every regular file under `dir` (recursively; symbolic links are skipped, so nothing
/// outside the folder is reached) as "/" + its relative path, and "/" for "index.html". Throws
/// reuleaux::Error when `dir` is not a folder holding index.html.
void add_asset_folder(ResourceTable& table, const std::filesystem::path& dir);

}  // namespace reuleaux::viewer
