// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/kinematics.hpp"

#include <cassert>
#include <cmath>

namespace reuleaux {
namespace {

/// T.linear() *= R(axis, angle). Axes along a coordinate axis (most URDF joints) only mix two
/// columns; any other axis takes Rodrigues' formula.
inline void rotate_about_axis(Pose& T, const Vector3& axis, double angle) noexcept {
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3;
    const int b = (k + 2) % 3;
    if (axis[a] == 0.0 && axis[b] == 0.0) {
      const double theta = axis[k] > 0.0 ? angle : -angle;
      const double c = std::cos(theta);
      const double s = std::sin(theta);
      auto R = T.linear();
      const Vector3 col_a = R.col(a);
      const Vector3 col_b = R.col(b);
      R.col(a) = c * col_a + s * col_b;
      R.col(b) = c * col_b - s * col_a;
      return;
    }
  }
  T.linear() = T.linear() * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

/// T = T * M(q): a joint's motion applied in place.
inline void apply_motion(Pose& T, JointType type, const Vector3& axis, double q) noexcept {
  if (type == JointType::Prismatic) {
    T.translation() += T.linear() * (q * axis);
  } else {
    rotate_about_axis(T, axis, q);
  }
}

/// Column of the geometric Jacobian for a unit rate of a joint whose moved frame is T.
inline void add_column(Eigen::Ref<Jacobian> J, Eigen::Index col, const Pose& T, JointType type,
                       const Vector3& local_axis, const Vector3& p_tool, double rate) noexcept {
  const Vector3 axis = T.linear() * local_axis;
  if (type == JointType::Prismatic) {
    J.block<3, 1>(0, col) += rate * axis;
  } else {
    J.block<3, 1>(0, col) += rate * axis.cross(p_tool - T.translation());
    J.block<3, 1>(3, col) += rate * axis;
  }
}

}  // namespace

KinematicsWorkspace::KinematicsWorkspace(const KinematicChain& chain)
    : T_base_joint(chain.dof() + chain.followers().size(), Pose::Identity()) {}

Pose forward_kinematics(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                        KinematicsWorkspace& ws) noexcept {
  assert(static_cast<std::size_t>(q.size()) == chain.dof());
  const std::vector<ChainFollower>& followers = chain.followers();
  assert(ws.T_base_joint.size() == chain.dof() + followers.size());
  const std::vector<Pose>& fixed = chain.fixed_transforms();
  const std::vector<ChainJoint>& joints = chain.joints();
  Pose T = fixed[0];
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const ChainJoint& j = joints[i];
    apply_motion(T, j.type, j.axis, q[static_cast<Eigen::Index>(i)]);
    ws.T_base_joint[i] = T;
    T = T * fixed[i + 1];
  }
  for (std::size_t k = 0; k < followers.size(); ++k) {
    const ChainFollower& f = followers[k];
    apply_motion(T, f.type, f.axis,
                 f.multiplier * q[static_cast<Eigen::Index>(f.master)] + f.offset);
    ws.T_base_joint[joints.size() + k] = T;
    T = T * f.T_after;
  }
  ws.T_base_tool = T;
  return T;
}

void link_poses(const KinematicChain& chain, const KinematicsWorkspace& ws,
                std::vector<Pose>& T_base_link) noexcept {
  const std::vector<LinkAnchor>& anchors = chain.link_anchors();
  assert(T_base_link.size() == anchors.size());
  for (std::size_t l = 0; l < anchors.size(); ++l) {
    const LinkAnchor& a = anchors[l];
    T_base_link[l] = a.anchor < 0
                         ? a.T_anchor_link
                         : ws.T_base_joint[static_cast<std::size_t>(a.anchor)] * a.T_anchor_link;
  }
}

void jacobian(const KinematicChain& chain, const KinematicsWorkspace& ws,
              Eigen::Ref<Jacobian> J) noexcept {
  assert(static_cast<std::size_t>(J.cols()) == chain.dof());
  const Vector3 p_tool = ws.T_base_tool.translation();
  const std::vector<ChainJoint>& joints = chain.joints();
  J.setZero();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    add_column(J, static_cast<Eigen::Index>(i), ws.T_base_joint[i], joints[i].type, joints[i].axis,
               p_tool, 1.0);
  }
  // A follower moves at multiplier times its master's rate.
  const std::vector<ChainFollower>& followers = chain.followers();
  for (std::size_t k = 0; k < followers.size(); ++k) {
    const ChainFollower& f = followers[k];
    add_column(J, static_cast<Eigen::Index>(f.master), ws.T_base_joint[joints.size() + k], f.type,
               f.axis, p_tool, f.multiplier);
  }
}

double manipulability(const Eigen::Ref<const Jacobian>& J) noexcept {
  if (J.cols() == 6) {
    // Square: det(J J^T) = det(J)^2, without the product and its squared condition number.
    return std::abs(Eigen::Matrix<double, 6, 6>(J).determinant());
  }
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  const double det = JJt.determinant();
  return det > 0.0 ? std::sqrt(det) : 0.0;
}

}  // namespace reuleaux
