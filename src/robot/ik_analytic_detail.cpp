// SPDX-License-Identifier: BSD-3-Clause
#include "ik_analytic_detail.hpp"

#include "reuleaux/core/error.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

namespace reuleaux::detail {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInvTwoPi = 0.5 * std::numbers::inv_pi;
constexpr double kDegree = 180.0 / std::numbers::pi;

std::string joint_label(const KinematicChain& chain, std::size_t i) {
  return "joint '" + chain.joint_names()[i] + "'";
}

}  // namespace

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(6);
  out << (std::abs(value) < 1e-15 ? 0.0 : value);
  return out.str();
}

int sign_of(double value) noexcept { return value < 0.0 ? -1 : 1; }

std::string six_revolute_reason(const KinematicChain& chain, std::string_view family) {
  if (std::string reason = followers_reason(chain); !reason.empty()) {
    return reason;
  }
  const std::string needs = "; the " + std::string(family) + " solver needs 6 revolute joints";
  if (chain.dof() != 6) {
    return std::to_string(chain.dof()) + (chain.dof() == 1 ? " joint" : " joints") + needs;
  }
  for (std::size_t i = 0; i < 6; ++i) {
    if (chain.joints()[i].type == JointType::Prismatic) {
      return joint_label(chain, i) + " is prismatic" + needs;
    }
  }
  return {};
}

ZeroGeometry zero_geometry(const KinematicChain& chain) {
  assert(chain.dof() == 6);
  KinematicsWorkspace ws(chain);
  const JointVector zero = JointVector::Zero(6);
  ZeroGeometry g;
  g.T_base_tool = forward_kinematics(chain, zero, ws);
  g.T_base_tip = g.T_base_tool * chain.tool_offset().inverse();
  for (std::size_t i = 0; i < 6; ++i) {
    const Pose& T = ws.T_base_joint[i];
    g.axes[i].point = T.translation();
    g.axes[i].direction = (T.linear() * chain.joints()[i].axis).normalized();
  }
  return g;
}

