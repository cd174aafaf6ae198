// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_numeric.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/reach.hpp"

#include "joint_sampling_detail.hpp"
#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace reuleaux {
namespace {

using detail::equivalent_in_range;
using detail::project_into_limits;
using detail::random_configuration;
using detail::SplitMix64;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Rotation vector (axis * angle, angle in [0, pi]) of R: the so(3) logarithm.
Vector3 log_so3(const Eigen::Matrix3d& R) noexcept {
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const Vector3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) {
    // angle = 2 atan2(s, w) ~ 2 s / w for small s.
    return (2.0 / q.w()) * v;
  }
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

std::string option_error(const char* name, double value, const char* requirement) {
  std::ostringstream out;
  out << "numeric IK option " << name << " must be " << requirement << ", got " << value;
  return out.str();
}

void validate(const NumericIkOptions& o) {
  auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw Error(option_error(name, v, "> 0"));
    }
  };
  auto non_negative = [](const char* name, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw Error(option_error(name, v, ">= 0"));
    }
  };
  auto at_least = [](const char* name, long long v, long long min) {
    if (v < min) {
      throw Error(option_error(name, static_cast<double>(v), min == 0 ? ">= 0" : ">= 1"));
    }
  };
  positive("position_tolerance_m", o.position_tolerance_m);
  positive("orientation_tolerance_rad", o.orientation_tolerance_rad);
  non_negative("rotation_weight_m", o.rotation_weight_m);
  positive("initial_damping", o.initial_damping);
  non_negative("stall_ratio", o.stall_ratio);
  positive("max_step", o.max_step);
  non_negative("distinct_tolerance", o.distinct_tolerance);
  non_negative("reach_margin", o.reach_margin);
  at_least("max_solutions", static_cast<long long>(o.max_solutions), 1);
  at_least("max_iterations_per_attempt", o.max_iterations_per_attempt, 1);
  at_least("max_attempts", o.max_attempts, 1);
  at_least("iteration_budget", o.iteration_budget, 1);
  at_least("reach_samples", o.reach_samples, 0);
}

/// The chain's kinematics in a form made for the solver's inner loop: rotations and
/// translations kept apart (no 4 x 4 products), rotations about a frame axis done on two
/// columns, identity rotations skipped. Same convention as forward_kinematics:
/// T = F_0 M_1(q_1) F_1 ... M_n(q_n) F_n.
class CompactChain {
 public:
  explicit CompactChain(const KinematicChain& chain) {
    for (const Pose& F : chain.fixed_transforms()) {
      Offset o;
      o.R = F.linear();
      o.t = F.translation();
      o.identity_rotation = o.R.isApprox(Eigen::Matrix3d::Identity(), 1e-15);
      if (o.identity_rotation) {
        o.R.setIdentity();
      }
      offsets_.push_back(o);
    }
    for (const ChainJoint& j : chain.joints()) {
      Motion m;
      m.prismatic = j.type == JointType::Prismatic;
      m.axis = j.axis.normalized();
      for (int k = 0; k < 3; ++k) {
        if (std::abs(std::abs(m.axis[k]) - 1.0) < 1e-15) {
          m.frame_axis = k;
          m.sign = m.axis[k] > 0.0 ? 1.0 : -1.0;
        }
      }
      motions_.push_back(m);
    }
  }

  [[nodiscard]] std::size_t dof() const noexcept { return motions_.size(); }

  /// Tool pose for q into (R, p); joint axes (base frame) into `axes` and joint origins into
  /// `origins` (3 x n each) for the Jacobian.
  void forward(const Eigen::Ref<const JointVector>& q, Eigen::Matrix3d& R, Vector3& p,
               Eigen::Ref<Eigen::Matrix3Xd> axes,
               Eigen::Ref<Eigen::Matrix3Xd> origins) const noexcept {
    R = offsets_[0].R;
    p = offsets_[0].t;
    for (std::size_t i = 0; i < motions_.size(); ++i) {
      const Motion& m = motions_[i];
      const double qi = q[static_cast<Eigen::Index>(i)];
      const auto col = static_cast<Eigen::Index>(i);
      if (m.prismatic) {
        p += R * (qi * m.axis);
      } else if (m.frame_axis >= 0) {
        // R * Rot(axis k, s * q): the other two columns turn in their plane.
        const int a = (m.frame_axis + 1) % 3;
        const int b = (m.frame_axis + 2) % 3;
        const double c = std::cos(qi);
        const double s = m.sign * std::sin(qi);
        const Vector3 ca = R.col(a);
        const Vector3 cb = R.col(b);
        R.col(a) = c * ca + s * cb;
        R.col(b) = c * cb - s * ca;
      } else {
        R = R * Eigen::AngleAxisd(qi, m.axis).toRotationMatrix();
      }
      axes.col(col) = R * m.axis;
      origins.col(col) = p;
      const Offset& o = offsets_[i + 1];
      p += R * o.t;
      if (!o.identity_rotation) {
        R = R * o.R;
      }
    }
  }

