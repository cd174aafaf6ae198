// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// One self-contained HTML page: the viewer's script and style inlined and every served
/// resource embedded (base64), so the page opens from a file with no server.

#include "viewer/resource_table.hpp"

#include <filesystem>
#include <string>

namespace reuleaux::viewer {

/// The page. `table` must hold the viewer's assets (/assets/viewer.js, /assets/viewer.css)
/// and the view's content; the page's script reads the content from the element
/// `<script id="reuleaux-data" type="application/json">` instead of fetching it. Throws
/// reuleaux::Error when an asset is missing.
[[nodiscard]] std::string export_html(const ResourceTable& table);

/// Writes export_html(table) to `file`. Throws reuleaux::Error naming the file when it cannot be
/// written.
void save_html(const ResourceTable& table, const std::filesystem::path& file);

/// Standard base64 (RFC 4648, with padding).
[[nodiscard]] std::string base64(std::string_view bytes);

}  // namespace reuleaux::viewer
