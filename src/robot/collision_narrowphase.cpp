// SPDX-License-Identifier: BSD-3-Clause
#include "collision_detail.hpp"
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace reuleaux::detail {

NarrowPhase::NarrowPhase() {
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;
}

bool boxes_overlap(const Pose& T_a, const Vector3& half_a, const Pose& T_b,
                   const Vector3& half_b) noexcept {
  // Separating axis test (Gottschalk et al., OBBTree): the two boxes are disjoint iff one of
  // the 15 axes (3 + 3 face normals, 9 edge cross products) separates their projections.
  const Eigen::Matrix3d R = T_a.linear().transpose() * T_b.linear();
  const Vector3 t = T_a.linear().transpose() * (T_b.translation() - T_a.translation());
  // The small term keeps near-parallel edge pairs from producing a false separation.
  const Eigen::Matrix3d A = (R.cwiseAbs().array() + 1e-12).matrix();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > half_a[i] + A.row(i).dot(half_b)) {
      return false;
    }
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(R.col(j))) > A.col(j).dot(half_a) + half_b[j]) {
      return false;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3;
    const int i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3;
      const int j2 = (j + 2) % 3;
      const double ra = half_a[i1] * A(i2, j) + half_a[i2] * A(i1, j);
      const double rb = half_b[j1] * A(i, j2) + half_b[j2] * A(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) {
        return false;
      }
    }
  }
  return true;
}

