// SPDX-License-Identifier: BSD-3-Clause
#include "convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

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

}  // namespace reuleaux::detail
