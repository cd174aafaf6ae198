// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_shoulder.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "ik_analytic_detail.hpp"
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace reuleaux {

namespace {

using detail::AxisLine;
using detail::format_number;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Distances (m) within which axes meet or a point lies on an axis.
constexpr double kMeetTolerance = 1e-9;
/// Below this distance (m) from an axis a point's rotation about it is undefined.
constexpr double kOnAxis = 1e-12;
/// Accepted pose error of a solution (m and rad), after refinement.
constexpr double kAccept = 1e-9;
/// Solutions further than this from the target are not refined but dropped.
constexpr double kRefineFrom = 1e-4;
constexpr int kRefineSteps = 4;
constexpr double kDomainSlack = 1e-10;

std::string joint_label(const KinematicChain& chain, std::size_t i) {
  return "joint '" + chain.joint_names()[i] + "'";
}

AxisLine axis_line(const ShoulderModel& m, std::size_t i) { return {m.point[i], m.direction[i]}; }

/// An angle with its cosine and sine.
struct Turn {
  double angle = 0.0;
  double c = 1.0;
  double s = 0.0;
};

Turn turn_of(double y, double x) noexcept {
  const double r = std::hypot(x, y);
  if (r == 0.0) {
    return {};
  }
  return {std::atan2(y, x), x / r, y / r};
}

/// Rotation by `t` about the unit axis w (Rodrigues), or by -t when `inverse`.
Eigen::Matrix3d rotation(const Vector3& w, const Turn& t, bool inverse = false) noexcept {
  const double s = inverse ? -t.s : t.s;
  Eigen::Matrix3d K;
  K << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return Eigen::Matrix3d::Identity() * t.c + s * K + (1.0 - t.c) * (w * w.transpose());
}

/// The motion of joint i by angle t (or -t): x -> p + R (x - p), for the axis through p.
Pose screw(const ShoulderModel& m, std::size_t i, const Turn& t, bool inverse = false) noexcept {
  Pose T = Pose::Identity();
  T.linear() = rotation(m.direction[i], t, inverse);
  T.translation() = m.point[i] - T.linear() * m.point[i];
  return T;
}

/// Whether some angle + 2 pi k lies within the limits of joint i (all pass without limits).
bool within(const ShoulderLimits* limits, std::size_t i, double angle) noexcept {
  if (limits == nullptr) {
    return true;
  }
  const double lo = limits->lower[i] - 1e-9;
  const double shifted = angle + kTwoPi * std::ceil((lo - angle) / kTwoPi);
  return shifted <= limits->upper[i] + 1e-9;
}

/// Subproblem 1: the angle about the unit axis w that turns u onto v (both relative to a point
/// of the axis). 0 when u or v lies on the axis.
Turn turn_onto(const Vector3& w, const Vector3& u, const Vector3& v) noexcept {
  const Vector3 up = u - w * w.dot(u);
  const Vector3 vp = v - w * w.dot(v);
  if (up.norm() < kOnAxis || vp.norm() < kOnAxis) {
    return {};
  }
  return turn_of(w.dot(up.cross(vp)), up.dot(vp));
}

/// Subproblem 2: the angle pairs (t1, t2) with R(w1, t1) R(w2, t2) u = v, for axes through one
/// point (u, v relative to it, w1 and w2 not parallel). Returns how many (0 to 2).
int turn_twice(const Vector3& w1, const Vector3& w2, const Vector3& u, const Vector3& v,
               double slack, std::array<std::array<Turn, 2>, 2>& t) noexcept {
  const double a = w1.dot(w2);
  const double den = 1.0 - a * a;
  const double alpha = (w1.dot(v) - a * w2.dot(u)) / den;
  const double beta = (w2.dot(u) - a * w1.dot(v)) / den;
  const Vector3 n = w1.cross(w2);
  const double g2 =
      (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * a) / n.squaredNorm();
  if (g2 < -slack) {
    return 0;
  }
  const double g = std::sqrt(std::max(g2, 0.0));
  std::size_t k = 0;
  for (const double sign : {1.0, -1.0}) {
    const Vector3 c = alpha * w1 + beta * w2 + sign * g * n;
    t[k] = {turn_onto(w1, c, v), turn_onto(w2, u, c)};
    ++k;
    if (g == 0.0) {
      break;
    }
  }
  return static_cast<int>(k);
}

/// Subproblem 3: the angles t of joint i with |screw(i, t) p - q| = delta. Returns how many.
int turn_to_distance(const ShoulderModel& m, std::size_t i, const Vector3& p, const Vector3& q,
                     double delta, double slack, std::array<Turn, 2>& t) noexcept {
  const Vector3& w = m.direction[i];
  const Vector3 u = p - m.point[i];
  const Vector3 v = q - m.point[i];
  const Vector3 up = u - w * w.dot(u);
  const Vector3 vp = v - w * w.dot(v);
  const double along = w.dot(u - v);
  const double d2 = delta * delta - along * along;
  const double nu = up.norm();
  const double nv = vp.norm();
  const double c = (nu * nu + nv * nv - d2) / (2.0 * nu * nv);
  if (c > 1.0 + slack || c < -1.0 - slack) {
    return 0;
  }
  const Turn t0 = turn_of(w.dot(up.cross(vp)), up.dot(vp));
  const double cp = std::clamp(c, -1.0, 1.0);
  const double sp = std::sqrt(1.0 - cp * cp);
  const double phi = std::acos(cp);
  // t0 - phi and t0 + phi.
  t[0] = {t0.angle - phi, t0.c * cp + t0.s * sp, t0.s * cp - t0.c * sp};
  if (phi == 0.0) {
    return 1;
  }
  t[1] = {t0.angle + phi, t0.c * cp - t0.s * sp, t0.s * cp + t0.c * sp};
  return 2;
}

/// The closed form with joint 7's motion given as `T_zero_inv_e7_inv` = M^-1 e7^-1.
void solve_with(const ShoulderModel& m, const Pose& T_base_tool, double q7,
                const Pose& T_zero_inv_e7_inv, const ShoulderLimits* limits, ShoulderSolutions& out,
                double domain_slack) noexcept {
  out.count = 0;
  // T = e1 ... e7 M, so G = e1 ... e6 = T M^-1 e7^-1.
  const Pose G = T_base_tool * T_zero_inv_e7_inv;
  const Vector3& S = m.shoulder;
  const Vector3& W = m.wrist;
  // e5 and e6 keep the wrist, e1 to e3 the shoulder: |e4 W - S| = |G W - S|.
  std::array<Turn, 2> elbow{};
  const int elbows = turn_to_distance(m, 3, W, S, (G * W - S).norm(), domain_slack, elbow);
  // G^-1 S, from G's rotation and translation.
  const Vector3 S_six = G.linear().transpose() * (S - G.translation());
  const Vector3 w3_normal = m.direction[2].unitOrthogonal();
  for (int e = 0; e < elbows; ++e) {
    const Turn& q4 = elbow[static_cast<std::size_t>(e)];
    if (!within(limits, 3, q4.angle)) {
      continue;
    }
    const Pose e4_inv = screw(m, 3, q4, true);
    // G^-1 S = e6^-1 e5^-1 e4^-1 S, so e5 e6 (G^-1 S) = e4^-1 S.
    std::array<std::array<Turn, 2>, 2> wrist{};
    const int wrists =
        turn_twice(m.direction[4], m.direction[5], S_six - W, e4_inv * S - W, domain_slack, wrist);
    for (int w = 0; w < wrists; ++w) {
      const Turn& q5 = wrist[static_cast<std::size_t>(w)][0];
      const Turn& q6 = wrist[static_cast<std::size_t>(w)][1];
      if (!within(limits, 4, q5.angle) || !within(limits, 5, q6.angle)) {
        continue;
      }
      // e1 e2 e3 = G e6^-1 e5^-1 e4^-1: a rotation about the shoulder.
      const Eigen::Matrix3d R = G.linear() * rotation(m.direction[5], q6, true) *
                                rotation(m.direction[4], q5, true) * e4_inv.linear();
      std::array<std::array<Turn, 2>, 2> shoulder{};
      const int shoulders = turn_twice(m.direction[0], m.direction[1], m.direction[2],
                                       R * m.direction[2], domain_slack, shoulder);
      for (int s = 0; s < shoulders && out.count < ShoulderSolutions::kMaxSolutions; ++s) {
        const Turn& q1 = shoulder[static_cast<std::size_t>(s)][0];
        const Turn& q2 = shoulder[static_cast<std::size_t>(s)][1];
        if (!within(limits, 0, q1.angle) || !within(limits, 1, q2.angle)) {
          continue;
        }
        const Vector3 x = rotation(m.direction[1], q2, true) *
                          (rotation(m.direction[0], q1, true) * (R * w3_normal));
        const double q3 = turn_onto(m.direction[2], w3_normal, x).angle;
        if (!within(limits, 2, q3)) {
          continue;
        }
        out.q[out.count++] = {q1.angle, q2.angle, q3, q4.angle, q5.angle, q6.angle, q7};
      }
    }
  }
}

/// Pose error (max of the position norm in m and the rotation angle in rad) and the error twist
/// (linear, angular) that moves `T` onto `target`.
double pose_error(const Pose& T, const Pose& target, detail::Vector6& e) noexcept {
  e.head<3>() = target.translation() - T.translation();
  const Eigen::AngleAxisd r(target.linear() * T.linear().transpose());
  e.tail<3>() = r.angle() * r.axis();
  return std::max(e.head<3>().norm(), std::abs(r.angle()));
}

class ShoulderWorkspace final : public IkWorkspace {
 public:
  explicit ShoulderWorkspace(const KinematicChain& chain) : kinematics(chain), q(7), J(6, 7) {}
  ShoulderSolutions raw;
  KinematicsWorkspace kinematics;
  JointVector q;
  Jacobian J;
};

class ShoulderSolver final : public IkSolver {
 public:
  ShoulderSolver(const KinematicChain& chain, const ShoulderModel& model, int samples)
      : chain_(chain), model_(model) {
    for (std::size_t i = 0; i < 7; ++i) {
      limits_.lower[i] = chain.lower_limits()[static_cast<Eigen::Index>(i)];
      limits_.upper[i] = chain.upper_limits()[static_cast<Eigen::Index>(i)];
    }
    const double lo = limits_.lower[6];
    const double hi = limits_.upper[6];
    const Pose zero_inv = model.T_base_tool_zero.inverse();
    for (int k = 0; k < samples; ++k) {
      const double q7 = samples == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (samples - 1);
      joint7_.push_back(q7);
      after_six_.push_back(zero_inv * screw(model, 6, {q7, std::cos(q7), std::sin(q7)}, true));
    }
  }

  [[nodiscard]] std::string_view name() const noexcept override { return "shoulder"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 7; }
  [[nodiscard]] bool exhaustive() const noexcept override { return false; }
  [[nodiscard]] bool closed_form() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return std::make_unique<ShoulderWorkspace>(chain_);
  }

  void solve(const Pose& T_base_tool, IkWorkspace& workspace, IkResult& result) const override {
    auto& ws = static_cast<ShoulderWorkspace&>(workspace);
    result.reset(7);
    for (std::size_t k = 0; k < joint7_.size(); ++k) {
      solve_with(model_, T_base_tool, joint7_[k], after_six_[k], &limits_, ws.raw, kDomainSlack);
      for (std::size_t s = 0; s < ws.raw.count; ++s) {
        for (Eigen::Index i = 0; i < 7; ++i) {
          ws.q[i] = ws.raw.q[s][static_cast<std::size_t>(i)];
        }
        // (A configuration with no 2 pi equivalent within the limits costs no forward
        // kinematics.)
        if (count_equivalents(chain_, ws.q, kAccept) > 0 && accurate(T_base_tool, ws)) {
          append_solution(chain_, ws.q, result);
        }
      }
    }
    if (result.count == 0) {
      result.status = IkStatus::NotConverged;
    }
  }

 private:
  /// Whether ws.q reaches the target to kAccept, after Newton steps on the chain when it misses
  /// by a little (rounding near a singular branch).
  bool accurate(const Pose& target, ShoulderWorkspace& ws) const noexcept {
    detail::Vector6 e;
    double error = pose_error(forward_kinematics(chain_, ws.q, ws.kinematics), target, e);
    for (int step = 0; error > kAccept && error < kRefineFrom && step < kRefineSteps; ++step) {
      jacobian(chain_, ws.kinematics, ws.J);
      const Eigen::Matrix<double, 6, 6> JJt = ws.J * ws.J.transpose();
      ws.q += ws.J.transpose() * JJt.ldlt().solve(e);
      error = pose_error(forward_kinematics(chain_, ws.q, ws.kinematics), target, e);
    }
    return error <= kAccept;
  }

  const KinematicChain& chain_;
  ShoulderModel model_;
  ShoulderLimits limits_;
  std::vector<double> joint7_;
  /// M^-1 e7^-1 for each value of joint 7.
  std::vector<Pose> after_six_;
};

}  // namespace

