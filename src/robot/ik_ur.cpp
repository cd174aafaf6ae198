// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik_ur.hpp"

#include "ik_analytic_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace reuleaux {

namespace {

using detail::AxisLine;
using detail::kLengthTolerance;
using detail::model_angles;
using detail::rot_x;
using detail::rot_y;
using detail::rot_z;
using detail::sign_of;
using detail::store_solution;

constexpr double kPi = std::numbers::pi;
// Below this |sin t5| the wrist is singular (axes 4 and 6 parallel).
constexpr double kWristSingular = 1e-12;

// At the wrist singularity (axes 4 and 6 parallel) the arm has a one-parameter self-motion:
// t2 + t3 + t4 (the direction of axis 5 in the arm plane) is free, and with it the point W1 on
// a circle of radius d5 about W2. Picks the direction that brings the shoulder-to-W1 distance
// closest to the middle of the elbow's reachable annulus [|a2 - a3|, a2 + a3], so that a
// solution exists whenever one exists for some split.
double singular_wrist_angle(const UrParameters& p, const Vector3& v_a) noexcept {
  const double vx = v_a.x();
  const double vz = v_a.z();
  const double v = std::hypot(vx, vz);
  if (std::abs(p.d5) < 1e-12 || v < 1e-12) {
    return -p.offsets[3];
  }
  const double wanted =
      std::clamp(std::max(p.a2, p.a3), std::abs(v - std::abs(p.d5)), v + std::abs(p.d5));
  // |V - d5 u|^2 = v^2 + d5^2 - 2 d5 v cos(t - alpha), u = (sin t, cos t).
  const double c =
      std::clamp((v * v + p.d5 * p.d5 - wanted * wanted) / (2.0 * p.d5 * v), -1.0, 1.0);
  return std::atan2(vx, vz) + std::acos(c);
}

class UrSolver final : public detail::AnalyticIkSolver {
 public:
  UrSolver(const KinematicChain& chain, const UrModel& model)
      : AnalyticIkSolver(chain, model.T_base_model, model.T_flange_tool, model.fit_error),
        parameters_(model.parameters) {}

  [[nodiscard]] std::string_view name() const noexcept override { return "ur"; }

 protected:
  void raw_inverse(const Pose& T_model_flange, AnalyticSolutions& out,
                   double domain_slack) const noexcept override {
    ur_inverse(parameters_, T_model_flange, out, domain_slack);
  }
  [[nodiscard]] Pose model_forward(const std::array<double, 6>& q) const noexcept override {
    return ur_forward(parameters_, q);
  }

 private:
  UrParameters parameters_;
};

}  // namespace

Pose ur_forward(const UrParameters& p, const std::array<double, 6>& q) noexcept {
  const std::array<double, 6> t = model_angles(p, q);
  using Eigen::AngleAxisd;
  using Eigen::Translation3d;
  const Vector3 ex = Vector3::UnitX();
  const Vector3 ey = Vector3::UnitY();
  const Vector3 ez = Vector3::UnitZ();
  Pose T = Pose::Identity();
  T = T * AngleAxisd(t[0], ez) * Translation3d(0, 0, p.d1) * AngleAxisd(p.tilt1, ex) *
      AngleAxisd(t[1], ey) * Translation3d(p.a2, 0, 0) * AngleAxisd(t[2], ey) *
      Translation3d(p.a3, 0, 0) * AngleAxisd(t[3], ey) * Translation3d(0, p.d4, 0) *
      AngleAxisd(p.tilt4, ex) * AngleAxisd(t[4], ez) * Translation3d(0, 0, p.d5) *
      AngleAxisd(p.tilt5, ex) * AngleAxisd(t[5], ey) * Translation3d(0, p.d6, 0);
  return T;
}

