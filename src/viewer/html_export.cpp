// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/html_export.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

namespace reuleaux::viewer {

namespace {

const Resource& asset(const ResourceTable& table, const std::string& path) {
  const auto it = table.find(path);
  if (it == table.end()) {
    throw Error("view --export: the viewer asset '" + path + "' is missing");
  }
  return it->second;
}

/// Replaces every `from` in `text` by `to`.
std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// Script text inside a <script> element must neither close it nor open an HTML comment; the
/// escaped forms mean the same in JavaScript strings and regular expressions.
std::string script_text(const std::string& js) {
  return replace_all(replace_all(js, "</script", "<\\/script"), "<!--", "<\\!--");
}

/// JSON holds '<' only inside strings, where \u003c means the same.
std::string json_text(const std::string& json) { return replace_all(json, "<", "\\u003c"); }

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto n = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]) << 16U |
                                              static_cast<unsigned char>(bytes[i + 1]) << 8U |
                                              static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[(n >> 18U) & 63U];
    out += kAlphabet[(n >> 12U) & 63U];
    out += kAlphabet[(n >> 6U) & 63U];
    out += kAlphabet[n & 63U];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t first = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t second = two ? static_cast<unsigned char>(bytes[i + 1]) : 0U;
    const std::uint32_t n = first << 16U | second << 8U;
    out += kAlphabet[(n >> 18U) & 63U];
    out += kAlphabet[(n >> 12U) & 63U];
    out += two ? kAlphabet[(n >> 6U) & 63U] : '=';
    out += '=';
  }
  return out;
}

std::string export_html(const ResourceTable& table) {
  const std::string& script = asset(table, "/assets/viewer.js").body;
  const std::string& style = asset(table, "/assets/viewer.css").body;
  nlohmann::json data = nlohmann::json::object();
  for (const auto& [path, resource] : table) {
    if (path.rfind("/api/", 0) == 0 || path.rfind("/robot/", 0) == 0 ||
        path.rfind("/scene/", 0) == 0) {
      data[path] = {{"type", resource.content_type}, {"base64", base64(resource.body)}};
    }
  }
  std::string page;
  page.reserve(script.size() + style.size() + 256);
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>Reuleaux viewer</title>\n<style>\n";
  page += replace_all(style, "</style", "<\\/style");
  page += "\n</style>\n</head>\n<body>\n<script id=\"reuleaux-data\" type=\"application/json\">";
  page += json_text(data.dump());
  page += "</script>\n<script>\n";
  page += script_text(script);
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

void save_html(const ResourceTable& table, const std::filesystem::path& file) {
  // Written under a temporary name and renamed when complete: a failed or interrupted export
  // leaves no half-written page.
  io::write_text_file_atomically(file, export_html(table));
}

}  // namespace reuleaux::viewer
