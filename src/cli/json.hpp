// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// JSON output of the commands (--json): one ordered document per command on standard output.
// The schemas are in docs/json.md.

#include "reuleaux/core/types.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace reuleaux::cli {

using Json = nlohmann::ordered_json;

/// {"position": [x, y, z], "orientation_xyzw": [qx, qy, qz, qw]} (m, unit quaternion).
[[nodiscard]] Json pose_json(const Pose& T);

/// A joint vector as an array.
[[nodiscard]] Json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v);

/// "xyz 0.1 0 0.3 m, quaternion xyzw 0 0 0 1" for people.
[[nodiscard]] std::string pose_text(const Pose& T);

}  // namespace reuleaux::cli
