// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Reading checked fields of JSON documents (placement results, endpoint requests) and writing
/// poses, with errors that name the document, the item and the value.

#include "reuleaux/core/types.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace reuleaux::viewer {

/// Field `key` of `obj`; throws reuleaux::Error naming `where` and the key when it is missing or
/// not of the kind `is_kind` (e.g. &nlohmann::json::is_array) accepts.
[[nodiscard]] const nlohmann::json& json_field(const nlohmann::json& obj, const char* key,
                                               bool (nlohmann::json::*is_kind)() const noexcept,
                                               const std::string& where);

/// `array` as `expected` finite numbers; throws reuleaux::Error naming `where` and the value.
[[nodiscard]] Eigen::VectorXd json_numbers(const nlohmann::json& array, std::size_t expected,
                                           const std::string& where);

/// {"position": [x, y, z], "orientation_xyzw": [x, y, z, w]} (a unit quaternion within 1e-3,
/// normalised) as a pose; throws reuleaux::Error naming `where` and the value.
[[nodiscard]] Pose json_pose(const nlohmann::json& obj, const std::string& where);

/// A vector as a JSON array of numbers.
[[nodiscard]] nlohmann::json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v);

/// A pose as {"position", "orientation_xyzw"}.
[[nodiscard]] nlohmann::json pose_json(const Pose& T);

}  // namespace reuleaux::viewer
