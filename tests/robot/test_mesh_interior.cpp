// SPDX-License-Identifier: BSD-3-Clause
// The interior certificates of closed meshes (inner spheres, interior cells) that let the exact
// self-collision check settle deep contacts without triangle tests: everything they call inside
// must be inside, checked against closed forms and against an independent winding-number test
// on real robot meshes.

#include "reuleaux/io/mesh_loader.hpp"
#include "reuleaux/io/urdf_loader.hpp"

#include "robot/mesh_interior.hpp"
#include "support/test_support.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace reuleaux {
namespace {

// An axis-aligned box of half sizes h about the origin, as STL meshes come: three vertices of
// its own per triangle, outward winding.
TriangleMesh box_mesh(const Vector3& h) {
  TriangleMesh m;
  m.source = "box";
  const auto corner = [&](int k) {
    return Vector3((k & 1) != 0 ? h.x() : -h.x(), (k & 2) != 0 ? h.y() : -h.y(),
                   (k & 4) != 0 ? h.z() : -h.z());
  };
  // Faces as corner indices, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    for (const auto& tri : {std::array<int, 3>{f[0], f[1], f[2]}, {f[0], f[2], f[3]}}) {
      for (const int c : tri) {
        m.vertices.push_back(corner(c));
      }
      const auto n = static_cast<std::uint32_t>(m.vertices.size());
      m.triangles.push_back({n - 3, n - 2, n - 1});
    }
  }
  return m;
}

double box_depth(const Vector3& h, const Vector3& p) {
  return (h - p.cwiseAbs()).minCoeff();  // > 0 inside: distance to the nearest face
}

// Generalised winding number (sum of signed solid angles, Van Oosterom and Strackee): 1 inside a
// closed outward-wound mesh, 0 outside. Independent of the ray tests under test.
double winding_number(const TriangleMesh& mesh, const Vector3& p) {
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vector3 a = mesh.vertices[t[0]] - p;
    const Vector3 b = mesh.vertices[t[1]] - p;
    const Vector3 c = mesh.vertices[t[2]] - p;
    const double la = a.norm();
    const double lb = b.norm();
    const double lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(num, den);
  }
  return total / (4.0 * std::numbers::pi);
}

TEST(MeshInterior, BoxIsClosedAndLosesItWithAFace) {
  TriangleMesh box = box_mesh(Vector3(0.1, 0.2, 0.3));
  EXPECT_TRUE(detail::is_closed(box));
  box.triangles.pop_back();
  EXPECT_FALSE(detail::is_closed(box));
  EXPECT_TRUE(detail::inner_spheres(box, 8, 200).empty());
  EXPECT_TRUE(detail::interior_grid(box, 1000).empty());
}

TEST(MeshInterior, BoxInsideTestAndDistanceMatchClosedForms) {
  const Vector3 h(0.1, 0.2, 0.3);
  const TriangleMesh box = box_mesh(h);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int k = 0; k < 2000; ++k) {
    const Vector3 p(u(rng), u(rng), u(rng));
    const double depth = box_depth(h, p);
    if (std::abs(depth) < 1e-6) {
      continue;
    }
    EXPECT_EQ(detail::inside_closed_mesh(box, p), depth > 0.0) << p.transpose();
    if (depth > 0.0) {
      EXPECT_NEAR(detail::distance_to_surface(box, p), depth, 1e-12) << p.transpose();
    }
  }
}

TEST(MeshInterior, BoxSpheresAndCellsLieInside) {
  const Vector3 h(0.1, 0.2, 0.3);
  const TriangleMesh box = box_mesh(h);
  const auto spheres = detail::inner_spheres(box, 12, 500);
  ASSERT_FALSE(spheres.empty());
  // The largest inscribed sphere of the box has radius 0.1; the grid (4.6 cm cells here)
  // finds one within a cell of it.
  EXPECT_GT(spheres.front().radius, 0.07);
  for (const auto& s : spheres) {
    EXPECT_LE(s.radius, box_depth(h, s.centre)) << s.centre.transpose();
  }
  const detail::InteriorGrid grid = detail::interior_grid(box, 4000);
  ASSERT_FALSE(grid.empty());
  std::size_t inside = 0;
  for (int k = 0; k < grid.dims[2]; ++k) {
    for (int j = 0; j < grid.dims[1]; ++j) {
      for (int i = 0; i < grid.dims[0]; ++i) {
        const Vector3 lo = grid.origin + grid.cell * Vector3(i, j, k);
        const Vector3 mid = lo + Vector3::Constant(0.5 * grid.cell);
        if (!grid.contains(mid)) {
          continue;
        }
        ++inside;
        for (int c = 0; c < 8; ++c) {
          const Vector3 corner = lo + grid.cell * Vector3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
          EXPECT_GE(box_depth(h, corner), 0.0) << corner.transpose();
        }
      }
    }
  }
  // Most of the box's volume is certified (all but a shell of about two cells).
  const double certified = static_cast<double>(inside) * std::pow(grid.cell, 3);
  EXPECT_GT(certified, 0.3 * 8.0 * h.prod());
  EXPECT_FALSE(grid.contains(Vector3(0.11, 0.0, 0.0)));
}

TEST(MeshInterior, RealMeshCertificatesAgreeWithWindingNumbers) {
  REULEAUX_REQUIRE_SHARED_ROBOTS();
  std::size_t meshes_checked = 0;
  for (const char* urdf : {"ur5/ur5.urdf", "panda/panda.urdf"}) {
    const RobotModel model = io::load_urdf(test::shared_robot(urdf)).model;
    const RobotMeshes meshes = io::load_collision_meshes(model);
    for (const TriangleMesh& mesh : meshes.meshes) {
      if (!detail::is_closed(mesh)) {
        continue;
      }
      ++meshes_checked;
      std::mt19937_64 rng(meshes_checked);
      std::normal_distribution<double> n(0.0, 1.0);
      for (const auto& s : detail::inner_spheres(mesh, 12, 500)) {
        for (int k = 0; k < 20; ++k) {
          const Vector3 p = s.centre + s.radius * Vector3(n(rng), n(rng), n(rng)).normalized();
          EXPECT_GT(winding_number(mesh, p), 0.5) << mesh.source << " sphere " << s.radius;
        }
      }
      const detail::InteriorGrid grid = detail::interior_grid(mesh, 32768);
      std::size_t sampled = 0;
      for (std::size_t idx = 0; idx < grid.inside.size(); idx += 97) {
        if (grid.inside[idx] == 0) {
          continue;
        }
        const auto nx = static_cast<std::size_t>(grid.dims[0]);
        const auto ny = static_cast<std::size_t>(grid.dims[1]);
        const Vector3 lo = grid.origin + grid.cell * Vector3(static_cast<double>(idx % nx),
                                                             static_cast<double>(idx / nx % ny),
                                                             static_cast<double>(idx / nx / ny));
        for (int c = 0; c < 8; ++c) {
          const Vector3 corner = lo + grid.cell * Vector3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
          EXPECT_GT(winding_number(mesh, corner), 0.5) << mesh.source << " cell " << idx;
        }
        ++sampled;
      }
      EXPECT_GT(sampled, 0U) << mesh.source;
    }
  }
  // The UR5's arm links and all of the Panda's are closed once vertices are joined by position.
  EXPECT_GE(meshes_checked, 10U);
}

}  // namespace
}  // namespace reuleaux
