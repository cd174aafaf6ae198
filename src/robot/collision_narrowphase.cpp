// SPDX-License-Identifier: BSD-3-Clause
#include "collision_detail.hpp"
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>

namespace reuleaux::detail {

NarrowPhase::NarrowPhase() {
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_INDEP;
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

const fcl::CollisionGeometryd* pick(const CollisionPart& p, bool use_hulls) noexcept {
  return use_hulls && p.hull ? p.hull.get() : p.exact.get();
}

}  // namespace

bool parts_collide(const CollisionPart& a, const Pose& T_a, const CollisionPart& b, const Pose& T_b,
                   const PairTest& test, NarrowPhase& np) {
  if (test.use_prefilters) {
    const double reach = a.sphere_radius + b.sphere_radius;
    if ((T_a * a.sphere_centre - T_b * b.sphere_centre).squaredNorm() > reach * reach) {
      return false;
    }
    if (!boxes_overlap(T_a * a.T_part_box, a.box_half, T_b * b.T_part_box, b.box_half)) {
      return false;
    }
  }
  np.result.clear();
  return fcl::collide(pick(a, test.use_hulls), T_a, pick(b, test.use_hulls), T_b, np.request,
                      np.result) > 0;
}

bool bodies_collide(const CollisionBody& a, const Pose& T_a, const CollisionBody& b,
                    const Pose& T_b, const PairTest& test, NarrowPhase& np) {
  if (test.use_prefilters) {
    const double reach = a.sphere_radius + b.sphere_radius;
    if ((T_a * a.sphere_centre - T_b * b.sphere_centre).squaredNorm() > reach * reach) {
      return false;
    }
  }
  for (const CollisionPart& pa : a.parts) {
    const Pose T_pa = T_a * pa.T_owner_part;
    for (const CollisionPart& pb : b.parts) {
      if (parts_collide(pa, T_pa, pb, T_b * pb.T_owner_part, test, np)) {
        return true;
      }
    }
  }
  return false;
}

double parts_distance(const CollisionPart& a, const Pose& T_a, const CollisionPart& b,
                      const Pose& T_b, bool use_hulls, NarrowPhase& np) {
  np.result.clear();
  if (fcl::collide(pick(a, use_hulls), T_a, pick(b, use_hulls), T_b, np.request, np.result) > 0) {
    return 0.0;
  }
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  const double d = fcl::distance(pick(a, use_hulls), T_a, pick(b, use_hulls), T_b, request, result);
  return std::max(0.0, d);
}

}  // namespace reuleaux::detail