  /// Geometric Jacobian (linear rows, then angular) at the tool point p from forward()'s axes
  /// and origins.
  void jacobian(const Vector3& p, const Eigen::Ref<const Eigen::Matrix3Xd>& axes,
                const Eigen::Ref<const Eigen::Matrix3Xd>& origins,
                Eigen::Ref<Jacobian> J) const noexcept {
    for (std::size_t i = 0; i < motions_.size(); ++i) {
      const auto col = static_cast<Eigen::Index>(i);
      const Vector3 a = axes.col(col);
      if (motions_[i].prismatic) {
        J.block<3, 1>(0, col) = a;
        J.block<3, 1>(3, col).setZero();
      } else {
        J.block<3, 1>(0, col) = a.cross(p - origins.col(col));
        J.block<3, 1>(3, col) = a;
      }
    }
  }

 private:
  struct Offset {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Vector3 t = Vector3::Zero();
    bool identity_rotation = true;
  };
  struct Motion {
    bool prismatic = false;
    Vector3 axis = Vector3::UnitZ();
    int frame_axis = -1;  ///< 0, 1, 2 when the axis is +-x, +-y, +-z of its frame
    double sign = 1.0;
  };
  std::vector<Offset> offsets_;
  std::vector<Motion> motions_;
};

/// Sum of the constant offsets after the first joint's frame plus the prismatic travel: no tool
/// position is farther than this from the first joint's origin.
double structural_reach(const KinematicChain& chain) noexcept {
  double r = 0.0;
  const std::vector<Pose>& fixed = chain.fixed_transforms();
  for (std::size_t i = 1; i < fixed.size(); ++i) {
    r += fixed[i].translation().norm();
  }
  for (const ChainJoint& j : chain.joints()) {
    if (j.type == JointType::Prismatic) {
      r += std::max(std::abs(j.lower), std::abs(j.upper));
    }
  }
  return r;
}

struct NumericWorkspace final : IkWorkspace {
  explicit NumericWorkspace(std::size_t dof)
      : J(6, static_cast<Eigen::Index>(dof)),
        axes(3, static_cast<Eigen::Index>(dof)),
        origins(3, static_cast<Eigen::Index>(dof)),
        J_free(6, static_cast<Eigen::Index>(dof)),
        A(static_cast<Eigen::Index>(dof), static_cast<Eigen::Index>(dof)),
        llt(static_cast<Eigen::Index>(dof)),
        q(static_cast<Eigen::Index>(dof)),
        q_trial(static_cast<Eigen::Index>(dof)),
        dq(static_cast<Eigen::Index>(dof)) {}

  Jacobian J;  ///< weighted: angular rows scaled by the rotation weight
  Eigen::Matrix3Xd axes;
  Eigen::Matrix3Xd origins;
  Jacobian J_free;  ///< J with the columns of joints held at a limit zeroed
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Vector3 p = Vector3::Zero();
  Eigen::MatrixXd A;
  Eigen::LLT<Eigen::MatrixXd> llt;
  JointVector q;
  JointVector q_trial;
  JointVector dq;
};

/// Whether q matches a solution already in `result` up to `tol` (max-norm), revolute joints
/// compared modulo 2 pi: append_solution adds all 2 pi equivalents at once, so a match modulo
/// 2 pi means q's equivalents are all there.
bool known_solution(const KinematicChain& chain, const JointVector& q, const IkResult& result,
                    double tol) noexcept {
  for (std::size_t k = 0; k < result.count; ++k) {
    const auto s = result.solution(k);
    bool same = true;
    for (Eigen::Index i = 0; i < q.size() && same; ++i) {
      double d = q[i] - s[i];
      if (chain.joints()[static_cast<std::size_t>(i)].type != JointType::Prismatic) {
        d = std::remainder(d, kTwoPi);
      }
      same = std::abs(d) <= tol;
    }
    if (same) {
      return true;
    }
  }
  return false;
}

