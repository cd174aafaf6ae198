// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/resource_table.hpp"

#include "reuleaux/core/error.hpp"

#include <array>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

namespace reuleaux::viewer {

namespace {

// The viewer's own files are small; meshes and maps are bounded by the loaders' limits.
constexpr std::size_t kMaxAssetBytes = std::size_t{64} << 20;

}  // namespace

std::string content_type_for(std::string_view extension) {
  static constexpr std::array<std::pair<std::string_view, std::string_view>, 16> kTypes{{
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".map", "application/json"},
      {".png", "image/png"},
      {".jpg", "image/jpeg"},
      {".jpeg", "image/jpeg"},
      {".svg", "image/svg+xml"},
      {".urdf", "application/xml"},
      {".xml", "application/xml"},
      {".stl", "model/stl"},
      {".dae", "model/vnd.collada+xml"},
      {".obj", "model/obj"},
      {".bin", "application/octet-stream"},
      {".txt", "text/plain; charset=utf-8"},
  }};
  const std::string lower = ascii_lower(extension);
  for (const auto& [ext, type] : kTypes) {
    if (lower == ext) {
      return std::string(type);
    }
  }
  return "application/octet-stream";
}

std::string ascii_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    c = c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  }
  return out;
}

std::string lower_extension(const std::filesystem::path& file) {
  return ascii_lower(file.extension().string());
}

std::string read_file_bytes(const std::filesystem::path& file, const std::string& what,
                            std::size_t max_bytes) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) {
    throw Error(what + ": cannot read '" + file.string() + "': " + ec.message());
  }
  if (size > max_bytes) {
    throw Error(what + ": '" + file.string() + "' is " + std::to_string(size) +
                " bytes, more than the " + std::to_string(max_bytes) + " the viewer serves");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw Error(what + ": cannot open '" + file.string() + "'");
  }
  std::ostringstream out;
  out << in.rdbuf();
  if (!in && !in.eof()) {
    throw Error(what + ": reading '" + file.string() + "' failed");
  }
  return std::move(out).str();
}

void add_asset_folder(ResourceTable& table, const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir / "index.html", ec)) {
    throw Error("viewer assets: '" + dir.string() + "' holds no index.html");
  }
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) {
      continue;
    }
    const std::filesystem::path rel = std::filesystem::relative(it->path(), dir, ec);
    if (ec) {
      break;
    }
    Resource r{content_type_for(rel.extension().string()),
               read_file_bytes(it->path(), "viewer assets", kMaxAssetBytes)};
    std::string url(1, '/');
    url += rel.generic_string();
    table[url] = std::move(r);
  }
  if (ec) {
    throw Error("viewer assets: cannot list '" + dir.string() + "': " + ec.message());
  }
  table["/"] = table.at("/index.html");
}

}  // namespace reuleaux::viewer
