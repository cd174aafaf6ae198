// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading a semantic robot description (SRDF).

#include "reuleaux/robot/robot_model.hpp"
#include "reuleaux/robot/semantic_model.hpp"

#include <filesystem>

namespace reuleaux::io {

/// Reads an SRDF and checks every link and joint it names against `model`. Throws
/// reuleaux::Error naming the file, the element and the unknown name, or the XML error and line.
[[nodiscard]] SemanticModel load_srdf(const std::filesystem::path& file, const RobotModel& model);

/// As load_srdf, from XML text; `source` names it in messages.
[[nodiscard]] SemanticModel parse_srdf(std::string_view xml, const std::string& source,
                                       const RobotModel& model);

}  // namespace reuleaux::io
