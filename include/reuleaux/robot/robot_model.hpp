// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The robot's whole link tree as loaded from its description (URDF): links, joints, joint
/// limits and geometry. Immutable once built, shared by const reference across threads.

#include "reuleaux/core/types.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace reuleaux {

enum class JointType { Fixed, Revolute, Continuous, Prismatic, Floating, Planar };

/// Human-readable name of a joint type, as in URDF ("revolute", ...).
[[nodiscard]] std::string_view to_string(JointType type) noexcept;

/// True for the one-DOF joint types a kinematic chain can move (revolute, continuous,
/// prismatic).
[[nodiscard]] constexpr bool is_single_dof(JointType type) noexcept {
  return type == JointType::Revolute || type == JointType::Continuous ||
         type == JointType::Prismatic;
}

/// Position limits of one joint (rad or m). Continuous joints have none
/// (`has_position_limits == false`); the chain then uses [-pi, pi] as the joint's range.
struct JointLimits {
  bool has_position_limits = false;
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;  ///< rad/s or m/s; 0 when not given
  double effort = 0.0;    ///< N m or N; 0 when not given
};

/// A joint that follows another: q = multiplier * q_master + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1.0;
  double offset = 0.0;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  std::size_t parent_link = 0;  ///< index into RobotModel::links()
  std::size_t child_link = 0;   ///< index into RobotModel::links()
  /// The joint frame in the parent link's frame at q = 0 (URDF <origin>). The child link's
  /// frame is the joint frame moved by the joint.
  Pose T_parent_joint = Pose::Identity();
  Vector3 axis = Vector3::UnitX();  ///< unit axis in the joint frame
  JointLimits limits;
  std::optional<Mimic> mimic;
};

enum class ShapeType { Box, Cylinder, Sphere, Mesh };

/// One piece of collision or visual geometry of a link.
struct Geometry {
  ShapeType type = ShapeType::Box;
  /// Box: full edge lengths (x, y, z). Cylinder: (radius, length, 0), axis along z.
  /// Sphere: (radius, 0, 0). Mesh: unused.
  Vector3 size = Vector3::Zero();
  std::string mesh_uri;   ///< the filename as written in the description
  std::string mesh_path;  ///< the resolved file on disk (meshes only)
  Vector3 mesh_scale = Vector3::Ones();
  Pose T_link_geometry = Pose::Identity();
};

struct Link {
  std::string name;
  std::optional<std::size_t> parent_joint;  ///< empty for the root link
  std::vector<std::size_t> child_joints;
  std::vector<Geometry> collision;
  std::vector<Geometry> visual;
};

/// The link tree of a robot. Indices into `links()` and `joints()` are stable.
class RobotModel {
 public:
  /// Builds and validates the tree. `source` names the description file in error messages.
  /// Throws reuleaux::Error when the tree is not a single tree, names repeat, or a joint refers to
  /// a link or mimic master that does not exist.
  RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
             std::string source);

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// The file (or other source) the model was read from, for messages.
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  [[nodiscard]] const std::vector<Link>& links() const noexcept { return links_; }
  [[nodiscard]] const std::vector<Joint>& joints() const noexcept { return joints_; }
  [[nodiscard]] std::size_t root_link() const noexcept { return root_; }

  [[nodiscard]] std::optional<std::size_t> find_link(std::string_view name) const noexcept;
  [[nodiscard]] std::optional<std::size_t> find_joint(std::string_view name) const noexcept;
  /// Like find_link, but throws reuleaux::Error naming the source file and the link.
  [[nodiscard]] std::size_t link_index(std::string_view name) const;

  /// Default position of every joint (indexed like `joints()`): 0 clamped into the joint's
  /// limits, mimic joints following their master, floating and planar joints at identity.
  [[nodiscard]] std::vector<double> default_positions() const;

  /// Pose of every link in the root link's frame for the given joint positions (indexed like
  /// `joints()`; entries of fixed, floating and planar joints are ignored).
  [[nodiscard]] std::vector<Pose> link_poses(const std::vector<double>& joint_positions) const;

 private:
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::string source_;
  std::size_t root_ = 0;
  std::vector<std::size_t> topological_joints_;  ///< parents before children
};

/// The transform of a one-DOF joint's motion by q (rotation about, or translation along,
/// `axis`); identity for other joint types.
[[nodiscard]] Pose joint_motion(JointType type, const Vector3& axis, double q) noexcept;

}  // namespace reuleaux
