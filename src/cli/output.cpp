// SPDX-License-Identifier: BSD-3-Clause
#include "output.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/map_file.hpp"

#include <fstream>

namespace reuleaux::cli {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = io::partial_path(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error(path.string() +
                  ": cannot create the file (does its folder exist and is it writable?)");
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Error(path.string() + ": cannot write the file (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(path.string() + ": cannot move the finished file into place");
  }
}

}  // namespace reuleaux::cli
