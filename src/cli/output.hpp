// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Text files written by the commands.

#include <filesystem>
#include <string>

namespace reuleaux::cli {

/// Writes text to `path` atomically (partial file + rename). Throws reuleaux::Error.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace reuleaux::cli
