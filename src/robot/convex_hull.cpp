// SPDX-License-Identifier: BSD-3-Clause
#include "convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <memory>

namespace reuleaux::detail {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

/// Owns a qhull context and frees its memory on every path out.
class Qhull {
 public:
  explicit Qhull(std::FILE* err) { qh_zero(&qh_, err); }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0;
    int totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  qhT* get() noexcept { return &qh_; }

 private:
  qhT qh_{};
};

}  // namespace

std::optional<TriangleMesh> convex_hull(const std::vector<Vector3>& points) {
  if (points.size() < 4) {
    return std::nullopt;
  }
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const Vector3& p : points) {
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  }
  // qhull reports precision problems on its error stream; they are handled by the caller
  // falling back to the exact mesh, so the messages go nowhere.
  const std::unique_ptr<std::FILE, FileCloser> sink(std::fopen("/dev/null", "w"));
  Qhull hull(sink.get());
  qhT* qh = hull.get();
  char flags[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                     flags, nullptr, sink.get());
  if (exit_code != 0) {
    return std::nullopt;
  }
  TriangleMesh out;
  std::map<int, std::uint32_t> compact;  // input point id -> hull vertex index
  auto vertex_index = [&](vertexT* v) {
    const int id = qh_pointid(qh, v->point);
    const auto [it, inserted] = compact.try_emplace(id, static_cast<std::uint32_t>(compact.size()));
    if (inserted) {
      out.vertices.push_back(points[static_cast<std::size_t>(id)]);
    }
    return it->second;
  };
  for (facetT* f = qh->facet_list; f != nullptr && f->next != nullptr; f = f->next) {
    if (qh_setsize(qh, f->vertices) != 3) {
      continue;
    }
    std::uint32_t idx[3];
    for (int k = 0; k < 3; ++k) {
      idx[k] = vertex_index(static_cast<vertexT*>(f->vertices->e[k].p));
    }
    const Vector3 normal(f->normal[0], f->normal[1], f->normal[2]);
    const Vector3& a = out.vertices[idx[0]];
    const Vector3& b = out.vertices[idx[1]];
    const Vector3& c = out.vertices[idx[2]];
    if ((b - a).cross(c - a).dot(normal) < 0.0) {
      out.triangles.push_back({idx[0], idx[2], idx[1]});
    } else {
      out.triangles.push_back({idx[0], idx[1], idx[2]});
    }
  }
  if (out.triangles.size() < 4) {
    return std::nullopt;
  }
  return out;
}

double enclosed_volume(const TriangleMesh& mesh) noexcept {
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return six_v / 6.0;
}

namespace {

// The distinct vertex positions of the triangles (meshes read from STL repeat each position
// under several indices).
std::vector<Vector3> vertices_of(const TriangleMesh& mesh,
                                 const std::vector<std::size_t>& triangles) {
  std::vector<std::array<double, 3>> points;
  points.reserve(triangles.size() * 3);
  for (std::size_t t : triangles) {
    for (std::uint32_t v : mesh.triangles[t]) {
      const Vector3& p = mesh.vertices[v];
      points.push_back({p.x(), p.y(), p.z()});
    }
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  std::vector<Vector3> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

void split(const TriangleMesh& mesh, const std::vector<std::size_t>& triangles, TriangleMesh hull,
           int depth, double keep_fraction, std::vector<TriangleMesh>& out) {
  constexpr std::size_t kMinTriangles = 8;
  const double volume = enclosed_volume(hull);
  struct Candidate {
    double volume = 0.0;
    std::vector<std::size_t> halves[2];
    TriangleMesh hulls[2];
  };
  std::optional<Candidate> best;
  if (depth > 0 && triangles.size() >= 2 * kMinTriangles) {
    std::vector<Vector3> centroids;
    centroids.reserve(triangles.size());
    for (std::size_t t : triangles) {
      const auto& tri = mesh.triangles[t];
      centroids.push_back((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) /
                          3.0);
    }
    // Cuts across each axis at the median triangle and at a quarter, half and three quarters
    // of the centroids' extent; the cut leaving the least hull volume wins.
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> along(triangles.size());
      for (std::size_t i = 0; i < along.size(); ++i) {
        along[i] = centroids[i][axis];
      }
      std::vector<double> sorted = along;
      std::nth_element(sorted.begin(),
                       sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                       sorted.end());
      const double median = sorted[sorted.size() / 2];
      const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
      for (const double cut :
           {median, *lo + 0.25 * (*hi - *lo), *lo + 0.5 * (*hi - *lo), *lo + 0.75 * (*hi - *lo)}) {
        Candidate c;
        for (std::size_t i = 0; i < along.size(); ++i) {
          c.halves[along[i] < cut ? 0 : 1].push_back(triangles[i]);
        }
        if (c.halves[0].size() < kMinTriangles || c.halves[1].size() < kMinTriangles) {
          continue;
        }
        bool ok = true;
        for (int h = 0; h < 2 && ok; ++h) {
          auto piece = convex_hull(vertices_of(mesh, c.halves[h]));
          ok = piece.has_value();
          if (ok) {
            c.volume += enclosed_volume(*piece);
            c.hulls[h] = std::move(*piece);
          }
        }
        if (ok && (!best || c.volume < best->volume)) {
          best = std::move(c);
        }
      }
    }
  }
  if (best && best->volume <= keep_fraction * volume) {
    for (int h = 0; h < 2; ++h) {
      split(mesh, best->halves[h], std::move(best->hulls[h]), depth - 1, keep_fraction, out);
    }
    return;
  }
  out.push_back(std::move(hull));
}

}  // namespace

std::vector<TriangleMesh> convex_pieces(const TriangleMesh& mesh, int max_depth,
                                        double keep_fraction) {
  std::vector<TriangleMesh> out;
  auto hull = convex_hull(mesh.vertices);
  if (!hull) {
    return out;
  }
  std::vector<std::size_t> all(mesh.triangles.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = i;
  }
  split(mesh, all, std::move(*hull), max_depth, keep_fraction, out);
  return out;
}

}  // namespace reuleaux::detail
