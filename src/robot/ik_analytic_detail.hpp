// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private support shared by the closed-form IK families (UR, OPW): the chain's joint axes at
// q = 0, structural checks with user-facing reasons, the numerical fit check of a model against
// the chain, and the solver that maps a model's raw solutions to chain solutions within limits.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_analytic.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace reuleaux::detail {

/// Tolerance on the angle between axes for "parallel" / "perpendicular" (rad).
inline constexpr double kAxisTolerance = 1e-9;
/// Tolerance on the deviation from a right angle for the right angles a model represents
/// exactly, with its tilt parameters (UR: axes 1-2, 4-5, 5-6). Covers descriptions that round
/// pi/2 to a few digits (1.5708 deviates by 3.7e-6 rad).
inline constexpr double kTiltTolerance = 1e-4;
/// Tolerance on distances between axes for "intersect" / "coincide" (m).
inline constexpr double kLengthTolerance = 1e-9;
/// Largest accepted difference between the model's and the chain's forward kinematics.
inline constexpr double kFitTolerance = 1e-9;
/// Below this fit error the model is the chain up to rounding and solutions are used as they
/// are; above it each solution is refined by Newton steps on the chain.
inline constexpr double kExactFit = 1e-12;
/// A checked solution is dropped when its pose differs from the target by more than this.
inline constexpr double kAcceptTolerance = 1e-6;
/// With an approximate model, branches are kept when their domains are missed by this much (a
/// model error of 1e-10 grows large near a singularity); they are refined and then accepted
/// only to this tolerance.
inline constexpr double kApproximateSlack = 1e-4;
inline constexpr double kRefinedTolerance = 1e-9;

using Vector6 = Eigen::Matrix<double, 6, 1>;

/// A joint axis as a line in the chain's base frame (unit direction).
struct AxisLine {
  Vector3 point = Vector3::Zero();
  Vector3 direction = Vector3::UnitZ();
};

/// The chain at q = 0: joint axes, tip link (without tool offset) and tool, in the base frame.
struct ZeroGeometry {
  std::array<AxisLine, 6> axes;
  Pose T_base_tip = Pose::Identity();
  Pose T_base_tool = Pose::Identity();
};

/// Empty when the chain has exactly 6 revolute (or continuous) joints, otherwise the reason.
[[nodiscard]] std::string six_revolute_reason(const KinematicChain& chain, std::string_view family);

/// Axes and frames at q = 0. Precondition: six_revolute_reason(chain) is empty.
[[nodiscard]] ZeroGeometry zero_geometry(const KinematicChain& chain);

/// Angle between the directions of two lines, in [0, pi/2].
[[nodiscard]] double line_angle(const Vector3& a, const Vector3& b) noexcept;
/// Shortest distance between two lines.
[[nodiscard]] double line_distance(const AxisLine& a, const AxisLine& b) noexcept;
/// The midpoint of the closest points of two non-parallel lines.
[[nodiscard]] Vector3 closest_midpoint(const AxisLine& a, const AxisLine& b) noexcept;
/// Distance of a point from a line.
[[nodiscard]] double point_line_distance(const Vector3& p, const AxisLine& line) noexcept;

/// Reasons (empty when the relation holds) naming the joints of `chain` by index (0-based).
[[nodiscard]] std::string parallel_reason(const KinematicChain& chain, const ZeroGeometry& g,
                                          std::size_t i, std::size_t j);
[[nodiscard]] std::string perpendicular_reason(const KinematicChain& chain, const ZeroGeometry& g,
                                               std::size_t i, std::size_t j,
                                               double tolerance = kAxisTolerance);
[[nodiscard]] std::string intersect_reason(const KinematicChain& chain, const ZeroGeometry& g,
                                           std::size_t i, std::size_t j);

/// A number for a message ("0.09465").
[[nodiscard]] std::string format_number(double value);

/// +1 or -1: the sign of `value`, +1 for zero.
[[nodiscard]] int sign_of(double value) noexcept;

/// Angle of the unit vector (sin t, 0, cos t) in the frame (x, y, z): t = atan2(v.x, v.z).
[[nodiscard]] double angle_in_xz(const Vector3& v, const Vector3& x, const Vector3& z) noexcept;

/// Largest difference (max of position norm in m and rotation angle in rad) between the chain's
/// forward kinematics and `model_tool_pose` over q = 0 and a few fixed pseudo-random
/// configurations.
[[nodiscard]] double fit_error(const KinematicChain& chain,
                               const std::function<Pose(const std::array<double, 6>&)>& model);

/// The tool correction and fit of a model whose flange pose in the model frame is
/// `model_forward(q)`, placed in the chain's base frame by the frame with axes x, y, z at
/// `origin`.
struct ModelFit {
  Pose T_base_model = Pose::Identity();
  Pose T_flange_tool = Pose::Identity();
  double fit_error = 0.0;
  /// Empty when the model reproduces the chain to kFitTolerance, else why not (names `family`).
  std::string reason;
};
[[nodiscard]] ModelFit fit_model(
    const KinematicChain& chain, const ZeroGeometry& g, const Vector3& x, const Vector3& y,
    const Vector3& z, const Vector3& origin,
    const std::function<Pose(const std::array<double, 6>&)>& model_forward,
    std::string_view family);

