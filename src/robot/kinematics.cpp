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

}  // namespace

KinematicsWorkspace::KinematicsWorkspace(const KinematicChain& chain)
    : T_base_joint(chain.dof(), Pose::Identity()) {}

Pose forward_kinematics(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                        KinematicsWorkspace& ws) noexcept {
  assert(static_cast<std::size_t>(q.size()) == chain.dof());
  assert(ws.T_base_joint.size() == chain.dof());
  const std::vector<Pose>& fixed = chain.fixed_transforms();
  const std::vector<ChainJoint>& joints = chain.joints();
  Pose T = fixed[0];
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const ChainJoint& j = joints[i];
    const double qi = q[static_cast<Eigen::Index>(i)];
    if (j.type == JointType::Prismatic) {
      T.translation() += T.linear() * (qi * j.axis);
    } else {
      rotate_about_axis(T, j.axis, qi);
    }
    ws.T_base_joint[i] = T;
    T = T * fixed[i + 1];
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
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Pose& T = ws.T_base_joint[i];
    const Vector3 axis = T.linear() * joints[i].axis;
    const auto col = static_cast<Eigen::Index>(i);
    if (joints[i].type == JointType::Prismatic) {
      J.block<3, 1>(0, col) = axis;
      J.block<3, 1>(3, col).setZero();
    } else {
      J.block<3, 1>(0, col) = axis.cross(p_tool - T.translation());
      J.block<3, 1>(3, col) = axis;
    }
  }
}

double manipulability(const Eigen::Ref<const Jacobian>& J) noexcept {
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  const double det = JJt.determinant();
  return det > 0.0 ? std::sqrt(det) : 0.0;
}

}  // namespace reuleaux