void ur_inverse(const UrParameters& p, const Pose& T_model_flange, AnalyticSolutions& out,
                double domain_slack) noexcept {
  out.count = 0;
  out.reachable = false;
  // Sines and cosines of the tilts (exactly 0 and 1 on an ideal UR geometry).
  const double c_e1 = std::cos(p.tilt1);
  const double s_e1 = std::sin(p.tilt1);
  const double c_e4 = std::cos(p.tilt4);
  const double s_e4 = std::sin(p.tilt4);
  const double c_e5 = std::cos(p.tilt5);
  const double s_e5 = std::sin(p.tilt5);
  const bool tilted = p.tilt1 != 0.0 || p.tilt4 != 0.0 || p.tilt5 != 0.0;

  const Eigen::Matrix3d& R = T_model_flange.linear();
  // Axis 6 is the flange's y axis; W2 is where it meets axis 5. v: W2 from the shoulder.
  const Vector3 n = R.col(1);
  const Vector3 w2 = T_model_flange.translation() - p.d6 * n;
  const Vector3 v(w2.x(), w2.y(), w2.z() - p.d1);

  // Joint 1: the parallel axes point along y1 = Rz(t1) (0, c_e1, s_e1), and W1 = W2 - d5 u5 lies
  // at y1 . (W1 - shoulder) = d4 with y1 . u5 = -s_e4. So c_e1 rho sin(psi - t1) = k c_e1.
  const double k = (p.d4 - p.d5 * s_e4 - s_e1 * v.z()) / c_e1;
  const double rho = std::hypot(v.x(), v.y());
  const double psi = std::atan2(v.y(), v.x());
  double sigma = 0.0;
  bool shoulder_degenerate = false;
  if (rho <= std::abs(k)) {
    if (std::abs(k) - rho > domain_slack) {
      return;  // the wrist is inside the cylinder of radius |k| about axis 1
    }
    sigma = rho > 0.0 ? std::copysign(1.0, k) : 0.0;
    shoulder_degenerate = true;
  } else {
    sigma = k / rho;
  }
  const double as = std::asin(sigma);
  shoulder_degenerate = shoulder_degenerate || std::sqrt(1.0 - sigma * sigma) < kNearSingular;
  const std::array<double, 2> t1s{psi - as, psi - kPi + as};

  for (const double t1 : t1s) {
    const double c1 = std::cos(t1);
    const double s1 = std::sin(t1);
    // M = Rx(-e1) Rz(-t1) R = Ry(t2 + t3 + t4) Rx(e4) Rz(t5) Rx(e5) Ry(t6). Its y row is
    // (Ry(-t6) g)^T with g = Rx(-e5) h, h = (s5 c_e4, c5 c_e4, -s_e4).
    Eigen::Matrix3d M;
    M.row(0) = c1 * R.row(0) + s1 * R.row(1);
    const Eigen::RowVector3d r1 = -s1 * R.row(0) + c1 * R.row(1);
    M.row(1) = c_e1 * r1 + s_e1 * R.row(2);
    M.row(2) = -s_e1 * r1 + c_e1 * R.row(2);
    Vector3 v_a(c1 * v.x() + s1 * v.y(), -s1 * v.x() + c1 * v.y(), v.z());
    v_a = Vector3(v_a.x(), c_e1 * v_a.y() + s_e1 * v_a.z(), -s_e1 * v_a.y() + c_e1 * v_a.z());

    // Joint 5 from the y row. hy = c5 c_e4 follows from M(1, 1) = g_y; |h_x| = |s5| c_e4 from the
    // other two entries, (rho5 - |g_z|)(rho5 + |g_z|), which keeps the digits near the wrist
    // singularity that sqrt(1 - hy^2) would lose.
    const double hy = (M(1, 1) + s_e5 * s_e4) / c_e5;
    const double gz = -s_e5 * hy - c_e5 * s_e4;
    const double rho5 = std::hypot(M(1, 0), M(1, 2));
    const double hx_abs = std::sqrt(std::max(0.0, (rho5 - std::abs(gz)) * (rho5 + std::abs(gz))));
    const bool wrist_singular = hx_abs < kWristSingular;

    const double t5_abs = std::atan2(hx_abs, hy);
    for (int branch5 = 0; branch5 < (wrist_singular ? 1 : 2); ++branch5) {
      const double hx = branch5 == 0 ? hx_abs : -hx_abs;
      const double t5 = branch5 == 0 ? t5_abs : -t5_abs;
      double t6 = 0.0;
      double t234 = 0.0;
      if (!wrist_singular) {
        // Joint 6: (M10, M12) is (g_x, g_z) turned by t6. The rest is a rotation about y by
        // t2 + t3 + t4, taken from the residual so that it stays consistent with t6.
        const double r6 = rho5 * rho5;
        const double c6 = (M(1, 0) * hx + M(1, 2) * gz) / r6;
        const double s6 = (M(1, 2) * hx - M(1, 0) * gz) / r6;
        t6 = std::atan2(s6, c6);
        const double r5 = std::hypot(hx, hy);
        Eigen::Matrix3d P = M * rot_y(c6, -s6);
        if (tilted) {
          P = P * rot_x(c_e5, -s_e5) * rot_z(hy / r5, -hx / r5) * rot_x(c_e4, -s_e4);
        } else {
          P = P * rot_z(hy / r5, -hx / r5);
        }
        t234 = std::atan2(P(0, 2) - P(2, 0), P(0, 0) + P(2, 2));
      } else {
        t234 = singular_wrist_angle(p, v_a);
        // Rx(-e5) Rz(-t5) Rx(-e4) Ry(-t234) M = Ry(t6).
        const Eigen::Matrix3d P =
            rot_x(c_e5, -s_e5) * rot_z(-t5) * rot_x(c_e4, -s_e4) * rot_y(-t234) * M;
        t6 = std::atan2(P(0, 2) - P(2, 0), P(0, 0) + P(2, 2));
      }
      // W1 (axis 4 meets axis 5) in the arm plane, and the planar two-link problem for joints
      // 2 and 3: u5 = Ry(t234) (0, -s_e4, c_e4) in that frame.
      const double x = v_a.x() - p.d5 * c_e4 * std::sin(t234);
      const double z = p.d5 * c_e4 * std::cos(t234) - v_a.z();
      const double d_raw = (x * x + z * z - p.a2 * p.a2 - p.a3 * p.a3) / (2.0 * p.a2 * p.a3);
      if (std::abs(d_raw) > 1.0 + domain_slack) {
        continue;
      }
      out.reachable = true;
      const double d = std::clamp(d_raw, -1.0, 1.0);
      const bool elbow_clamped = d != d_raw;
      const double s3_abs = std::sqrt(std::max(0.0, 1.0 - d * d));
      const bool degenerate = shoulder_degenerate || elbow_clamped ||
                              hx_abs < kNearSingular * c_e4 || s3_abs < kNearSingular;
      // Elbow up and down: t3 = +-t3_up, and the shoulder angle mirrors about the W1 direction.
      const double t3_up = std::atan2(s3_abs, d);
      const double towards_w1 = std::atan2(z, x);
      const double inner = std::atan2(p.a3 * s3_abs, p.a2 + p.a3 * d);
      for (const double sign3 : {1.0, -1.0}) {
        const double t3 = sign3 * t3_up;
        const double t2 = towards_w1 - sign3 * inner;
        const double t4 = t234 - t2 - t3;
        store_solution(p, {t1, t2, t3, t4, t5, t6}, degenerate, out);
      }
    }
  }
}

