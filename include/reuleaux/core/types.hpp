// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Basic value types. Units are SI throughout: metres, radians, seconds.
/// Poses are named by their frames: `T_a_b` is frame b expressed in frame a, so
/// `T_world_tool = T_world_base * T_base_tool`.

#include <Eigen/Geometry>

namespace reuleaux {

/// A rigid transform (rotation + translation).
using Pose = Eigen::Isometry3d;

/// Joint positions (rad for revolute joints, m for prismatic ones), ordered as the chain's
/// `joint_names()`.
using JointVector = Eigen::VectorXd;

using Vector3 = Eigen::Vector3d;

/// A 6 x n matrix: rows 0-2 linear velocity, rows 3-5 angular velocity.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

}  // namespace reuleaux