ShoulderExtraction extract_shoulder_model(const KinematicChain& chain) {
  ShoulderExtraction out;
  const auto fail = [&](const std::string& reason) {
    out.fit = {false, reason};
    return out;
  };
  if (std::string reason = followers_reason(chain); !reason.empty()) {
    return fail(reason);
  }
  const std::string needs = "; the shoulder solver needs 7 revolute joints";
  if (chain.dof() != 7) {
    return fail(std::to_string(chain.dof()) + (chain.dof() == 1 ? " joint" : " joints") + needs);
  }
  for (std::size_t i = 0; i < 7; ++i) {
    if (chain.joints()[i].type == JointType::Prismatic) {
      return fail(joint_label(chain, i) + " is prismatic" + needs);
    }
  }
  KinematicsWorkspace ws(chain);
  ShoulderModel& m = out.model;
  m.T_base_tool_zero = forward_kinematics(chain, JointVector::Zero(7), ws);
  for (std::size_t i = 0; i < 7; ++i) {
    const Pose& T = ws.T_base_joint[i];
    m.point[i] = T.translation();
    m.direction[i] = (T.linear() * chain.joints()[i].axis).normalized();
  }
  const auto meet = [&](std::size_t i, std::size_t j, Vector3& at) -> std::string {
    const AxisLine a = axis_line(m, i);
    const AxisLine b = axis_line(m, j);
    const double angle = detail::line_angle(a.direction, b.direction);
    if (angle < 1e-6) {
      return "axes of " + joint_label(chain, i) + " and " + joint_label(chain, j) + " are parallel";
    }
    const double distance = detail::line_distance(a, b);
    if (distance > kMeetTolerance) {
      return "axes of " + joint_label(chain, i) + " and " + joint_label(chain, j) +
             " do not meet (distance " + format_number(distance) + " m)";
    }
    at = detail::closest_midpoint(a, b);
    return {};
  };
  if (std::string r = meet(0, 1, m.shoulder); !r.empty()) {
    return fail(r + "; the shoulder solver needs the axes of joints 1, 2 and 3 to meet");
  }
  if (std::string r = meet(1, 2, m.shoulder); !r.empty()) {
    return fail(r + "; the shoulder solver needs the axes of joints 1, 2 and 3 to meet");
  }
  if (const double d = detail::point_line_distance(m.shoulder, axis_line(m, 0));
      d > kMeetTolerance) {
    return fail("axes of joints 1, 2 and 3 do not meet in one point (axis of " +
                joint_label(chain, 0) + " is " + format_number(d) +
                " m from where the others meet)");
  }
  if (std::string r = meet(4, 5, m.wrist); !r.empty()) {
    return fail(r + "; the shoulder solver needs the axes of joints 5 and 6 to meet");
  }
  for (const Vector3* p : {&m.shoulder, &m.wrist}) {
    if (detail::point_line_distance(*p, axis_line(m, 3)) < 1e-6) {
      return fail("the axis of " + joint_label(chain, 3) + " passes through the " +
                  (p == &m.shoulder ? "shoulder" : "wrist") +
                  ": the elbow does not change the distance between them");
    }
  }
  out.fit.fits = true;
  return out;
}

AnalyticFit check_shoulder_fit(const KinematicChain& chain) {
  return extract_shoulder_model(chain).fit;
}

void shoulder_inverse(const ShoulderModel& m, const Pose& T_base_tool, double q7,
                      ShoulderSolutions& out, const ShoulderLimits* limits,
                      double domain_slack) noexcept {
  const Turn t7{q7, std::cos(q7), std::sin(q7)};
  solve_with(m, T_base_tool, q7, m.T_base_tool_zero.inverse() * screw(m, 6, t7, true), limits, out,
             domain_slack);
}

std::unique_ptr<IkSolver> make_shoulder_solver(const KinematicChain& chain, int joint7_samples) {
  const ShoulderExtraction e = extract_shoulder_model(chain);
  if (!e.fit.fits) {
    detail::throw_no_fit(chain, "shoulder", e.fit.reason);
  }
  if (joint7_samples < 1) {
    throw Error("shoulder IK: the number of joint-7 values must be >= 1, got " +
                std::to_string(joint7_samples));
  }
  return std::make_unique<ShoulderSolver>(chain, e.model, joint7_samples);
}

}  // namespace reuleaux
