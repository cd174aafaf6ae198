// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Convex hull of a point set (qhull), as triangles wound counter-clockwise seen from outside.

#include "reuleaux/robot/mesh.hpp"

#include <optional>
#include <vector>

namespace reuleaux::detail {

/// The hull's vertices and outward-wound triangles; nothing when the points span no volume
/// (fewer than four points, or all on a plane) or qhull fails.
[[nodiscard]] std::optional<TriangleMesh> convex_hull(const std::vector<Vector3>& points);

}  // namespace reuleaux::detail
