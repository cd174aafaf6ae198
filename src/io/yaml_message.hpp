// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// yaml-cpp's exceptions in words for the user of a task, scene or allowed-collision file.

#include <yaml-cpp/exceptions.h>

#include <string>

namespace reuleaux::io {

/// What went wrong, without yaml-cpp's internal wording ("operator[] call on a scalar" becomes
/// "expected a map, found a single value").
[[nodiscard]] std::string yaml_structure_message(const YAML::Exception& e);

/// "SOURCE: malformed YAML at line N: ..." for a file that failed to parse, else
/// "SOURCE: line N: " + yaml_structure_message(e) for one whose structure is not the expected one.
[[nodiscard]] std::string yaml_error(const std::string& source, const YAML::Exception& e);

}  // namespace reuleaux::io
