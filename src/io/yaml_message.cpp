// SPDX-License-Identifier: BSD-3-Clause
#include "yaml_message.hpp"

#include <string_view>

namespace reuleaux::io {

std::string yaml_structure_message(const YAML::Exception& e) {
  const std::string_view subscript = YAML::ErrorMsg::BAD_SUBSCRIPT;
  if (e.msg.starts_with(subscript)) {
    // "operator[] call on a scalar (key: "frame")": keep the key.
    return "expected a map, found a single value" + e.msg.substr(subscript.size());
  }
  if (e.msg == YAML::ErrorMsg::BAD_CONVERSION || e.msg.starts_with("bad conversion")) {
    return "a value has the wrong type";
  }
  if (e.msg == YAML::ErrorMsg::INVALID_NODE || e.msg.starts_with("invalid node")) {
    return "a required entry is missing";
  }
  if (dynamic_cast<const YAML::ParserException*>(&e) != nullptr) {
    return "malformed YAML: " + e.msg;
  }
  return "unexpected structure: " + e.msg;
}

std::string yaml_error(const std::string& source, const YAML::Exception& e) {
  if (dynamic_cast<const YAML::ParserException*>(&e) != nullptr) {
    return source + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg;
  }
  std::string out = source + ": ";
  if (e.mark.line >= 0) {
    out += "line " + std::to_string(e.mark.line + 1) + ": ";
  }
  return out + yaml_structure_message(e);
}

}  // namespace reuleaux::io
