// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A serial kinematic chain between two links of a RobotModel, plus an optional tool offset
/// (TCP) after the tip link. Immutable once built; FK and solvers take it by const reference.
///
/// The tool pose is the product
///   T_base_tool(q) = F_0 * M_1(q_1) * F_1 * M_2(q_2) * ... * M_n(q_n) * F_n
/// where F_i are constant transforms (fixed joints and joint origins folded together, the tool
/// offset folded into F_n) and M_i is the motion of joint i about (or along) its axis, expressed
/// in the frame where it acts. A path may go up the tree before going down: a joint crossed from
/// child to parent moves with its axis negated.
///
/// Mimic joints on the path: one whose master is not a moving joint of the chain stays at the
/// position its master gives it (ChainOptions::fixed_joint_positions or the default) and is folded
/// into the constant transforms. One whose master is a chain joint and that comes after the
/// chain's last moving joint (a finger following the gripper joint) is a *follower*: it moves with
/// its master, q_f = multiplier * q_master + offset, and forward kinematics, link poses and the
/// Jacobian include it. The product then reads
///   T_base_tool(q) = F_0 M_1 F_1 ... M_n F_n  Mf_1(q_f1) G_1 ... Mf_m(q_fm) G_m
/// with F_n ending at the first follower's joint frame and the tool offset folded into G_m.
/// A mimic joint following a chain joint with moving joints after it is refused.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/chain_selection.hpp"  // default_tip_link, for chains built without a tip
#include "reuleaux/robot/robot_model.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace reuleaux {

class KinematicChain;

/// True when `a` and `b` give the same joint frames and tool pose for every q (the same joints,
/// constant transforms and followers, e.g. a chain and its copy).
[[nodiscard]] bool same_kinematics(const KinematicChain& a, const KinematicChain& b) noexcept;

/// The most moving joints a chain may have.
inline constexpr int kMaxChainDof = 64;
/// The largest magnitude of a revolute joint limit, rad: beyond it v + 2 pi loses the 2 pi.
inline constexpr double kMaxRevoluteLimit = 1e4;
/// The most 2 pi equivalents one IK solution may have within a chain's limits (the product over
/// the revolute joints of the equivalents each joint's range holds); chains whose limits allow
/// more are rejected, so that expanding solutions into their equivalents stays bounded.
inline constexpr double kMaxEquivalentsPerSolution = 65536.0;

struct ChainOptions {
  std::string base_link;  ///< the frame the tool pose is expressed in
  std::string tip_link;   ///< the last link of the chain
  /// Tool centre point in the tip link's frame (the "tool offset").
  Pose T_tip_tool = Pose::Identity();
  /// Positions of joints that are not part of the chain (e.g. a mobile robot's torso height),
  /// by joint name; joints not listed take RobotModel::default_positions().
  std::map<std::string, double> fixed_joint_positions;
};

/// One moving joint of a chain.
struct ChainJoint {
  std::size_t model_joint = 0;  ///< index into RobotModel::joints()
  JointType type = JointType::Revolute;
  Vector3 axis = Vector3::UnitZ();  ///< in the frame where the joint acts (sign applied)
  double lower = 0.0;               ///< rad or m
  double upper = 0.0;               ///< rad or m
};

/// A mimic joint at the end of a chain that moves with a chain joint (see the file comment).
struct ChainFollower {
  std::string name;             ///< the mimic joint's name
  std::size_t model_joint = 0;  ///< index into RobotModel::joints()
  std::size_t master = 0;       ///< index of the chain joint it follows (into joints())
  double multiplier = 1.0;      ///< q_f = multiplier * q_master + offset
  double offset = 0.0;          ///< rad or m
  JointType type = JointType::Revolute;
  Vector3 axis = Vector3::UnitZ();  ///< in the frame where the joint acts (sign applied)
  /// Constant transform from this follower's moved frame to the next follower's joint frame, or
  /// to the tool for the last follower (tool offset included).
  Pose T_after = Pose::Identity();
};

