// SPDX-License-Identifier: BSD-3-Clause
#include "viewer/collada_images.hpp"

#include "reuleaux/core/error.hpp"

#include "viewer/resource_table.hpp"
#include "viewer/urdf_rewrite.hpp"
#include <tinyxml2.h>

#include <array>
#include <fstream>

namespace reuleaux::viewer {

namespace {

namespace fs = std::filesystem;

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

/// %XX escapes decoded; a '%' not followed by two hex digits stays as it is.
std::string percent_decoded(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      const int hi = hex_value(s[i + 1]);
      const int lo = hex_value(s[i + 2]);
      if (hi >= 0 && lo >= 0) {
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
        continue;
      }
    }
    out += s[i];
  }
  return out;
}

/// The element holding the reference text of an <image>: its <init_from> (1.4) or the <ref>
/// inside it (1.5).
tinyxml2::XMLElement* reference_element(tinyxml2::XMLElement& image) {
  tinyxml2::XMLElement* init = image.FirstChildElement("init_from");
  if (init == nullptr) {
    return nullptr;
  }
  tinyxml2::XMLElement* ref = init->FirstChildElement("ref");
  return ref != nullptr ? ref : init;
}

void collect_images(tinyxml2::XMLElement& element, std::vector<tinyxml2::XMLElement*>& out) {
  for (tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    if (std::string_view(child->Name()) == "image") {
      out.push_back(child);
    } else {
      collect_images(*child, out);
    }
  }
}

}  // namespace

fs::path collada_image_file(std::string_view reference, const fs::path& dae_folder) {
  std::string_view ref = trimmed(reference);
  if (ref.empty()) {
    return {};
  }
  const std::string scheme_lower = ascii_lower(ref.substr(0, 17));
  if (scheme_lower.rfind("file://localhost/", 0) == 0) {
    ref.remove_prefix(16);
  } else if (scheme_lower.rfind("file://", 0) == 0) {
    ref.remove_prefix(7);
  } else if (scheme_lower.rfind("file:", 0) == 0) {
    ref.remove_prefix(5);
  } else {
    // Any other scheme ("http:", "data:", ...) names no local file. A drive letter or a plain
    // name has no "scheme:" of two or more letters before its first '/'.
    const auto colon = ref.find(':');
    const auto slash = ref.find('/');
    if (colon != std::string_view::npos && colon >= 2 &&
        (slash == std::string_view::npos || colon < slash)) {
      return {};
    }
  }
  const fs::path file(percent_decoded(ref));
  if (file.empty()) {
    return {};
  }
  return (file.is_absolute() ? file : dae_folder / file).lexically_normal();
}

std::optional<std::string> image_file_problem(const fs::path& file, std::size_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(file, ec);
  if (ec || !fs::exists(status)) {
    return std::string("no such file");
  }
  if (fs::is_symlink(status)) {
    return std::string("a symbolic link (the viewer serves only regular files)");
  }
  if (!fs::is_regular_file(status)) {
    return std::string("not a regular file");
  }
  const std::string ext = lower_extension(file);
  const bool png = ext == ".png";
  if (!png && ext != ".jpg" && ext != ".jpeg") {
    return "its extension '" + ext + "' is not .png, .jpg or .jpeg";
  }
  const auto size = fs::file_size(file, ec);
  if (ec) {
    return "cannot read its size: " + ec.message();
  }
  if (size > max_bytes) {
    return std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
           " the viewer serves";
  }
  std::array<unsigned char, 8> head{};
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  static constexpr std::array<unsigned char, 8> kPng{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png) {
    if (got < kPng.size() || head != kPng) {
      return std::string("not a PNG file (no PNG signature)");
    }
  } else if (got < 3 || head[0] != 0xff || head[1] != 0xd8 || head[2] != 0xff) {
    return std::string("not a JPEG file (no JPEG signature)");
  }
  return std::nullopt;
}

std::string rewrite_collada_images(std::string_view xml, const fs::path& dae_file,
                                   const std::string& what, const ImagePublisher& publish,
                                   std::vector<std::string>& warnings) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(what + ": not valid XML: " + doc.ErrorStr());
  }
  tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) {
    throw Error(what + ": an empty document");
  }
  std::vector<tinyxml2::XMLElement*> images;
  collect_images(*root, images);
  for (tinyxml2::XMLElement* image : images) {
    tinyxml2::XMLElement* ref = reference_element(*image);
    const char* text = ref == nullptr ? nullptr : ref->GetText();
    const std::string reference(trimmed(text == nullptr ? "" : text));
    const char* id = image->Attribute("id");
    const std::string label = "image '" + std::string(id == nullptr ? "" : id) + "'";
    std::string why;
    std::optional<std::string> url;
    if (reference.empty()) {
      why = "it names no file";
    } else {
      const fs::path file = collada_image_file(reference, dae_file.parent_path());
      if (file.empty()) {
        why = "'" + reference + "' is not a local file";
      } else {
        url = publish(file, why);
        if (!url) {
          why = "'" + reference + "' (" + file.string() + "): " + why;
        }
      }
    }
    if (url) {
      ref->SetText(url->c_str());
    } else {
      warnings.push_back(what + ": " + label + " is drawn without its texture: " + why);
      image->Parent()->DeleteChild(image);
    }
  }
  remove_comments(doc);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

}  // namespace reuleaux::viewer
