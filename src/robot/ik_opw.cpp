// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_opw.hpp"

#include "ik_analytic_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace reuleaux {

namespace {

using detail::AxisLine;
using detail::kAxisTolerance;
using detail::kLengthTolerance;
using detail::model_angles;
using detail::sign_of;
using detail::store_solution;

constexpr double kPi = std::numbers::pi;
// Below this |sin t5| the wrist is singular (axes 4 and 6 coincide).
constexpr double kWristSingular = 1e-12;

/// A unit complex number: the cosine and sine of an angle.
struct Unit {
  double c = 1.0;
  double s = 0.0;
};

/// e^{i atan2(y, x)} from y and x; from the angle itself when (x, y) is too short to normalise.
Unit unit_of(double y, double x, double angle) noexcept {
  const double r = std::sqrt(x * x + y * y);
  if (r < 1e-150) {
    return {std::cos(angle), std::sin(angle)};
  }
  return {x / r, y / r};
}

Unit times(const Unit& a, const Unit& b) noexcept {
  return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s};
}

Unit conj_if(const Unit& a, bool conjugate) noexcept { return {a.c, conjugate ? -a.s : a.s}; }

class OpwSolver final : public detail::AnalyticIkSolver {
 public:
  OpwSolver(const KinematicChain& chain, const OpwModel& model)
      : AnalyticIkSolver(chain, model.T_base_model, model.T_flange_tool, model.fit_error),
        parameters_(model.parameters) {}

  [[nodiscard]] std::string_view name() const noexcept override { return "opw"; }

 protected:
  void raw_inverse(const Pose& T_model_flange, AnalyticSolutions& out,
                   double domain_slack) const noexcept override {
    opw_inverse(parameters_, T_model_flange, out, domain_slack);
  }
  [[nodiscard]] Pose model_forward(const std::array<double, 6>& q) const noexcept override {
    return opw_forward(parameters_, q);
  }

 private:
  OpwParameters parameters_;
};

}  // namespace

Pose opw_forward(const OpwParameters& p, const std::array<double, 6>& q) noexcept {
  const std::array<double, 6> t = model_angles(p, q);
  using Eigen::AngleAxisd;
  using Eigen::Translation3d;
  const Vector3 ey = Vector3::UnitY();
  const Vector3 ez = Vector3::UnitZ();
  Pose T = Pose::Identity();
  T = T * AngleAxisd(t[0], ez) * Translation3d(p.a1, p.b, p.c1) * AngleAxisd(t[1], ey) *
      Translation3d(0, 0, p.c2) * AngleAxisd(t[2], ey) * Translation3d(p.a2, 0, p.c3) *
      AngleAxisd(t[3], ez) * AngleAxisd(t[4], ey) * AngleAxisd(t[5], ez) *
      Translation3d(0, 0, p.c4);
  return T;
}

