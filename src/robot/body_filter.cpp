// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/body_filter.hpp"

#include "reuleaux/robot/allowed_collision_matrix.hpp"

#include "collision_detail.hpp"

#include <array>
#include <cmath>
#include <map>

namespace reuleaux {
namespace {

/// Directions chosen off the axes so that rays rarely graze the edges of axis-aligned meshes.
constexpr std::array<std::array<double, 3>, 3> kRayDirections{
    {{0.5773, 0.5774, 0.5776}, {-0.6041, 0.3919, 0.6939}, {0.2113, -0.8466, 0.4886}}};

/// Möller-Trumbore: true when the ray p + t d, t > 0, crosses the triangle (a, b, c).
bool ray_crosses(const Vector3& p, const Vector3& d, const Vector3& a, const Vector3& b,
                 const Vector3& c) noexcept {
  const Vector3 e1 = b - a;
  const Vector3 e2 = c - a;
  const Vector3 h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-15) {
    return false;
  }
  const double inv = 1.0 / det;
  const Vector3 s = p - a;
  const double u = s.dot(h) * inv;
  if (u < 0.0 || u > 1.0) {
    return false;
  }
  const Vector3 qv = s.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < 0.0 || u + v > 1.0) {
    return false;
  }
  return e2.dot(qv) * inv > 0.0;
}

}  // namespace

std::vector<std::size_t> body_filter_links(const RobotModel& model, const KinematicChain& chain,
                                           const BodyFilterOptions& options) {
  const auto& anchors = chain.link_anchors();
  const std::vector<std::size_t> group = rigid_link_groups(model);
  const std::size_t base_group = group[model.link_index(chain.base_link())];
  std::vector<std::size_t> links;
  for (std::size_t l = 0; l < anchors.size() && l < model.links().size(); ++l) {
    if (anchors[l].anchor >= 0 || model.links()[l].collision.empty()) {
      continue;  // moved by the chain, or nothing to be inside of
    }
    if (!options.include_chain_base && group[l] == base_group) {
      continue;
    }
    links.push_back(l);
  }
  return links;
}

RobotBodyFilter::RobotBodyFilter(const RobotModel& model, const CollisionModel& collision,
                                 const KinematicChain& chain, const BodyFilterOptions& options) {
  const auto& anchors = chain.link_anchors();
  const detail::CollisionModelData& d = collision.data();
  std::map<std::size_t, std::size_t> mesh_copy;  // collision model mesh -> meshes_
  for (const std::size_t l : body_filter_links(model, chain, options)) {
    if (l >= d.links.size() || d.links[l].empty()) {
      continue;
    }
    links_.push_back(l);
    for (const detail::CollisionPart& part : d.links[l].parts) {
      Shape s;
      s.type = part.type;
      s.size = part.size;
      s.T_shape_base = (anchors[l].T_anchor_link * part.T_owner_part).inverse();
      const Vector3 centre = part.T_part_box.translation();
      s.box_min = centre - part.box_half;
      s.box_max = centre + part.box_half;
      if (part.type == ShapeType::Mesh) {
        const auto [it, inserted] = mesh_copy.try_emplace(part.mesh, meshes_.size());
        if (inserted) {
          meshes_.push_back(d.meshes[part.mesh]);
        }
        s.mesh = it->second;
      }
      shapes_.push_back(s);
    }
  }
}

bool RobotBodyFilter::inside_mesh(const TriangleMesh& mesh, const Vector3& p) noexcept {
  int votes = 0;
  for (const auto& dir : kRayDirections) {
    const Vector3 d = Vector3(dir[0], dir[1], dir[2]).normalized();
    std::size_t crossings = 0;
    for (const auto& t : mesh.triangles) {
      crossings += ray_crosses(p, d, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]])
                       ? 1U
                       : 0U;
    }
    votes += (crossings % 2 == 1) ? 1 : 0;
  }
  return votes >= 2;
}

bool RobotBodyFilter::contains(const Vector3& p_base) const noexcept {
  for (const Shape& s : shapes_) {
    const Vector3 p = s.T_shape_base * p_base;
    if ((p.array() < s.box_min.array()).any() || (p.array() > s.box_max.array()).any()) {
      continue;
    }
    switch (s.type) {
      case ShapeType::Box:
        return true;  // the bounds are the box itself
      case ShapeType::Cylinder:
        if (p.head<2>().squaredNorm() <= s.size.x() * s.size.x()) {
          return true;
        }
        break;
      case ShapeType::Sphere:
        if (p.squaredNorm() <= s.size.x() * s.size.x()) {
          return true;
        }
        break;
      case ShapeType::Mesh:
        if (inside_mesh(meshes_[s.mesh], p)) {
          return true;
        }
        break;
    }
  }
  return false;
}

std::vector<std::uint8_t> RobotBodyFilter::contains(const std::vector<Vector3>& points_base) const {
  std::vector<std::uint8_t> out(points_base.size(), 0);
  for (std::size_t i = 0; i < points_base.size(); ++i) {
    out[i] = contains(points_base[i]) ? 1 : 0;
  }
  return out;
}

}  // namespace reuleaux