/// Throws reuleaux::Error: the chain does not fit the family's solver, and why.
[[noreturn]] void throw_no_fit(const KinematicChain& chain, std::string_view family,
                               const std::string& reason);

/// Model angles t_i = s_i q_i - o_i of joint values q, for a family's parameters with
/// `sign_corrections` s and `offsets` o.
template <class Parameters>
[[nodiscard]] std::array<double, 6> model_angles(const Parameters& p,
                                                 const std::array<double, 6>& q) noexcept {
  std::array<double, 6> t{};
  for (std::size_t i = 0; i < 6; ++i) {
    t[i] = p.sign_corrections[i] * q[i] - p.offsets[i];
  }
  return t;
}

/// Appends the joint values q_i = s_i (t_i + o_i) of model angles t to `out` (unless full).
template <class Parameters>
void store_solution(const Parameters& p, const std::array<double, 6>& t, bool degenerate,
                    AnalyticSolutions& out) noexcept {
  if (out.count == AnalyticSolutions::kMaxSolutions) {
    return;
  }
  for (std::size_t i = 0; i < 6; ++i) {
    out.q[out.count][i] = p.sign_corrections[i] * (t[i] + p.offsets[i]);
  }
  out.degenerate[out.count] = degenerate;
  ++out.count;
}

/// Rotations about the coordinate axes.
[[nodiscard]] Eigen::Matrix3d rot_x(double t) noexcept;
[[nodiscard]] Eigen::Matrix3d rot_y(double t) noexcept;
[[nodiscard]] Eigen::Matrix3d rot_z(double t) noexcept;
/// The same from the angle's cosine and sine.
[[nodiscard]] Eigen::Matrix3d rot_x(double c, double s) noexcept;
[[nodiscard]] Eigen::Matrix3d rot_y(double c, double s) noexcept;
[[nodiscard]] Eigen::Matrix3d rot_z(double c, double s) noexcept;

/// Appends q and every q + 2 pi k (per joint) within [lower - tol, upper + tol] to `result`,
/// clamping onto the limits, with the semantics of append_solution but without comparing
/// against solutions already present: the caller guarantees that q differs modulo 2 pi from
/// every solution it appended before. Returns how many were added.
std::size_t append_equivalents(const std::array<double, 6>& lower,
                               const std::array<double, 6>& upper, const Vector6& q,
                               IkResult& result, double tol = 1e-9);

/// Scratch of AnalyticIkSolver.
class AnalyticIkWorkspace final : public IkWorkspace {
 public:
  explicit AnalyticIkWorkspace(const KinematicChain& chain);

  AnalyticSolutions raw;
  AnalyticSolutions branch;  ///< re-solves while correcting a branch (approximate models)
  std::array<Vector6, AnalyticSolutions::kMaxSolutions> kept;
  KinematicsWorkspace kinematics;
  Jacobian J;
};

/// The IkSolver of a closed-form model composed with base and tool corrections.
class AnalyticIkSolver : public IkSolver {
 public:
  AnalyticIkSolver(const KinematicChain& chain, const Pose& T_base_model, const Pose& T_flange_tool,
                   double fit_error);

  [[nodiscard]] std::size_t dof() const noexcept final { return 6; }
  [[nodiscard]] bool exhaustive() const noexcept final { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const final;
  void solve(const Pose& T_base_tool, IkWorkspace& ws, IkResult& result) const final;

 protected:
  /// The model's closed form for the flange pose in the model frame.
  virtual void raw_inverse(const Pose& T_model_flange, AnalyticSolutions& out,
                           double domain_slack) const noexcept = 0;
  /// The model's flange pose in the model frame.
  [[nodiscard]] virtual Pose model_forward(const std::array<double, 6>& q) const noexcept = 0;

 private:
  /// Newton steps on the chain's forward kinematics; returns the final pose error. A thorough
  /// refinement iterates to rounding; otherwise one step is trusted when it is small.
  double refine(Vector6& q, const Pose& T_base_tool, AnalyticIkWorkspace& ws,
                bool thorough) const noexcept;
  /// For an approximate model: moves q to the chain's solution on the same closed-form branch by
  /// re-solving the model for the target corrected by the model-chain difference at q (a fixed
  /// point iteration that converges where Newton steps stall near singularities).
  void correct_branch(Vector6& q, const Pose& T_base_tool, AnalyticIkWorkspace& ws) const noexcept;
  /// Pose error of q (max of position and rotation-matrix differences).
  double pose_error(const Vector6& q, const Pose& T_base_tool,
                    AnalyticIkWorkspace& ws) const noexcept;

  KinematicChain chain_;
  Pose T_base_model_;
  Pose T_flange_tool_;
  Pose T_model_base_;
  Pose T_tool_flange_;
  bool refine_ = false;
  std::array<double, 6> lower_{};
  std::array<double, 6> upper_{};
};

}  // namespace reuleaux::detail