void opw_inverse(const OpwParameters& p, const Pose& T_model_flange, AnalyticSolutions& out,
                 double domain_slack) noexcept {
  out.count = 0;
  out.reachable = false;
  const Eigen::Matrix3d& R = T_model_flange.linear();
  const Vector3 c = T_model_flange.translation() - p.c4 * R.col(2);  // wrist centre

  // Joint 1: in the frame turned by t1 the wrist centre is at (X, b) with X = +-sqrt(rho^2 -
  // b^2) (the arm in front of or behind axis 1).
  double h2 = c.x() * c.x() + c.y() * c.y() - p.b * p.b;
  bool shoulder_degenerate = false;
  if (h2 < 0.0) {
    if (h2 < -domain_slack) {
      return;  // the wrist centre is closer to axis 1 than the lateral offset b
    }
    h2 = 0.0;
    shoulder_degenerate = true;
  }
  const double h = std::sqrt(h2);
  shoulder_degenerate = shoulder_degenerate || h < kNearSingular;
  const double psi = std::atan2(c.y(), c.x());
  const double k2 = p.a2 * p.a2 + p.c3 * p.c3;
  const double k = std::sqrt(k2);
  const double psi3 = std::atan2(p.a2, p.c3);
  // The rotations below are composed from the cosines and sines of the atan2 arguments (unit
  // complex numbers) rather than by cos/sin of the angles: e^{i t} of t = a - b is
  // e^{i a} conj(e^{i b}).
  const Unit e_psi3 = unit_of(p.a2, p.c3, psi3);

  for (const double X : {h, -h}) {
    const double t1 = psi - std::atan2(p.b, X);
    const double c1 = std::cos(t1);
    const double s1 = std::sin(t1);
    // Joints 2, 3: the planar two-link problem from axis 2 to the wrist centre, angles measured
    // from the turned z axis towards x: (px, pz) = c2 (sin t2, cos t2) + k (sin u, cos u), with
    // u = t2 + t3 + psi3.
    const double px = X - p.a1;
    const double pz = c.z() - p.c1;
    const double d_raw = (px * px + pz * pz - p.c2 * p.c2 - k2) / (2.0 * p.c2 * k);
    if (std::abs(d_raw) > 1.0 + domain_slack) {
      continue;
    }
    out.reachable = true;
    const double d = std::clamp(d_raw, -1.0, 1.0);
    const bool elbow_clamped = d != d_raw;
    const double s_abs = std::sqrt(std::max(0.0, 1.0 - d * d));
    // The two elbow branches differ in the sign of sin(beta); atan2 is odd in its first
    // argument, so the second branch's angles are the first's negated.
    const double alpha = std::atan2(px, pz);
    const double beta = std::atan2(s_abs, d);
    const double gamma = std::atan2(k * s_abs, p.c2 + k * d);
    const Unit e_alpha = unit_of(px, pz, alpha);
    const Unit e_beta{d, s_abs};
    const Unit e_gamma = unit_of(k * s_abs, p.c2 + k * d, gamma);
    for (int branch3 = 0; branch3 < 2; ++branch3) {
      const double sign = branch3 == 0 ? 1.0 : -1.0;
      const double t2 = alpha - sign * gamma;
      const double t3 = sign * beta - psi3;
      // e^{i (t2 + t3)} = e^{i alpha} e^{-i sign gamma} e^{i sign beta} e^{-i psi3}.
      const Unit e23 =
          times(times(times(e_alpha, conj_if(e_gamma, sign > 0.0)), conj_if(e_beta, sign < 0.0)),
                conj_if(e_psi3, true));
      const double c23 = e23.c;
      const double s23 = e23.s;
      // Wrist: m = R_c^T R = Rz(t4) Ry(t5) Rz(t6) with R_c = Rz(t1) Ry(t2 + t3), whose columns
      // are (c1 c23, s1 c23, -s23), (-s1, c1, 0), (c1 s23, s1 s23, c23).
      const Vector3 rc0(c1 * c23, s1 * c23, -s23);
      const Vector3 rc1(-s1, c1, 0.0);
      const Vector3 rc2(c1 * s23, s1 * s23, c23);
      const double m02 = rc0.dot(R.col(2));
      const double m12 = rc1.dot(R.col(2));
      const double m22 = rc2.dot(R.col(2));
      const double s5_abs = std::sqrt(m02 * m02 + m12 * m12);
      const bool wrist_singular = s5_abs < kWristSingular;
      // At the singularity only t4 + t6 (or t4 - t6) matters: keep q4 = 0.
      const double t4 = wrist_singular ? -p.offsets[3] : std::atan2(m12, m02);
      const double t5 = std::atan2(s5_abs, m22);
      double t6 = 0.0;
      if (s5_abs >= kNearSingular) {
        // Row 3 of Rz(t4) Ry(t5) Rz(t6) is (-s5 c6, s5 s6, c5).
        t6 = std::atan2(rc2.dot(R.col(1)), -rc2.dot(R.col(0)));
      } else {
        // Near the singularity t6 from the residual Ry(-t5) Rz(-t4) m = Rz(t6), consistent
        // with t4 and t5.
        Eigen::Matrix3d Rc;
        Rc.col(0) = rc0;
        Rc.col(1) = rc1;
        Rc.col(2) = rc2;
        const Eigen::Matrix3d m = Rc.transpose() * R;
        const double c4 = wrist_singular ? std::cos(t4) : m02 / s5_abs;
        const double s4 = wrist_singular ? std::sin(t4) : m12 / s5_abs;
        const double r5 = std::hypot(s5_abs, m22);
        const Eigen::Matrix3d N =
            detail::rot_y(m22 / r5, -s5_abs / r5) * detail::rot_z(c4, -s4) * m;
        t6 = std::atan2(N(1, 0) - N(0, 1), N(0, 0) + N(1, 1));
      }
      const bool degenerate =
          shoulder_degenerate || elbow_clamped || s_abs < kNearSingular || s5_abs < kNearSingular;
      store_solution(p, {t1, t2, t3, t4, t5, t6}, degenerate, out);
      if (!wrist_singular) {
        // Rz(t4 + pi) Ry(-t5) Rz(t6 + pi) is the same rotation.
        store_solution(p, {t1, t2, t3, t4 + kPi, -t5, t6 + kPi}, degenerate, out);
      }
    }
  }
}

