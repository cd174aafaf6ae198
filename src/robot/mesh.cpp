// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/mesh.hpp"

namespace reuleaux {

MeshBounds bounds(const TriangleMesh& mesh) noexcept {
  MeshBounds b;
  if (mesh.vertices.empty()) {
    return b;
  }
  b.min = mesh.vertices.front();
  b.max = mesh.vertices.front();
  for (const Vector3& v : mesh.vertices) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

}  // namespace reuleaux
