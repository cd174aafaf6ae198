// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// The verified low-level steps of atomic writes, on POSIX file descriptors.

#include <filesystem>
#include <string>
#include <string_view>

namespace reuleaux::io::detail {

/// The reason for the errno value `error`, with a hint when the disk is full or a file size
/// limit was hit, e.g. "No space left on device (disk full?)".
[[nodiscard]] std::string errno_reason(int error);

/// Writes all of `bytes` to `fd`, continuing after short writes and interruptions. Throws
/// reuleaux::Error "<shown>: cannot write the file: <reason>" when the system refuses.
void write_all(int fd, std::string_view bytes, const std::filesystem::path& shown);

/// Flushes `fd` to disk and closes it (it is closed in every case). Throws reuleaux::Error
/// naming `shown` and the reason when either fails.
void sync_and_close(int fd, const std::filesystem::path& shown);

}  // namespace reuleaux::io::detail