UrExtraction extract_ur_model(const KinematicChain& chain) {
  UrExtraction out;
  const auto fail = [&out](std::string reason) {
    out.fit = {false, std::move(reason)};
    return out;
  };
  if (std::string r = detail::six_revolute_reason(chain, "UR"); !r.empty()) {
    return fail(r);
  }
  const detail::ZeroGeometry g = detail::zero_geometry(chain);
  const std::string& name2 = chain.joint_names()[1];
  const std::string& name3 = chain.joint_names()[2];
  const std::string& name4 = chain.joint_names()[3];
  // The family's signature first: three parallel middle axes.
  for (const auto& [i, j] : {std::pair<std::size_t, std::size_t>{1, 2}, {2, 3}}) {
    if (std::string r = detail::parallel_reason(chain, g, i, j); !r.empty()) {
      return fail(r + "; the UR solver needs the axes of joints 2, 3 and 4 parallel");
    }
  }
  if (detail::line_distance(g.axes[1], g.axes[2]) <= kLengthTolerance) {
    return fail("axes of joints '" + name2 + "' and '" + name3 + "' coincide");
  }
  if (detail::line_distance(g.axes[2], g.axes[3]) <= kLengthTolerance) {
    return fail("axes of joints '" + name3 + "' and '" + name4 + "' coincide");
  }
  const std::array<std::pair<std::size_t, std::size_t>, 3> meets{{{0, 1}, {3, 4}, {4, 5}}};
  for (const auto& [i, j] : meets) {
    const std::string need = "; the UR solver needs axis " + std::to_string(j + 1) +
                             " to meet axis " + std::to_string(i + 1) + " at a right angle";
    if (std::string r = detail::perpendicular_reason(chain, g, i, j, detail::kTiltTolerance);
        !r.empty()) {
      return fail(r + need);
    }
    if (std::string r = detail::intersect_reason(chain, g, i, j); !r.empty()) {
      return fail(r + need);
    }
  }

  const AxisLine& l1 = g.axes[0];
  const AxisLine& l2 = g.axes[1];
  const AxisLine& l3 = g.axes[2];
  const AxisLine& l4 = g.axes[3];
  const AxisLine& l5 = g.axes[4];
  const AxisLine& l6 = g.axes[5];
  UrParameters& p = out.model.parameters;

  // Model frame: z along axis 1 (pointing to the shoulder), origin the foot of the base origin
  // on axis 1, y along the parallel axes' projection normal to axis 1 (pointing to the wrist),
  // x = y x z.
  Vector3 z = l1.direction;
  const Vector3 origin = l1.point - z * z.dot(l1.point);
  const Vector3 shoulder = detail::closest_midpoint(l1, l2);
  if ((shoulder - origin).dot(z) < -kLengthTolerance) {
    z = -z;
  }
  p.d1 = (shoulder - origin).dot(z);
  const Vector3 w1 = detail::closest_midpoint(l4, l5);
  const Vector3 w2 = detail::closest_midpoint(l5, l6);
  Vector3 y = (l2.direction - z * z.dot(l2.direction)).normalized();
  if ((w1 - shoulder).dot(y) < -kLengthTolerance) {
    y = -y;
  }
  const Vector3 x = y.cross(z);
  // The arm frame after Rx(e1): y_a along the parallel axes, z_a = x x y_a.
  const Vector3 y_a = l2.direction.dot(y) < 0.0 ? Vector3(-l2.direction) : l2.direction;
  p.tilt1 = std::atan2(y_a.dot(z), y_a.dot(y));
  const Vector3 z_a = x.cross(y_a);
  p.d4 = (w1 - shoulder).dot(y_a);

  // Upper arm and forearm: Ry(t) (a, 0, 0) = a (cos t, 0, -sin t) in the arm frame.
  const Vector3 upper = l3.point - shoulder;
  p.a2 = std::hypot(upper.dot(x), upper.dot(z_a));
  const double t2_0 = std::atan2(-upper.dot(z_a), upper.dot(x));
  const Vector3 fore = w1 - l3.point;
  p.a3 = std::hypot(fore.dot(x), fore.dot(z_a));
  const double t23_0 = std::atan2(-fore.dot(z_a), fore.dot(x));

  // Axis 5 is Ry(t2 + t3 + t4) Rx(e4) z = Ry(t234) (0, -sin e4, cos e4); oriented so that
  // d5 >= 0.
  Vector3 u5 = l5.direction;
  if ((w2 - w1).dot(u5) < -kLengthTolerance) {
    u5 = -u5;
  }
  p.d5 = (w2 - w1).dot(u5);
  p.tilt4 = std::atan2(-u5.dot(y_a), (u5 - u5.dot(y_a) * y_a).norm());
  const double t234_0 = detail::angle_in_xz(u5, x, z_a);

  // Axis 6 is F4 Rz(t5) Rx(e5) y = F4 (-sin t5 cos e5, cos t5 cos e5, sin e5), F4 the frame
  // Ry(t234) Rx(e4) with x axis a and y axis b; d6 >= 0.
  const Vector3 flange = g.T_base_tip.translation();
  Vector3 u6 = l6.direction;
  if ((flange - w2).dot(u6) < -kLengthTolerance) {
    u6 = -u6;
  }
  p.d6 = (flange - w2).dot(u6);
  const Vector3 a = std::cos(t234_0) * x - std::sin(t234_0) * z_a;
  const Vector3 b = u5.cross(a);
  p.tilt5 = std::atan2(u6.dot(u5), (u6 - u6.dot(u5) * u5).norm());
  const double t5_0 = std::atan2(-u6.dot(a), u6.dot(b));

  p.offsets = {0.0, -t2_0, -(t23_0 - t2_0), -(t234_0 - t23_0), -t5_0, 0.0};
  p.sign_corrections = {sign_of(l1.direction.dot(z)),   sign_of(l2.direction.dot(y_a)),
                        sign_of(l3.direction.dot(y_a)), sign_of(l4.direction.dot(y_a)),
                        sign_of(l5.direction.dot(u5)),  sign_of(l6.direction.dot(u6))};

  const detail::ModelFit fit = detail::fit_model(
      chain, g, x, y, z, origin, [&p](const std::array<double, 6>& q) { return ur_forward(p, q); },
      "UR");
  out.model.T_base_model = fit.T_base_model;
  out.model.T_flange_tool = fit.T_flange_tool;
  out.model.fit_error = fit.fit_error;
  if (!fit.reason.empty()) {
    return fail(fit.reason);
  }
  out.fit = {true, {}};
  return out;
}

AnalyticFit check_ur_fit(const KinematicChain& chain) { return extract_ur_model(chain).fit; }

std::unique_ptr<IkSolver> make_ur_solver(const KinematicChain& chain) {
  const UrExtraction e = extract_ur_model(chain);
  if (!e.fit.fits) {
    detail::throw_no_fit(chain, "UR", e.fit.reason);
  }
  return std::make_unique<UrSolver>(chain, e.model);
}

}  // namespace reuleaux
