// SPDX-License-Identifier: BSD-3-Clause
#include "mesh_interior.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>

namespace reuleaux::detail {

namespace {

// Vertex indices identified by position (meshes read from STL repeat each vertex per triangle).
std::vector<std::uint32_t> welded_indices(const TriangleMesh& mesh) {
  std::map<std::array<double, 3>, std::uint32_t> ids;
  std::vector<std::uint32_t> out(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vector3& p = mesh.vertices[v];
    const auto [it, added] = ids.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                         static_cast<std::uint32_t>(ids.size()));
    out[v] = it->second;
  }
  return out;
}

// Where the line through p along coordinate `axis` crosses triangle abc.
enum class Crossing { Miss, Hit, Ambiguous };

Crossing line_crossing(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& p,
                       int axis, double& at) noexcept {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  // Signed areas of the projected sub-triangles around (p_u, p_v).
  const auto area = [&](const Vector3& x, const Vector3& y) {
    return (x[u] - p[u]) * (y[v] - p[v]) - (x[v] - p[v]) * (y[u] - p[u]);
  };
  const double wa = area(b, c);
  const double wb = area(c, a);
  const double wc = area(a, b);
  const double scale = std::abs(wa) + std::abs(wb) + std::abs(wc);
  if (scale == 0.0) {
    return Crossing::Miss;  // the triangle projects to a point
  }
  const double eps = 1e-12 * scale;
  const bool all_positive = wa > eps && wb > eps && wc > eps;
  const bool all_negative = wa < -eps && wb < -eps && wc < -eps;
  if (all_positive || all_negative) {
    at = (wa * a[axis] + wb * b[axis] + wc * c[axis]) / (wa + wb + wc);
    return Crossing::Hit;
  }
  const bool outside = (wa < -eps || wb < -eps || wc < -eps) && (wa > eps || wb > eps || wc > eps);
  // Otherwise on an edge or a vertex, or the triangle is seen edge-on.
  return outside ? Crossing::Miss : Crossing::Ambiguous;
}

// Parity of the crossings of the ray p + t e_axis (t > 0) with the triangles; `ambiguous` is set
// when the ray passes within rounding of a triangle's edge.
bool ray_parity(const TriangleMesh& mesh, const Vector3& p, int axis, bool& ambiguous) {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  bool odd = false;
  for (const auto& t : mesh.triangles) {
    const Vector3& a = mesh.vertices[t[0]];
    const Vector3& b = mesh.vertices[t[1]];
    const Vector3& c = mesh.vertices[t[2]];
    if (p[u] < std::min({a[u], b[u], c[u]}) || p[u] > std::max({a[u], b[u], c[u]}) ||
        p[v] < std::min({a[v], b[v], c[v]}) || p[v] > std::max({a[v], b[v], c[v]})) {
      continue;
    }
    double hit = 0.0;
    switch (line_crossing(a, b, c, p, axis, hit)) {
      case Crossing::Miss:
        break;
      case Crossing::Ambiguous:
        ambiguous = true;
        break;
      case Crossing::Hit:
        if (std::abs(hit - p[axis]) <= 1e-12) {
          ambiguous = true;
        } else if (hit > p[axis]) {
          odd = !odd;
        }
        break;
    }
  }
  return odd;
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3 closest_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                            const Vector3& c) {
  const Vector3 ab = b - a;
  const Vector3 ac = c - a;
  const Vector3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    return a;
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    return a + ab * (d1 / (d1 - d3));
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    return a + ac * (d2 / (d2 - d6));
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double den = va + vb + vc;
  if (den == 0.0) {
    return a;  // degenerate triangle: its vertices were covered above
  }
  return a + ab * (vb / den) + ac * (vc / den);
}

}  // namespace

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) {
    return false;
  }
  const std::vector<std::uint32_t> id = welded_indices(mesh);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> w{id[t[0]], id[t[1]], id[t[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) {
      continue;  // no area: bounds nothing
    }
    for (std::size_t i = 0; i < 3; ++i) {
      edges.emplace_back(std::min(w[i], w[(i + 1) % 3]), std::max(w[i], w[(i + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) {
      ++j;
    }
    if (j - i != 2) {
      return false;
    }
    i = j;
  }
  return !edges.empty();
}

bool inside_closed_mesh(const TriangleMesh& mesh, const Vector3& p) {
  bool ambiguous = false;
  const bool along_z = ray_parity(mesh, p, 2, ambiguous);
  const bool along_x = ray_parity(mesh, p, 0, ambiguous);
  return !ambiguous && along_z && along_x;
}

double distance_to_surface(const TriangleMesh& mesh, const Vector3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vector3 q =
        closest_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    best = std::min(best, (q - p).squaredNorm());
  }
  return std::sqrt(best);
}

std::vector<InnerSphere> inner_spheres(const TriangleMesh& mesh, std::size_t max_spheres,
                                       std::size_t grid_points) {
  if (max_spheres == 0 || grid_points == 0 || !is_closed(mesh)) {
    return {};
  }
  const MeshBounds b = bounds(mesh);
  const Vector3 extent = b.max - b.min;
  if (!(extent.minCoeff() > 0.0)) {
    return {};
  }
  // Cells of about equal edge, at least three across the thinnest side.
  double h = std::cbrt(extent.prod() / static_cast<double>(grid_points));
  h = std::min(h, extent.minCoeff() / 3.0);
  std::array<int, 3> n{};
  for (int i = 0; i < 3; ++i) {
    n[static_cast<std::size_t>(i)] =
        std::clamp(static_cast<int>(std::lround(extent[i] / h)), 1, 64);
  }
  // Off-centre by a few percent of a cell, so that grid points do not line up with the
  // symmetry planes of the mesh, where rays graze edges.
  const Vector3 shift(0.0131, 0.0279, 0.0367);
  std::vector<InnerSphere> candidates;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      for (int k = 0; k < n[2]; ++k) {
        const Vector3 cell(i + 0.5 + shift.x(), j + 0.5 + shift.y(), k + 0.5 + shift.z());
        const Vector3 p =
            b.min + cell.cwiseProduct(extent).cwiseQuotient(Vector3(n[0], n[1], n[2]));
        if (!inside_closed_mesh(mesh, p)) {
          continue;
        }
        const double r = distance_to_surface(mesh, p) - 1e-9;
        if (r > 0.0) {
          candidates.push_back({p, r});
        }
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const InnerSphere& x, const InnerSphere& y) { return x.radius > y.radius; });
  std::vector<InnerSphere> chosen;
  for (const InnerSphere& s : candidates) {
    if (chosen.size() == max_spheres ||
        (!chosen.empty() && s.radius < 0.1 * chosen.front().radius)) {
      break;
    }
    const bool covered = std::any_of(chosen.begin(), chosen.end(), [&](const InnerSphere& c) {
      return (c.centre - s.centre).norm() < 0.5 * (c.radius + s.radius);
    });
    if (!covered) {
      chosen.push_back(s);
    }
  }
  return chosen;
}

InteriorGrid interior_grid(const TriangleMesh& mesh, std::size_t max_cells) {
  InteriorGrid grid;
  if (max_cells == 0 || !is_closed(mesh)) {
    return grid;
  }
  const MeshBounds b = bounds(mesh);
  const Vector3 extent = b.max - b.min;
  if (!(extent.minCoeff() > 0.0)) {
    return grid;
  }
  double h = std::cbrt(extent.prod() / static_cast<double>(max_cells));
  h = std::min(h, extent.minCoeff() / 6.0);
  // Never more than 8x the budget, however thin the mesh.
  h = std::max(h, std::cbrt(extent.prod() / (8.0 * static_cast<double>(max_cells))));
  grid.cell = h;
  // One cell of margin, and an offset of a small fraction of a cell so that the column rays do
  // not line up with the mesh's vertices.
  const std::array<double, 3> offset{0.9869, 0.9721, 0.9633};
  for (int a = 0; a < 3; ++a) {
    grid.origin[a] = b.min[a] - h * offset[static_cast<std::size_t>(a)];
  }
  for (int a = 0; a < 3; ++a) {
    grid.dims[static_cast<std::size_t>(a)] = static_cast<int>(std::ceil(extent[a] / h)) + 2;
  }
  const auto nx = static_cast<std::size_t>(grid.dims[0]);
  const auto ny = static_cast<std::size_t>(grid.dims[1]);
  const auto nz = static_cast<std::size_t>(grid.dims[2]);
  grid.inside.assign(nx * ny * nz, 0);
  const auto centre = [&](std::size_t i, std::size_t j, std::size_t k) {
    return Vector3(grid.origin.x() + h * (static_cast<double>(i) + 0.5),
                   grid.origin.y() + h * (static_cast<double>(j) + 0.5),
                   grid.origin.z() + h * (static_cast<double>(k) + 0.5));
  };
  const auto cell_index = [&](double v, int axis) {
    return std::clamp(static_cast<long>(std::floor((v - grid.origin[axis]) / h - 0.5)), 0L,
                      static_cast<long>(grid.dims[static_cast<std::size_t>(axis)]) - 1);
  };
  // Triangles by the columns (x, y cells) their bounding boxes cover.
  std::vector<std::vector<std::uint32_t>> columns(nx * ny);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    Vector3 lo = mesh.vertices[tri[0]];
    Vector3 hi = lo;
    for (std::size_t c = 1; c < 3; ++c) {
      lo = lo.cwiseMin(mesh.vertices[tri[c]]);
      hi = hi.cwiseMax(mesh.vertices[tri[c]]);
    }
    for (long j = cell_index(lo.y(), 1); j <= cell_index(hi.y(), 1) + 1 && j < grid.dims[1]; ++j) {
      for (long i = cell_index(lo.x(), 0); i <= cell_index(hi.x(), 0) + 1 && i < grid.dims[0];
           ++i) {
        columns[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)].push_back(
            static_cast<std::uint32_t>(t));
      }
    }
  }
  // Inside along each column: the crossings of the ray through the column's centres.
  std::vector<double> crossings;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const Vector3 p = centre(i, j, 0);
      crossings.clear();
      bool ambiguous = false;
      for (const std::uint32_t t : columns[j * nx + i]) {
        const auto& tri = mesh.triangles[t];
        double hit = 0.0;
        const Crossing crossing = line_crossing(mesh.vertices[tri[0]], mesh.vertices[tri[1]],
                                                mesh.vertices[tri[2]], p, 2, hit);
        if (crossing == Crossing::Hit) {
          crossings.push_back(hit);
        } else if (crossing == Crossing::Ambiguous) {
          ambiguous = true;
        }
      }
      if (ambiguous || crossings.size() % 2 != 0) {
        continue;  // leave the column out rather than guess
      }
      std::sort(crossings.begin(), crossings.end());
      for (std::size_t k = 0; k < nz; ++k) {
        const double z = centre(i, j, k).z();
        const auto below = static_cast<std::size_t>(
            std::lower_bound(crossings.begin(), crossings.end(), z) - crossings.begin());
        grid.inside[(k * ny + j) * nx + i] = below % 2 == 1 ? 1 : 0;
      }
    }
  }
  // Cells the surface passes through are not entirely inside. Every triangle is sampled with
  // spacing below a cell edge, so each of its points is within an edge of a sample: the cells of
  // the samples and their 26 neighbours hold all of it.
  std::vector<std::uint8_t> surface(grid.inside.size(), 0);
  const auto mark = [&](const Vector3& p) {
    std::array<std::size_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const long v = static_cast<long>(std::floor((p[a] - grid.origin[a]) / h));
      c[static_cast<std::size_t>(a)] = static_cast<std::size_t>(
          std::clamp(v, 0L, static_cast<long>(grid.dims[static_cast<std::size_t>(a)]) - 1));
    }
    surface[(c[2] * ny + c[1]) * nx + c[0]] = 1;
  };
  for (const auto& tri : mesh.triangles) {
    // From a vertex of the shortest edge, so that slivers need few samples.
    std::array<Vector3, 3> v{mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
    std::size_t shortest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < 3; ++e) {
      const double len = (v[(e + 1) % 3] - v[e]).squaredNorm();
      if (len < best) {
        best = len;
        shortest = e;
      }
    }
    const Vector3& o = v[shortest];
    const Vector3 eu = v[(shortest + 1) % 3] - o;
    const Vector3 ev = v[(shortest + 2) % 3] - o;
    const auto nu = static_cast<long>(std::ceil(2.0 * eu.norm() / h)) + 1;
    const auto nv = static_cast<long>(std::ceil(2.0 * ev.norm() / h)) + 1;
    for (long i = 0; i <= nu; ++i) {
      const double fu = static_cast<double>(i) / static_cast<double>(nu);
      for (long j = 0; j <= nv; ++j) {
        const double fv = std::min(static_cast<double>(j) / static_cast<double>(nv), 1.0 - fu);
        mark(o + fu * eu + fv * ev);
      }
    }
  }
  // Grow the marked cells by one in every direction, one axis at a time.
  const std::array<std::size_t, 3> stride{1, nx, nx * ny};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::vector<std::uint8_t> before = surface;
    const auto n_a = static_cast<std::size_t>(grid.dims[a]);
    for (std::size_t idx = 0; idx < surface.size(); ++idx) {
      const std::size_t coord = (idx / stride[a]) % n_a;
      if ((coord > 0 && before[idx - stride[a]] != 0) ||
          (coord + 1 < n_a && before[idx + stride[a]] != 0)) {
        surface[idx] = 1;
      }
    }
  }
  for (std::size_t idx = 0; idx < surface.size(); ++idx) {
    if (surface[idx] != 0) {
      grid.inside[idx] = 0;
    }
  }
  if (std::none_of(grid.inside.begin(), grid.inside.end(), [](std::uint8_t v) { return v != 0; })) {
    grid.inside.clear();
  }
  return grid;
}

std::vector<Vector3> probe_points(const TriangleMesh& mesh, std::size_t max_points) {
  std::vector<Vector3> distinct;
  {
    std::vector<std::array<double, 3>> keys;
    keys.reserve(mesh.vertices.size());
    for (const Vector3& v : mesh.vertices) {
      keys.push_back({v.x(), v.y(), v.z()});
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (const auto& k : keys) {
      distinct.emplace_back(k[0], k[1], k[2]);
    }
  }
  if (distinct.size() <= max_points) {
    return distinct;
  }
  std::vector<Vector3> out;
  out.reserve(max_points);
  for (std::size_t k = 0; k < max_points; ++k) {
    out.push_back(distinct[k * distinct.size() / max_points]);
  }
  return out;
}

}  // namespace reuleaux::detail
