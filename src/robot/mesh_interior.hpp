// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// What lies certainly inside the solid a closed triangle mesh bounds: inner spheres and a grid
// of interior cells. Two solids whose inner spheres overlap, or one of whose points lies in the
// other's interior cells, certainly overlap; this settles most contacts without a
// triangle-level test.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/mesh.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace reuleaux::detail {

struct InnerSphere {
  Vector3 centre = Vector3::Zero();
  double radius = 0.0;
};

/// Cells of a regular grid over a mesh's bounding box that lie entirely inside its solid.
struct InteriorGrid {
  Vector3 origin = Vector3::Zero();  ///< corner of cell (0, 0, 0)
  double cell = 0.0;                 ///< edge length (m)
  std::array<int, 3> dims{};
  std::vector<std::uint8_t> inside;  ///< 1 for a cell entirely inside, x fastest

  [[nodiscard]] bool empty() const noexcept { return inside.empty(); }
  /// True when p lies in a cell entirely inside the solid (false outside the grid).
  [[nodiscard]] bool contains(const Vector3& p) const noexcept {
    const Vector3 g = (p - origin) / cell;
    if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.z() >= 0.0 && g.x() < dims[0] && g.y() < dims[1] &&
          g.z() < dims[2])) {
      return false;
    }
    const auto i = static_cast<std::size_t>(g.x());
    const auto j = static_cast<std::size_t>(g.y());
    const auto k = static_cast<std::size_t>(g.z());
    const auto nx = static_cast<std::size_t>(dims[0]);
    const auto ny = static_cast<std::size_t>(dims[1]);
    return inside[(k * ny + j) * nx + i] != 0;
  }
};

/// True when every edge of the mesh, with vertices identified by position, is shared by exactly
/// two triangles: the mesh bounds a solid.
[[nodiscard]] bool is_closed(const TriangleMesh& mesh);

/// True when `p` lies inside the solid bounded by the closed mesh: the parities of the
/// crossings of rays from p along +z and +x must agree (a disagreement, from a ray grazing an
/// edge, counts as outside).
[[nodiscard]] bool inside_closed_mesh(const TriangleMesh& mesh, const Vector3& p);

/// Distance from p to the nearest triangle of the mesh (m).
[[nodiscard]] double distance_to_surface(const TriangleMesh& mesh, const Vector3& p);

/// Up to `max_spheres` spheres inside the solid, largest first: the centres come from a grid of
/// about `grid_points` points over the mesh's bounding box, each sphere's radius is its
/// centre's distance to the surface (less a margin of 1e-9 m), and a centre is skipped when it
/// lies inside a sphere already chosen. Empty when the mesh is not closed.
[[nodiscard]] std::vector<InnerSphere> inner_spheres(const TriangleMesh& mesh,
                                                     std::size_t max_spheres,
                                                     std::size_t grid_points);

/// The interior cells of a closed mesh on a grid of at most about `max_cells` cells (at least
/// six across the thinnest side when that fits): a cell counts when the ray along z through
/// its centre column finds its centre inside and no triangle's bounding box, grown by a cell
/// edge, contains the centre (so the whole cell is farther than its half diagonal from the
/// surface). Empty when the mesh is not closed.
[[nodiscard]] InteriorGrid interior_grid(const TriangleMesh& mesh, std::size_t max_cells);

/// Up to `max_points` of the mesh's distinct vertices, spread over its vertex list: points of
/// the solid that probe another solid's interior.
[[nodiscard]] std::vector<Vector3> probe_points(const TriangleMesh& mesh, std::size_t max_points);

}  // namespace reuleaux::detail