OpwExtraction extract_opw_model(const KinematicChain& chain) {
  OpwExtraction out;
  const auto fail = [&out](std::string reason) {
    out.fit = {false, std::move(reason)};
    return out;
  };
  if (std::string r = detail::six_revolute_reason(chain, "OPW"); !r.empty()) {
    return fail(r);
  }
  const detail::ZeroGeometry g = detail::zero_geometry(chain);
  const AxisLine& l1 = g.axes[0];
  const AxisLine& l2 = g.axes[1];
  const AxisLine& l3 = g.axes[2];
  const AxisLine& l4 = g.axes[3];
  const AxisLine& l5 = g.axes[4];
  const AxisLine& l6 = g.axes[5];

  // The spherical wrist first: axes 4, 5, 6 through one point, 5 normal to 4 and 6.
  for (const auto& [i, j] : {std::pair<std::size_t, std::size_t>{3, 4}, {4, 5}}) {
    if (std::string r = detail::perpendicular_reason(chain, g, i, j); !r.empty()) {
      return fail(r + "; the OPW solver needs a spherical wrist with axis 5 normal to 4 and 6");
    }
  }
  const Vector3 c45 = detail::closest_midpoint(l4, l5);
  const Vector3 c56 = detail::closest_midpoint(l5, l6);
  const double wrist_offset =
      std::max({detail::line_distance(l4, l5), detail::line_distance(l5, l6), (c45 - c56).norm()});
  if (wrist_offset > kLengthTolerance) {
    return fail("wrist axes do not intersect: offset " + detail::format_number(wrist_offset) +
                " m, so not a spherical wrist (OPW)");
  }
  // The ortho-parallel basis: axis 2 normal to axis 1, axis 3 parallel to 2, axis 4 normal to 3.
  if (std::string r = detail::perpendicular_reason(chain, g, 0, 1); !r.empty()) {
    return fail(r + "; the OPW solver needs axis 2 normal to axis 1");
  }
  if (std::string r = detail::parallel_reason(chain, g, 1, 2); !r.empty()) {
    return fail(r + "; the OPW solver needs axes 2 and 3 parallel");
  }
  if (std::string r = detail::perpendicular_reason(chain, g, 2, 3); !r.empty()) {
    return fail(r + "; the OPW solver needs axis 4 normal to axes 2 and 3");
  }
  if (detail::line_distance(l2, l3) <= kLengthTolerance) {
    return fail("axes of joints '" + chain.joint_names()[1] + "' and '" + chain.joint_names()[2] +
                "' coincide");
  }
  const Vector3 wrist = 0.5 * (c45 + c56);
  OpwParameters& p = out.model.parameters;

  // Model frame: z along axis 1 (towards the shoulder), origin the foot of the base origin on
  // axis 1, y along axis 2 with x = y x z pointing from axis 1 towards axis 2.
  Vector3 z = l1.direction;
  const Vector3 origin = l1.point - z * z.dot(l1.point);
  if ((l2.point - origin).dot(z) < -kLengthTolerance) {
    z = -z;
  }
  p.c1 = (l2.point - origin).dot(z);
  Vector3 y = (l2.direction - z * z.dot(l2.direction)).normalized();
  Vector3 x = y.cross(z);
  const double a1 = (l2.point - origin).dot(x);
  if (a1 < -kLengthTolerance || (a1 <= kLengthTolerance && (wrist - origin).dot(x) < 0.0)) {
    y = -y;
    x = -x;
  }
  p.a1 = (l2.point - origin).dot(x);
  p.b = (wrist - origin).dot(y);

  // Upper arm: Ry(t2) (0, 0, c2) = c2 (sin t2, 0, cos t2).
  const Vector3 upper = l3.point - l2.point;
  p.c2 = std::hypot(upper.dot(x), upper.dot(z));
  const double t2_0 = std::atan2(upper.dot(x), upper.dot(z));
  // Forearm: axis 4 is Ry(t2 + t3) z, oriented so that c3 >= 0; a2 the elbow offset.
  const Vector3 fore = wrist - l3.point;
  Vector3 u4 = l4.direction;
  if (fore.dot(u4) < 0.0) {
    u4 = -u4;
  }
  const double t23_0 = detail::angle_in_xz(u4, x, z);
  const Vector3 fz = std::sin(t23_0) * x + std::cos(t23_0) * z;
  const Vector3 fx = std::cos(t23_0) * x - std::sin(t23_0) * z;
  p.c3 = fore.dot(fz);
  p.a2 = fore.dot(fx);

  // Wrist frame (fx, y, fz) at t4 = 0; axis 5 is Rz(t4) y in it, axis 6 is Rz(t4) Ry(t5) z.
  const Vector3 w5 = l5.direction;
  const int s5 = std::abs(w5.dot(y)) > kAxisTolerance ? sign_of(w5.dot(y)) : sign_of(-w5.dot(fx));
  const Vector3 u5 = s5 * w5;
  const double t4_0 = std::atan2(-u5.dot(fx), u5.dot(y));
  const Vector3 ax = std::cos(t4_0) * fx + std::sin(t4_0) * y;  // the turned x axis
  const Vector3 flange = g.T_base_tip.translation();
  const Vector3 w6 = l6.direction;
  int s6 = sign_of((flange - wrist).dot(w6));
  if (std::abs((flange - wrist).dot(w6)) <= kLengthTolerance) {
    s6 = std::abs(w6.dot(fz)) > kAxisTolerance ? sign_of(w6.dot(fz)) : sign_of(w6.dot(ax));
  }
  const Vector3 u6 = s6 * w6;
  const double t5_0 = std::atan2(u6.dot(ax), u6.dot(fz));
  p.c4 = (flange - wrist).dot(u6);

  p.offsets = {0.0, -t2_0, -(t23_0 - t2_0), -t4_0, -t5_0, 0.0};
  p.sign_corrections = {sign_of(l1.direction.dot(z)),
                        sign_of(l2.direction.dot(y)),
                        sign_of(l3.direction.dot(y)),
                        sign_of(l4.direction.dot(u4)),
                        s5,
                        s6};

  const detail::ModelFit fit = detail::fit_model(
      chain, g, x, y, z, origin, [&p](const std::array<double, 6>& q) { return opw_forward(p, q); },
      "OPW");
  out.model.T_base_model = fit.T_base_model;
  out.model.T_flange_tool = fit.T_flange_tool;
  out.model.fit_error = fit.fit_error;
  if (!fit.reason.empty()) {
    return fail(fit.reason);
  }
  out.fit = {true, {}};
  return out;
}

AnalyticFit check_opw_fit(const KinematicChain& chain) { return extract_opw_model(chain).fit; }

std::unique_ptr<IkSolver> make_opw_solver(const KinematicChain& chain) {
  const OpwExtraction e = extract_opw_model(chain);
  if (!e.fit.fits) {
    detail::throw_no_fit(chain, "OPW", e.fit.reason);
  }
  return std::make_unique<OpwSolver>(chain, e.model);
}

}  // namespace reuleaux
