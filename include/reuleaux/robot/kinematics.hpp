// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Forward kinematics and the geometric Jacobian of a KinematicChain. The chain is immutable;
/// scratch space lives in a KinematicsWorkspace, one per thread, sized once, so the calls below
/// do not allocate.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include <vector>

namespace reuleaux {

/// Per-thread scratch for FK and Jacobians of one chain.
struct KinematicsWorkspace {
  explicit KinematicsWorkspace(const KinematicChain& chain);

  /// After forward_kinematics: frame of chain joint i (after its motion) in the base frame,
  /// i.e. F_0 M_1 ... F_{i-1} M_i; entries dof() + k are the frames of the chain's followers.
  std::vector<Pose> T_base_joint;
  /// After forward_kinematics: the tool pose in the base frame.
  Pose T_base_tool = Pose::Identity();
};

/// Tool pose in the chain's base frame for joint positions q (size dof()). Also fills
/// `ws.T_base_joint`. Precondition: q.size() == chain.dof() (asserted).
Pose forward_kinematics(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                        KinematicsWorkspace& ws) noexcept;

/// Pose of every robot link (indexed like RobotModel::links()) in the chain's base frame, from
/// the joint frames of the last forward_kinematics call. `T_base_link` must have one entry per
/// link (asserted).
void link_poses(const KinematicChain& chain, const KinematicsWorkspace& ws,
                std::vector<Pose>& T_base_link) noexcept;

/// Geometric Jacobian of the tool point in the base frame (rows: linear, then angular), from the
/// joint frames of the last forward_kinematics call. J must be 6 x dof() (asserted). A follower
/// (a mimic joint at the chain's end) adds multiplier times its own column to its master's.
void jacobian(const KinematicChain& chain, const KinematicsWorkspace& ws,
              Eigen::Ref<Jacobian> J) noexcept;

/// Yoshikawa's manipulability sqrt(det(J J^T)) of a 6 x n Jacobian (0 at singularities; |det J|
/// for six joints).
[[nodiscard]] double manipulability(const Eigen::Ref<const Jacobian>& J) noexcept;

}  // namespace reuleaux