double line_angle(const Vector3& a, const Vector3& b) noexcept {
  // atan2 of |cross| and |dot| is accurate near 0 and near pi/2 alike.
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

double point_line_distance(const Vector3& p, const AxisLine& line) noexcept {
  return (p - line.point).cross(line.direction).norm();
}

double line_distance(const AxisLine& a, const AxisLine& b) noexcept {
  const Vector3 n = a.direction.cross(b.direction);
  const double s = n.norm();
  if (s < 1e-12) {
    return point_line_distance(b.point, a);
  }
  return std::abs((b.point - a.point).dot(n)) / s;
}

Vector3 closest_midpoint(const AxisLine& a, const AxisLine& b) noexcept {
  // Minimise |a.p + s a.d - b.p - t b.d| over s, t (unit directions).
  const Vector3 w = a.point - b.point;
  const double c = a.direction.dot(b.direction);
  const double d = a.direction.dot(w);
  const double e = b.direction.dot(w);
  const double den = 1.0 - c * c;
  const double s = (c * e - d) / den;
  const double t = (e - c * d) / den;
  return 0.5 * ((a.point + s * a.direction) + (b.point + t * b.direction));
}

std::string parallel_reason(const KinematicChain& chain, const ZeroGeometry& g, std::size_t i,
                            std::size_t j) {
  const double angle = line_angle(g.axes[i].direction, g.axes[j].direction);
  if (angle <= kAxisTolerance) {
    return {};
  }
  return joint_label(chain, j) + " axis is not parallel to " + joint_label(chain, i) + " (angle " +
         format_number(angle * kDegree) + " deg)";
}

std::string perpendicular_reason(const KinematicChain& chain, const ZeroGeometry& g, std::size_t i,
                                 std::size_t j, double tolerance) {
  const double angle = line_angle(g.axes[i].direction, g.axes[j].direction);
  if (std::numbers::pi / 2 - angle <= tolerance) {
    return {};
  }
  return joint_label(chain, j) + " axis is not perpendicular to " + joint_label(chain, i) +
         " (angle " + format_number(angle * kDegree) + " deg)";
}

std::string intersect_reason(const KinematicChain& chain, const ZeroGeometry& g, std::size_t i,
                             std::size_t j) {
  const double distance = line_distance(g.axes[i], g.axes[j]);
  if (distance <= kLengthTolerance) {
    return {};
  }
  return "axes of " + joint_label(chain, i) + " and " + joint_label(chain, j) +
         " do not intersect (distance " + format_number(distance) + " m)";
}

double angle_in_xz(const Vector3& v, const Vector3& x, const Vector3& z) noexcept {
  return std::atan2(v.dot(x), v.dot(z));
}

double fit_error(const KinematicChain& chain,
                 const std::function<Pose(const std::array<double, 6>&)>& model) {
  KinematicsWorkspace ws(chain);
  std::mt19937_64 rng(0x5eed0f17ULL);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  double worst = 0.0;
  constexpr int kConfigurations = 8;
  for (int k = 0; k < kConfigurations; ++k) {
    std::array<double, 6> q{};
    if (k > 0) {
      for (double& v : q) {
        v = angle(rng);
      }
    }
    const Pose T_chain = forward_kinematics(chain, Eigen::Map<const Vector6>(q.data()), ws);
    const Pose T_model = model(q);
    const double dp = (T_chain.translation() - T_model.translation()).norm();
    const double dr =
        std::abs(Eigen::AngleAxisd(T_chain.linear().transpose() * T_model.linear()).angle());
    worst = std::max({worst, dp, dr});
    if (!std::isfinite(dp) || !std::isfinite(dr)) {
      return std::numeric_limits<double>::infinity();
    }
  }
  return worst;
}

ModelFit fit_model(const KinematicChain& chain, const ZeroGeometry& g, const Vector3& x,
                   const Vector3& y, const Vector3& z, const Vector3& origin,
                   const std::function<Pose(const std::array<double, 6>&)>& model_forward,
                   std::string_view family) {
  ModelFit out;
  out.T_base_model.linear().col(0) = x;
  out.T_base_model.linear().col(1) = y;
  out.T_base_model.linear().col(2) = z;
  out.T_base_model.translation() = origin;
  out.T_flange_tool =
      (out.T_base_model * model_forward(std::array<double, 6>{})).inverse() * g.T_base_tool;
  out.fit_error = fit_error(chain, [&](const std::array<double, 6>& q) {
    return out.T_base_model * model_forward(q) * out.T_flange_tool;
  });
  if (!(out.fit_error <= kFitTolerance)) {
    out.reason = "the " + std::string(family) +
                 " model reproduces the chain's forward kinematics only to " +
                 format_number(out.fit_error) +
                 " (m or rad); the joint axes are close to, but not in, the " +
                 std::string(family) + " arrangement";
  }
  return out;
}

void throw_no_fit(const KinematicChain& chain, std::string_view family, const std::string& reason) {
  throw Error(chain.source() + ": chain '" + chain.base_link() + "' -> '" + chain.tip_link() +
              "' does not fit the " + std::string(family) + " solver: " + reason);
}

Eigen::Matrix3d rot_x(double c, double s) noexcept {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d rot_x(double t) noexcept { return rot_x(std::cos(t), std::sin(t)); }

Eigen::Matrix3d rot_y(double c, double s) noexcept {
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d rot_z(double c, double s) noexcept {
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d rot_y(double t) noexcept { return rot_y(std::cos(t), std::sin(t)); }

Eigen::Matrix3d rot_z(double t) noexcept { return rot_z(std::cos(t), std::sin(t)); }

std::size_t append_equivalents(const std::array<double, 6>& lower,
                               const std::array<double, 6>& upper, const Vector6& q,
                               IkResult& result, double tol) {
  std::array<double, 6> first{};
  std::array<int, 6> variants{};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto qi = q[static_cast<Eigen::Index>(i)];
    double v = qi + kTwoPi * std::ceil((lower[i] - tol - qi) * kInvTwoPi);
    if (v > upper[i] + tol) {
      return 0;
    }
    first[i] = v;
    variants[i] = result.expand_equivalents ? equivalents_from(v, upper[i], tol) : 1;
  }
  std::size_t total = 1;
  for (const int v : variants) {
    total *= static_cast<std::size_t>(v);
  }
  // Grow the storage once (amortised doubling, as IkResult::push does), then write in place.
  if (result.solutions.rows() != 6) {
    result.solutions.resize(6, 0);
  }
  const auto needed = static_cast<Eigen::Index>(result.count + total);
  if (result.solutions.cols() < needed) {
    result.solutions.conservativeResize(
        Eigen::NoChange, std::max<Eigen::Index>(needed, 2 * result.solutions.cols()));
  }
  // The first solution, then for each joint in turn the block written so far copied once per
  // further equivalent of that joint, with the joint's entry shifted (joint 1 varies fastest).
  double* const first_column = result.solutions.col(static_cast<Eigen::Index>(result.count)).data();
  for (std::size_t i = 0; i < 6; ++i) {
    first_column[i] = std::clamp(first[i], lower[i], upper[i]);
  }
  std::size_t block = 1;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto n = static_cast<std::size_t>(variants[i]);
    for (std::size_t k = 1; k < n; ++k) {
      double* const copy = first_column + 6 * block * k;
      std::copy(first_column, first_column + 6 * block, copy);
      const double v = std::clamp(first[i] + kTwoPi * static_cast<double>(k), lower[i], upper[i]);
      for (std::size_t b = 0; b < block; ++b) {
        copy[6 * b + i] = v;
      }
    }
    block *= n;
  }
  result.count += total;
  result.status = IkStatus::Solved;
  return total;
}

AnalyticIkWorkspace::AnalyticIkWorkspace(const KinematicChain& chain)
    : kinematics(chain), J(6, static_cast<Eigen::Index>(chain.dof())) {}

AnalyticIkSolver::AnalyticIkSolver(const KinematicChain& chain, const Pose& T_base_model,
                                   const Pose& T_flange_tool, double fit_error)
    : chain_(chain),
      T_base_model_(T_base_model),
      T_flange_tool_(T_flange_tool),
      T_model_base_(T_base_model.inverse()),
      T_tool_flange_(T_flange_tool.inverse()),
      refine_(fit_error > kExactFit) {
  assert(chain.dof() == 6);
  for (std::size_t i = 0; i < 6; ++i) {
    lower_[i] = chain.lower_limits()[static_cast<Eigen::Index>(i)];
    upper_[i] = chain.upper_limits()[static_cast<Eigen::Index>(i)];
  }
}

std::unique_ptr<IkWorkspace> AnalyticIkSolver::make_workspace() const {
  return std::make_unique<AnalyticIkWorkspace>(chain_);
}

namespace {

// A pose whose rotation part is a rotation (to rounding) and whose entries are finite. Anything
// else has no exact solution.
bool is_rigid(const Pose& T) noexcept {
  if (!T.matrix().allFinite()) {
    return false;
  }
  const Eigen::Matrix3d E = T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity();
  return E.cwiseAbs().maxCoeff() <= 1e-9 && T.linear().determinant() > 0.0;
}

// Into [-pi, pi] (up to rounding); std::remainder is several times slower.
double wrap(double a) noexcept { return a - kTwoPi * std::floor(a * kInvTwoPi + 0.5); }

// Two wrapped joint vectors equal modulo 2 pi per joint.
bool same_modulo_two_pi(const Vector6& a, const Vector6& b, double tol) noexcept {
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (d > tol && d < kTwoPi - tol) {
      return false;
    }
  }
  return true;
}

}  // namespace

double AnalyticIkSolver::pose_error(const Vector6& q, const Pose& T_base_tool,
                                    AnalyticIkWorkspace& ws) const noexcept {
  const Pose T = forward_kinematics(chain_, q, ws.kinematics);
  const double dp = (T.translation() - T_base_tool.translation()).cwiseAbs().maxCoeff();
  const double dr = (T.linear() - T_base_tool.linear()).cwiseAbs().maxCoeff();
  return std::max(dp, dr);
}

double AnalyticIkSolver::refine(Vector6& q, const Pose& T_base_tool, AnalyticIkWorkspace& ws,
                                bool thorough) const noexcept {
  // The model matches the chain only to the URDF's rounding (fit error <= kFitTolerance), so a
  // regular q is within ~1e-9 / (smallest singular value) of a true solution and one Newton
  // step lands on it to rounding. Large steps (near a singularity) are checked, repeated while
  // they help, and undone when they do not.
  const int max_steps = thorough ? 12 : 4;
  for (int step = 0;; ++step) {
    const Pose T = forward_kinematics(chain_, q, ws.kinematics);
    const double error =
        std::max((T.translation() - T_base_tool.translation()).cwiseAbs().maxCoeff(),
                 (T.linear() - T_base_tool.linear()).cwiseAbs().maxCoeff());
    if (error < 1e-15 || step == max_steps) {
      return error;
    }
    Vector6 e;
    e.head<3>() = T_base_tool.translation() - T.translation();
    const Eigen::Matrix3d dR = T_base_tool.linear() * T.linear().transpose();
    e.tail<3>() = 0.5 * Vector3(dR(2, 1) - dR(1, 2), dR(0, 2) - dR(2, 0), dR(1, 0) - dR(0, 1));
    jacobian(chain_, ws.kinematics, ws.J);
    const Eigen::Matrix<double, 6, 6> J = ws.J;
    const Vector6 dq = Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>>(J).solve(e);
    if (!dq.allFinite()) {
      return error;
    }
    const double size = dq.cwiseAbs().maxCoeff();
    if (size <= (thorough ? 1e-12 : 1e-8)) {
      q += dq;  // converged to rounding; the error can only have shrunk
      return error;
    }
    const Vector6 stepped = q + dq;
    if (pose_error(stepped, T_base_tool, ws) >= error) {
      return error;
    }
    q = stepped;
  }
}

void AnalyticIkSolver::correct_branch(Vector6& q, const Pose& T_base_tool,
                                      AnalyticIkWorkspace& ws) const noexcept {
  constexpr int kIterations = 6;
  for (int it = 0; it < kIterations; ++it) {
    const Pose f = forward_kinematics(chain_, q, ws.kinematics);
    if (std::max((f.translation() - T_base_tool.translation()).cwiseAbs().maxCoeff(),
                 (f.linear() - T_base_tool.linear()).cwiseAbs().maxCoeff()) < 1e-14) {
      return;
    }
    std::array<double, 6> qa{};
    for (std::size_t i = 0; i < 6; ++i) {
      qa[i] = q[static_cast<Eigen::Index>(i)];
    }
    const Pose g = T_base_model_ * model_forward(qa) * T_flange_tool_;
    // At the fixed point g(q) = g(q) f(q)^-1 T, i.e. f(q) = T.
    const Pose corrected = g * f.inverse() * T_base_tool;
    raw_inverse(T_model_base_ * corrected * T_tool_flange_, ws.branch, kApproximateSlack);
    double best = std::numeric_limits<double>::infinity();
    Vector6 next = q;
    for (std::size_t k = 0; k < ws.branch.count; ++k) {
      Vector6 candidate;
      double distance = 0.0;
      for (std::size_t i = 0; i < 6; ++i) {
        const auto ii = static_cast<Eigen::Index>(i);
        candidate[ii] = wrap(ws.branch.q[k][i]);
        const double d = std::abs(candidate[ii] - q[ii]);
        distance = std::max(distance, std::min(d, kTwoPi - d));
      }
      if (distance < best) {
        best = distance;
        next = candidate;
      }
    }
    if (!next.allFinite()) {
      return;
    }
    q = next;
  }
}

void AnalyticIkSolver::solve(const Pose& T_base_tool, IkWorkspace& workspace,
                             IkResult& result) const {
  assert(dynamic_cast<AnalyticIkWorkspace*>(&workspace) != nullptr);
  auto& ws = static_cast<AnalyticIkWorkspace&>(workspace);
  result.reset(6);
  if (!is_rigid(T_base_tool)) {
    return;
  }
  const Pose T_model_flange = T_model_base_ * T_base_tool * T_tool_flange_;
  raw_inverse(T_model_flange, ws.raw, refine_ ? kApproximateSlack : kAnalyticDomainSlack);
  if (!ws.raw.reachable) {
    result.status = IkStatus::OutOfReach;
    return;
  }
  std::size_t kept = 0;
  for (std::size_t k = 0; k < ws.raw.count; ++k) {
    Vector6 q;
    for (std::size_t i = 0; i < 6; ++i) {
      q[static_cast<Eigen::Index>(i)] = wrap(ws.raw.q[k][i]);
    }
    if (!q.allFinite()) {
      continue;
    }
    if (refine_) {
      const bool thorough = ws.raw.degenerate[k];
      if (thorough) {
        correct_branch(q, T_base_tool, ws);
      }
      if (refine(q, T_base_tool, ws, thorough) >
          (thorough ? kRefinedTolerance : kAcceptTolerance)) {
        continue;
      }
      q = q.unaryExpr([](double v) { return wrap(v); });
    } else if (ws.raw.degenerate[k] && pose_error(q, T_base_tool, ws) > kAcceptTolerance) {
      continue;
    }
    bool duplicate = false;
    for (std::size_t j = 0; j < kept && !duplicate; ++j) {
      duplicate = same_modulo_two_pi(ws.kept[j], q, 1e-9);
    }
    if (duplicate) {
      continue;
    }
    ws.kept[kept++] = q;
    append_equivalents(lower_, upper_, q, result);
  }
  result.status = result.count > 0 ? IkStatus::Solved : IkStatus::NoSolution;
}

}  // namespace reuleaux::detail