/// Where a link of the robot sits relative to the chain: its pose in the chain's base frame is
/// `T_base_frame(anchor) * T_anchor_link`, with anchor = -1 meaning the base frame itself.
struct LinkAnchor {
  /// Index of the chain joint whose moved frame carries the link (dof() + k for follower k), or
  /// -1.
  int anchor = -1;
  Pose T_anchor_link = Pose::Identity();
};

class KinematicChain {
 public:
  /// Builds the chain. Throws reuleaux::Error (naming the source file and the item) when a link
  /// is unknown, when a joint on the path is floating or planar, when a mimic joint following a
  /// chain joint has moving joints after it, or when a fixed-joint position names an unknown
  /// joint.
  KinematicChain(const RobotModel& model, const ChainOptions& options);

  [[nodiscard]] std::size_t dof() const noexcept { return joints_.size(); }
  [[nodiscard]] const std::vector<ChainJoint>& joints() const noexcept { return joints_; }
  /// F_0 ... F_n (n + 1 constant transforms, tool offset folded into the last). When the chain
  /// has followers, F_n ends at the first follower and the tool is reached through followers():
  /// code that computes the tool pose from these transforms alone must refuse such chains.
  [[nodiscard]] const std::vector<Pose>& fixed_transforms() const noexcept { return fixed_; }
  /// The mimic joints after the last moving joint that move with a chain joint, in path order.
  [[nodiscard]] const std::vector<ChainFollower>& followers() const noexcept { return followers_; }
  [[nodiscard]] const std::vector<std::string>& joint_names() const noexcept {
    return joint_names_;
  }
  [[nodiscard]] const JointVector& lower_limits() const noexcept { return lower_; }
  [[nodiscard]] const JointVector& upper_limits() const noexcept { return upper_; }
  [[nodiscard]] const std::string& base_link() const noexcept { return base_link_; }
  [[nodiscard]] const std::string& tip_link() const noexcept { return tip_link_; }
  [[nodiscard]] const Pose& tool_offset() const noexcept { return T_tip_tool_; }
  [[nodiscard]] const std::string& robot_name() const noexcept { return robot_name_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

  /// Every link of the robot (indexed like RobotModel::links()) located relative to the chain.
  [[nodiscard]] const std::vector<LinkAnchor>& link_anchors() const noexcept { return anchors_; }
  /// Pose of the chain's base link in the robot's root link frame, with the chain at q = 0
  /// and the other joints at their fixed positions.
  [[nodiscard]] const Pose& T_root_base() const noexcept { return T_root_base_; }

  /// An upper bound on the distance from the base frame's origin to the tool: the sum of the
  /// lengths of the constant offsets along the chain (plus prismatic travel).
  [[nodiscard]] double reach_radius() const noexcept { return reach_radius_; }

  /// True when every q_i is within [lower_i - tol, upper_i + tol].
  [[nodiscard]] bool within_limits(const Eigen::Ref<const JointVector>& q,
                                   double tol = 1e-9) const noexcept;

 private:
  /// Throws unless every limit is finite and the revolute ranges keep 2 pi expansions bounded.
  void check_joint_ranges() const;
  std::vector<ChainJoint> joints_;
  std::vector<ChainFollower> followers_;
  std::vector<Pose> fixed_;
  std::vector<std::string> joint_names_;
  JointVector lower_;
  JointVector upper_;
  std::string base_link_;
  std::string tip_link_;
  Pose T_tip_tool_ = Pose::Identity();
  std::string robot_name_;
  std::string source_;
  std::vector<LinkAnchor> anchors_;
  Pose T_root_base_ = Pose::Identity();
  double reach_radius_ = 0.0;
};

/// Why a solver that models only the moving joints (every IK solver: closed forms, numeric,
/// IKFast) cannot serve `chain`: its followers, named with their masters. Empty when the chain
/// has none.
[[nodiscard]] std::string followers_reason(const KinematicChain& chain);

}  // namespace reuleaux
