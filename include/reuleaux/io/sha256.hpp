// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// SHA-256 (FIPS 180-4), used to record which robot description a map was made from.

#include <filesystem>
#include <string>
#include <string_view>

namespace reuleaux::io {

/// Lower-case hex SHA-256 digest of `data`.
[[nodiscard]] std::string sha256_hex(std::string_view data);

/// Lower-case hex SHA-256 digest of a file's bytes. Throws reuleaux::Error naming the file when
/// it cannot be read.
[[nodiscard]] std::string file_sha256(const std::filesystem::path& path);

}  // namespace reuleaux::io