class NumericSolver final : public IkSolver {
 public:
  NumericSolver(const KinematicChain& chain, const NumericIkOptions& options)
      : chain_(chain), compact_(chain), options_(options) {
    centre_ = chain_.fixed_transforms().front().translation();
    reach_ = numeric_reach_bound(chain_, options_);
    weight_ = options_.rotation_weight_m > 0.0 ? options_.rotation_weight_m
                                               : std::max(0.1, 0.25 * reach_);
    mid_ = (chain_.lower_limits() + chain_.upper_limits()) / 2.0;
  }

  [[nodiscard]] std::string_view name() const noexcept override { return "numeric"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return chain_.dof(); }
  [[nodiscard]] bool exhaustive() const noexcept override { return false; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override {
    return std::make_unique<NumericWorkspace>(chain_.dof());
  }

  void solve(const Pose& T_base_tool, IkWorkspace& workspace, IkResult& result) const override {
    auto& ws = dynamic_cast<NumericWorkspace&>(workspace);
    result.reset(chain_.dof());
    if ((T_base_tool.translation() - centre_).norm() > reach_) {
      result.status = IkStatus::OutOfReach;
      return;
    }
    SplitMix64 rng{options_.seed};
    int budget = options_.iteration_budget;
    std::size_t accepted = 0;
    for (int attempt = 0; attempt < options_.max_attempts && budget > 0; ++attempt) {
      if (attempt == 0) {
        ws.q = mid_;
      } else {
        random_configuration(chain_, rng, ws.q);
      }
      if (descend(T_base_tool, ws, budget) &&
          !known_solution(chain_, ws.q, result, options_.distinct_tolerance)) {
        const std::size_t first = result.count;
        append_solution(chain_, ws.q, result);
        if (!result.accept) {
          if (result.count >= options_.max_solutions) {
            result.count = options_.max_solutions;
            break;
          }
          continue;
        }
        // (The appended equivalents are one configuration: accepted or rejected together.)
        if (result.count > first && result.accept(result.solution(first))) {
          accepted += result.count - first;
          if (accepted >= options_.max_solutions) {
            break;
          }
        }
      }
    }
    result.status = result.count > 0 ? IkStatus::Solved : IkStatus::NotConverged;
  }

 private:
  struct Residual {
    Eigen::Matrix<double, 6, 1> e;  ///< position error (m), weighted rotation error (m)
    double cost = 0.0;              ///< squared norm of e
    bool converged = false;
  };

  /// FK at q into ws (R, p, axes, origins) and the residual to the target.
  [[nodiscard]] Residual evaluate(const Pose& T_target, const JointVector& q,
                                  NumericWorkspace& ws) const noexcept {
    compact_.forward(q, ws.R, ws.p, ws.axes, ws.origins);
    Residual r;
    r.e.head<3>() = T_target.translation() - ws.p;
    const Vector3 w = log_so3(T_target.linear() * ws.R.transpose());
    r.e.tail<3>() = weight_ * w;
    r.cost = r.e.squaredNorm();
    r.converged = r.e.head<3>().norm() <= options_.position_tolerance_m &&
                  w.norm() <= options_.orientation_tolerance_rad;
    return r;
  }

  void weighted_jacobian(NumericWorkspace& ws) const noexcept {
    compact_.jacobian(ws.p, ws.axes, ws.origins, ws.J);
    ws.J.bottomRows<3>() *= weight_;
  }

  /// Levenberg-Marquardt from ws.q: solve (J^T W J + lambda I) dq = J^T W e, accept the step
  /// when it lowers the cost (then relax lambda), else stiffen lambda and retry. Returns true
  /// with ws.q a solution; gives up (false) when the budget or the attempt's iterations run
  /// out, when progress stalls, or when lambda grows so large that steps vanish.
  bool descend(const Pose& T_target, NumericWorkspace& ws, int& budget) const noexcept {
    Residual current = evaluate(T_target, ws.q, ws);
    if (current.converged) {
      return true;
    }
    weighted_jacobian(ws);
    double lambda = -1.0;
    int slow_steps = 0;
    for (int it = 0; it < options_.max_iterations_per_attempt && budget > 0; ++it) {
      ws.A.noalias() = ws.J.transpose().lazyProduct(ws.J);
      const double scale = std::max(1e-12, ws.A.diagonal().maxCoeff());
      if (lambda < 0.0) {
        lambda = options_.initial_damping * scale;
      }
      ws.A.diagonal().array() += lambda;
      ws.dq.noalias() = ws.J.transpose().lazyProduct(current.e);
      ws.llt.compute(ws.A);
      ws.llt.solveInPlace(ws.dq);
      hold_joints_at_limits(current, lambda, ws);
      const double longest = ws.dq.cwiseAbs().maxCoeff();
      if (!std::isfinite(longest)) {
        return false;
      }
      if (longest > options_.max_step) {
        ws.dq *= options_.max_step / longest;
      }
      ws.q_trial = ws.q + ws.dq;
      project_into_limits(chain_, ws.q_trial);
      --budget;
      const Residual trial = evaluate(T_target, ws.q_trial, ws);
      if (trial.cost < current.cost) {
        slow_steps = trial.cost > (1.0 - options_.stall_ratio) * current.cost ? slow_steps + 1 : 0;
        std::swap(ws.q, ws.q_trial);
        current = trial;
        if (current.converged) {
          return true;
        }
        if (slow_steps >= 10) {
          return false;
        }
        weighted_jacobian(ws);
        lambda = std::max(lambda * 0.2, 1e-12 * scale);
      } else {
        // ws holds the trial's kinematics now, but J and the residual are still current's.
        lambda *= 8.0;
        if (lambda > 1e6 * scale) {
          return false;
        }
      }
    }
    return false;
  }

  /// Whether the step dq_i would push joint i, which sits at a limit, further out (so the
  /// projection would cut the step back to where it is). Revolute joints whose 2 pi equivalent
  /// of the target value lies within the limits are not held.
  [[nodiscard]] bool pushes_out(Eigen::Index i, double q, double dq) const noexcept {
    const double lo = chain_.lower_limits()[i];
    const double hi = chain_.upper_limits()[i];
    constexpr double kAt = 1e-9;
    const bool out = (q <= lo + kAt && dq < 0.0) || (q >= hi - kAt && dq > 0.0);
    if (!out) {
      return false;
    }
    const JointType type = chain_.joints()[static_cast<std::size_t>(i)].type;
    if (type == JointType::Continuous) {
      return false;
    }
    if (type == JointType::Revolute) {
      const double v = equivalent_in_range(q + dq, lo, hi);
      return v < lo || v > hi;
    }
    return true;
  }

  /// Active-set step: joints at a limit that the step pushes outward are held there and the
  /// damped system is solved again for the others (repeated while that holds more joints). A
  /// plain projection would clip such a joint and keep the others' share of a step planned
  /// with its motion, which stalls the descent when the solution has joints at their limits.
  void hold_joints_at_limits(const Residual& current, double lambda,
                             NumericWorkspace& ws) const noexcept {
    const Eigen::Index n = ws.q.size();
    bool held_any = false;
    for (int round = 0; round < 3; ++round) {
      bool more = false;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (ws.dq[i] != 0.0 && pushes_out(i, ws.q[i], ws.dq[i])) {
          if (!held_any) {
            ws.J_free = ws.J;
            held_any = true;
          }
          ws.J_free.col(i).setZero();
          more = true;
        }
      }
      if (!more) {
        return;
      }
      ws.A.noalias() = ws.J_free.transpose().lazyProduct(ws.J_free);
      ws.A.diagonal().array() += lambda;
      ws.dq.noalias() = ws.J_free.transpose().lazyProduct(current.e);
      ws.llt.compute(ws.A);
      ws.llt.solveInPlace(ws.dq);
    }
  }

  KinematicChain chain_;
  CompactChain compact_;
  NumericIkOptions options_;
  Vector3 centre_ = Vector3::Zero();
  double reach_ = 0.0;
  double weight_ = 1.0;
  JointVector mid_;
};

}  // namespace

double numeric_reach_bound(const KinematicChain& chain, const NumericIkOptions& options) {
  validate(options);
  const double structural = structural_reach(chain);
  if (options.reach_samples == 0) {
    return structural;
  }
  const Vector3 centre = chain.fixed_transforms().front().translation();
  const double sampled =
      sampled_reach(chain, centre, ReachOptions{.samples = options.reach_samples});
  return std::min(structural, sampled * (1.0 + options.reach_margin) + 1e-3);
}

std::unique_ptr<IkSolver> make_numeric_solver(const KinematicChain& chain,
                                              const NumericIkOptions& options) {
  validate(options);
  // The solver models the moving joints only: a chain ending in followers (mimic fingers) would
  // have its fingers ignored.
  if (std::string reason = followers_reason(chain); !reason.empty()) {
    throw Error(reason);
  }
  return std::make_unique<NumericSolver>(chain, options);
}

}  // namespace reuleaux
