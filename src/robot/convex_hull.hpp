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

/// Volume enclosed by a closed, outward-wound triangle mesh (m^3).
[[nodiscard]] double enclosed_volume(const TriangleMesh& mesh) noexcept;

/// Convex pieces whose union covers every triangle of `mesh`: the mesh's triangles are split in
/// two along an axis (by their centroids) while that shrinks the summed hull volume to at most
/// `keep_fraction` of the undivided hull's, down to `max_depth` levels (at most 2^max_depth
/// pieces). Empty when the mesh spans no volume.
[[nodiscard]] std::vector<TriangleMesh> convex_pieces(const TriangleMesh& mesh, int max_depth,
                                                      double keep_fraction);

}  // namespace reuleaux::detail