namespace {

bool spheres_apart(const Pose& T_a, const Vector3& c_a, double r_a, const Pose& T_b,
                   const Vector3& c_b, double r_b) noexcept {
  const double reach = r_a + r_b;
  return (T_a * c_a - T_b * c_b).squaredNorm() > reach * reach;
}

bool exact_collide(const CollisionPart& a, const Pose& T_a, const CollisionPart& b, const Pose& T_b,
                   NarrowPhase& np) {
  np.result.clear();
  return fcl::collide(a.exact.get(), T_a, b.exact.get(), T_b, np.request, np.result) > 0;
}

/// True when some convex piece of a meets some convex piece of b.
bool pieces_collide(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                    const Pose& T_b, bool prefilter, NarrowPhase& np) {
  for (const ConvexPiece& pa : a.pieces) {
    for (const ConvexPiece& pb : b.pieces) {
      if (prefilter &&
          (spheres_apart(T_a, pa.sphere_centre, pa.sphere_radius, T_b, pb.sphere_centre,
                         pb.sphere_radius) ||
           !boxes_overlap(T_a * pa.T_part_box, pa.box_half, T_b * pb.T_part_box, pb.box_half))) {
        continue;
      }
      np.result.clear();
      if (fcl::collide(pa.shape.get(), T_a, pb.shape.get(), T_b, np.request, np.result) > 0) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

namespace {

bool inner_spheres_meet(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                        const Pose& T_b) noexcept {
  for (const InnerSphere& sa : a.inner) {
    const Vector3 ca = T_a * sa.centre;
    for (const InnerSphere& sb : b.inner) {
      const double reach = sa.radius + sb.radius;
      if ((ca - T_b * sb.centre).squaredNorm() < reach * reach) {
        return true;
      }
    }
  }
  return false;
}

// True when a point of a lies in an interior cell of b.
bool probes_inside(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                   const Pose& T_b) noexcept {
  if (b.interior.empty() || a.probes.empty()) {
    return false;
  }
  const Pose T_b_a = T_b.inverse(Eigen::Isometry) * T_a;
  return std::any_of(a.probes.begin(), a.probes.end(),
                     [&](const Vector3& p) { return b.interior.contains(T_b_a * p); });
}

}  // namespace

Contact screen_parts(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                     const Pose& T_b, const PairTest& test, NarrowPhase& np) {
  if (test.use_prefilters &&
      (spheres_apart(T_a, a.sphere_centre, a.sphere_radius, T_b, b.sphere_centre,
                     b.sphere_radius) ||
       !boxes_overlap(T_a * a.T_part_box, a.box_half, T_b * b.T_part_box, b.box_half))) {
    return Contact::Apart;
  }
  const bool have_pieces = !a.pieces.empty() && !b.pieces.empty();
  if (have_pieces && (test.use_prefilters || test.pieces_decide)) {
    if (!pieces_collide(a, T_a, b, T_b, test.use_prefilters, np)) {
      return Contact::Apart;  // the pieces cover the shapes: nothing can touch
    }
    const bool both_primitive = a.type != ShapeType::Mesh && b.type != ShapeType::Mesh;
    if (test.pieces_decide || both_primitive) {
      return Contact::Certain;
    }
  }
  if (test.use_prefilters && (inner_spheres_meet(a, T_a, b, T_b) || probes_inside(a, T_a, b, T_b) ||
                              probes_inside(b, T_b, a, T_a))) {
    return Contact::Certain;
  }
  return Contact::Unsure;
}

Contact screen_bodies(const CollisionBody& a, const Pose& T_a, const CollisionBody& b,
                      const Pose& T_b, const PairTest& test, NarrowPhase& np,
                      std::vector<std::pair<std::size_t, std::size_t>>* unsure) {
  if (test.use_prefilters &&
      spheres_apart(T_a, a.sphere_centre, a.sphere_radius, T_b, b.sphere_centre, b.sphere_radius)) {
    return Contact::Apart;
  }
  Contact out = Contact::Apart;
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    const CollisionPart& pa = a.parts[i];
    const Pose T_pa = T_a * pa.T_owner_part;
    for (std::size_t j = 0; j < b.parts.size(); ++j) {
      const CollisionPart& pb = b.parts[j];
      const Contact c = screen_parts(pa, T_pa, pb, T_b * pb.T_owner_part, test, np);
      if (c == Contact::Certain) {
        return c;
      }
      if (c == Contact::Unsure) {
        out = c;
        if (unsure != nullptr) {
          unsure->emplace_back(i, j);
        }
      }
    }
  }
  return out;
}

bool bodies_collide(const CollisionBody& a, const Pose& T_a, const CollisionBody& b,
                    const Pose& T_b, const PairTest& test, NarrowPhase& np) {
  np.unsure_parts.clear();
  const Contact c = screen_bodies(a, T_a, b, T_b, test, np, &np.unsure_parts);
  if (c != Contact::Unsure) {
    return c == Contact::Certain;
  }
  // Only the part pairs the cheap tests left open get the exact test.
  return part_pairs_collide(a, T_a, b, T_b, np.unsure_parts, np);
}

bool part_pairs_collide(const CollisionBody& a, const Pose& T_a, const CollisionBody& b,
                        const Pose& T_b, std::span<const std::pair<std::size_t, std::size_t>> parts,
                        NarrowPhase& np) {
  return std::any_of(parts.begin(), parts.end(), [&](const auto& ij) {
    const CollisionPart& pa = a.parts[ij.first];
    const CollisionPart& pb = b.parts[ij.second];
    return exact_collide(pa, T_a * pa.T_owner_part, pb, T_b * pb.T_owner_part, np);
  });
}

double parts_distance(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                      const Pose& T_b, bool pieces, NarrowPhase& np) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  request.gjk_solver_type = np.request.gjk_solver_type;
  fcl::DistanceResultd result;
  auto distance = [&](const fcl::CollisionGeometryd* ga, const fcl::CollisionGeometryd* gb) {
    np.result.clear();
    if (fcl::collide(ga, T_a, gb, T_b, np.request, np.result) > 0) {
      return 0.0;
    }
    result.clear();
    return std::max(0.0, fcl::distance(ga, T_a, gb, T_b, request, result));
  };
  if (!pieces || a.pieces.empty() || b.pieces.empty()) {
    return distance(a.exact.get(), b.exact.get());
  }
  double best = std::numeric_limits<double>::infinity();
  for (const ConvexPiece& pa : a.pieces) {
    for (const ConvexPiece& pb : b.pieces) {
      best = std::min(best, distance(pa.shape.get(), pb.shape.get()));
    }
  }
  return best;
}

}  // namespace reuleaux::detail
