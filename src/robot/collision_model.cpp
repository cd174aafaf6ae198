// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/collision_model.hpp"

#include "reuleaux/core/error.hpp"

#include "collision_detail.hpp"
#include "convex_hull.hpp"
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace reuleaux {
namespace detail {
namespace {

std::shared_ptr<const fcl::CollisionGeometryd> make_bvh(const TriangleMesh& mesh) {
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles.emplace_back(t[0], t[1], t[2]);
  }
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

std::shared_ptr<const fcl::CollisionGeometryd> make_convex(const TriangleMesh& hull) {
  auto vertices = std::make_shared<const std::vector<fcl::Vector3d>>(hull.vertices.begin(),
                                                                     hull.vertices.end());
  std::vector<int> faces;
  faces.reserve(hull.triangles.size() * 4);
  for (const auto& t : hull.triangles) {
    faces.insert(faces.end(),
                 {3, static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  }
  auto convex =
      std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.triangles.size()),
                                     std::make_shared<const std::vector<int>>(std::move(faces)));
  convex->computeLocalAABB();
  return convex;
}

}  // namespace

namespace {

ConvexPiece piece_of(const TriangleMesh& hull) {
  ConvexPiece piece;
  piece.shape = make_convex(hull);
  const MeshBounds b = bounds(hull);
  const Vector3 centre = 0.5 * (b.min + b.max);
  piece.T_part_box = Pose(Eigen::Translation3d(centre));
  piece.box_half = 0.5 * (b.max - b.min);
  piece.sphere_centre = centre;
  for (const Vector3& v : hull.vertices) {
    piece.sphere_radius = std::max(piece.sphere_radius, (v - centre).norm());
  }
  return piece;
}

// Corners of a box; eight points on each rim of a cylinder; the six poles of a sphere.
std::vector<Vector3> primitive_probes(ShapeType type, const Vector3& half) {
  std::vector<Vector3> out;
  switch (type) {
    case ShapeType::Box:
      for (int k = 0; k < 8; ++k) {
        out.emplace_back((k & 1) != 0 ? half.x() : -half.x(), (k & 2) != 0 ? half.y() : -half.y(),
                         (k & 4) != 0 ? half.z() : -half.z());
      }
      break;
    case ShapeType::Cylinder:
      for (int k = 0; k < 8; ++k) {
        const double a = 2.0 * std::numbers::pi * k / 8.0;
        for (const double z : {-half.z(), half.z()}) {
          out.emplace_back(half.x() * std::cos(a), half.x() * std::sin(a), z);
        }
      }
      break;
    case ShapeType::Sphere:
      for (int a = 0; a < 3; ++a) {
        for (const double sign : {-1.0, 1.0}) {
          Vector3 p = Vector3::Zero();
          p[a] = sign * half.x();
          out.push_back(p);
        }
      }
      break;
    case ShapeType::Mesh:
      break;
  }
  return out;
}

}  // namespace

CollisionPart make_part(const Geometry& geometry, const TriangleMesh* mesh, std::size_t mesh_index,
                        const PieceOptions& pieces) {
  CollisionPart part;
  part.type = geometry.type;
  part.size = geometry.size;
  part.T_owner_part = geometry.T_link_geometry;
  switch (geometry.type) {
    case ShapeType::Box: {
      part.box_half = 0.5 * geometry.size;
      part.sphere_radius = part.box_half.norm();
      auto box =
          std::make_shared<fcl::Boxd>(geometry.size.x(), geometry.size.y(), geometry.size.z());
      box->computeLocalAABB();
      part.exact = box;
      break;
    }
    case ShapeType::Cylinder: {
      const double r = geometry.size.x();
      const double half_length = 0.5 * geometry.size.y();
      part.box_half = Vector3(r, r, half_length);
      part.sphere_radius = std::hypot(r, half_length);
      auto cylinder = std::make_shared<fcl::Cylinderd>(r, geometry.size.y());
      cylinder->computeLocalAABB();
      part.exact = cylinder;
      break;
    }
    case ShapeType::Sphere: {
      const double r = geometry.size.x();
      part.box_half = Vector3::Constant(r);
      part.sphere_radius = r;
      auto sphere = std::make_shared<fcl::Sphered>(r);
      sphere->computeLocalAABB();
      part.exact = sphere;
      break;
    }
    case ShapeType::Mesh: {
      assert(mesh != nullptr);
      part.mesh = mesh_index;
      const MeshBounds b = bounds(*mesh);
      const Vector3 centre = 0.5 * (b.min + b.max);
      part.T_part_box = Pose(Eigen::Translation3d(centre));
      part.box_half = 0.5 * (b.max - b.min);
      part.sphere_centre = centre;
      for (const Vector3& v : mesh->vertices) {
        part.sphere_radius = std::max(part.sphere_radius, (v - centre).norm());
      }
      part.exact = make_bvh(*mesh);
      if (pieces.build) {
        for (const TriangleMesh& hull :
             convex_pieces(*mesh, pieces.max_split_levels, pieces.split_volume_fraction)) {
          part.pieces.push_back(piece_of(hull));
        }
        part.inner = inner_spheres(*mesh, pieces.inner_spheres, pieces.inner_sphere_grid);
        part.interior = interior_grid(*mesh, pieces.interior_cells);
        part.probes = probe_points(*mesh, pieces.probes);
      }
      return part;
    }
  }
  // The largest sphere inside the primitive, about its centre, and points on its boundary.
  part.inner.push_back({Vector3::Zero(), part.box_half.minCoeff()});
  part.probes = primitive_probes(geometry.type, part.box_half);
  // A primitive is its own convex piece.
  part.pieces.push_back(
      {part.exact, part.sphere_centre, part.sphere_radius, part.T_part_box, part.box_half});
  return part;
}

void finish_body(CollisionBody& body) {
  if (body.parts.empty()) {
    return;
  }
  Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
  Vector3 hi = -lo;
  for (const CollisionPart& p : body.parts) {
    const Vector3 c = p.T_owner_part * p.sphere_centre;
    lo = lo.cwiseMin(c - Vector3::Constant(p.sphere_radius));
    hi = hi.cwiseMax(c + Vector3::Constant(p.sphere_radius));
  }
  body.sphere_centre = 0.5 * (lo + hi);
  body.sphere_radius = 0.0;
  for (const CollisionPart& p : body.parts) {
    const Vector3 c = p.T_owner_part * p.sphere_centre;
    body.sphere_radius =
        std::max(body.sphere_radius, (c - body.sphere_centre).norm() + p.sphere_radius);
  }
}

}  // namespace detail

CollisionModel::CollisionModel(const RobotModel& model, const RobotMeshes& meshes,
                               const CollisionModelOptions& options)
    : data_(std::make_unique<detail::CollisionModelData>()) {
  detail::CollisionModelData& d = *data_;
  d.source = model.source();
  d.hulls = options.convex_hulls;
  d.meshes = meshes.meshes;
  const std::size_t n = model.links().size();
  if (meshes.index.size() != n) {
    throw Error(model.source() + ": the collision meshes were loaded for " +
                std::to_string(meshes.index.size()) + " links, the robot has " + std::to_string(n));
  }
  d.links.resize(n);
  d.link_names.reserve(n);
  for (std::size_t l = 0; l < n; ++l) {
    const Link& link = model.links()[l];
    d.link_names.push_back(link.name);
    if (meshes.index[l].size() != link.collision.size()) {
      throw Error(model.source() + ": link '" + link.name + "' has " +
                  std::to_string(link.collision.size()) + " collision geometries but " +
                  std::to_string(meshes.index[l].size()) + " were loaded");
    }
    for (std::size_t k = 0; k < link.collision.size(); ++k) {
      const Geometry& g = link.collision[k];
      const std::size_t m = meshes.index[l][k];
      if (g.type == ShapeType::Mesh && m >= d.meshes.size()) {
        throw Error(model.source() + ": link '" + link.name + "' collision mesh '" + g.mesh_uri +
                    "' was not loaded");
      }
      d.links[l].parts.push_back(detail::make_part(
          g, g.type == ShapeType::Mesh ? &d.meshes[m] : nullptr, m,
          {options.convex_hulls, options.max_split_levels, options.split_volume_fraction}));
    }
    detail::finish_body(d.links[l]);
  }
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

std::size_t CollisionModel::link_count() const noexcept { return data_->links.size(); }
bool CollisionModel::has_geometry(std::size_t l) const noexcept { return !data_->links[l].empty(); }
const std::string& CollisionModel::link_name(std::size_t l) const noexcept {
  return data_->link_names[l];
}
BoundingSphere CollisionModel::bounding_sphere(std::size_t l) const noexcept {
  return {data_->links[l].sphere_centre, data_->links[l].sphere_radius};
}
bool CollisionModel::has_convex_hulls() const noexcept { return data_->hulls; }
const std::string& CollisionModel::source() const noexcept { return data_->source; }

}  // namespace reuleaux
