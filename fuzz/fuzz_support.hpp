// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Shared pieces of the fuzz targets: the input as text or as a temporary file, and the rule
/// that only reuleaux::Error may leave a parser (anything else is a finding).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace reuleaux::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The input written to a file of this process (for readers that take a path), removed when
/// it goes out of scope.
class TempFile {
 public:
  TempFile(const std::uint8_t* data, std::size_t size, std::string_view extension)
      : path_(std::filesystem::temp_directory_path() /
              ("reuleaux_fuzz_" + std::to_string(::getpid()) + std::string(extension))) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

/// A broken invariant found by a target: abort so that libFuzzer records the input.
[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

}  // namespace reuleaux::fuzz
