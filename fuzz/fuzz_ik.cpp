// SPDX-License-Identifier: BSD-3-Clause
// IK solvers on fuzzed 6-joint chains and poses. The bytes give, per joint, an origin, an axis
// and limits (from tame to extreme), then a tool pose. Only reuleaux::Error may leave; every
// solution returned must be finite, within the limits and reproduce the pose (exhaustive
// solvers) to a tolerance.
#include "reuleaux/core/error.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/ik_factory.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/kinematics.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include "fuzz_support.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

/// Reads the input front to back; past its end every value is zero.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  /// A value in [-scale, scale] from two bytes.
  double unit(double scale) {
    const auto v = static_cast<double>((byte() << 8U) | byte());
    return scale * (v / 32767.5 - 1.0);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// A UR5-like arrangement (metres, axes z y y y z y) that the fuzzer perturbs, so that the
// analytic solvers' fits are reached as well as the numeric fallback.
constexpr std::array<std::array<double, 3>, 6> kOffsets{
    {{0, 0, 0.089}, {0, 0.136, 0}, {0, -0.12, 0.425}, {0, 0, 0.392}, {0, 0.093, 0}, {0, 0, 0.095}}};
constexpr std::array<int, 6> kAxes{2, 1, 1, 1, 2, 1};
constexpr std::array<double, 8> kLimits{
    std::numbers::pi, 2 * std::numbers::pi, 30.0, 1e3, 1e9, 1e17, 1e308, 0.5};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::uint8_t mode = in.byte();
  std::vector<reuleaux::Link> links(7);
  std::vector<reuleaux::Joint> joints(6);
  for (std::size_t i = 0; i < 7; ++i) {
    links[i].name = "l" + std::to_string(i);
  }
  for (std::size_t i = 0; i < 6; ++i) {
    reuleaux::Joint& j = joints[i];
    j.name = "j" + std::to_string(i);
    j.type = (mode & 0x80U) != 0 && in.byte() < 16 ? reuleaux::JointType::Prismatic
                                                   : reuleaux::JointType::Revolute;
    j.parent_link = i;
    j.child_link = i + 1;
    const double perturb = (mode & 1U) != 0 ? 0.0 : 0.2;
    j.T_parent_joint.translation() =
        reuleaux::Vector3(kOffsets[i][0] + in.unit(perturb), kOffsets[i][1] + in.unit(perturb),
                          kOffsets[i][2] + in.unit(perturb));
    if ((mode & 2U) != 0) {
      j.T_parent_joint.linear() =
          Eigen::AngleAxisd(in.unit(std::numbers::pi), reuleaux::Vector3::UnitZ()) *
          Eigen::AngleAxisd(in.unit(std::numbers::pi), reuleaux::Vector3::UnitX())
              .toRotationMatrix();
    }
    j.axis = reuleaux::Vector3::Unit(kAxes[i]);
    if ((mode & 4U) != 0) {
      j.axis += reuleaux::Vector3(in.unit(1.0), in.unit(1.0), in.unit(1.0));
    }
    const std::uint8_t limit = in.byte();
    j.limits.has_position_limits = true;
    j.limits.upper = kLimits[limit % kLimits.size()];
    j.limits.lower = (limit & 0x80U) != 0 ? -j.limits.upper : -kLimits[(limit >> 3U) % 8];
  }
  reuleaux::Pose T_base_tool = reuleaux::Pose::Identity();
  T_base_tool.translation() = reuleaux::Vector3(in.unit(1.0), in.unit(1.0), in.unit(1.0));
  const Eigen::Quaterniond q(in.unit(1.0), in.unit(1.0), in.unit(1.0), in.unit(1.0));
  if (q.norm() > 1e-6) {
    T_base_tool.linear() = q.normalized().toRotationMatrix();
  }
  const char* const specs[] = {"auto", "numeric", "ur", "opw"};
  try {
    const reuleaux::RobotModel model("fuzz", links, joints, "fuzz-ik");
    reuleaux::ChainOptions options;
    options.base_link = "l0";
    options.tip_link = "l6";
    const reuleaux::KinematicChain chain(model, options);
    reuleaux::IkSolverOptions solver_options;
    solver_options.numeric.max_attempts = 20;
    solver_options.numeric.iteration_budget = 400;
    const auto solver = reuleaux::make_ik_solver(chain, specs[(mode >> 3U) % 4], solver_options);
    const auto ws = solver->make_workspace();
    reuleaux::IkResult result;
    result.expand_equivalents = (mode & 0x40U) != 0;
    solver->solve(T_base_tool, *ws, result);
    reuleaux::KinematicsWorkspace fk(chain);
    for (std::size_t k = 0; k < result.count; ++k) {
      const auto qk = result.solution(k);
      if (!qk.allFinite() || !chain.within_limits(qk, 1e-6)) {
        reuleaux::fuzz::finding("an IK solution is not finite or not within the limits");
      }
      const reuleaux::Pose T = reuleaux::forward_kinematics(chain, qk, fk);
      if (!(T.matrix() - T_base_tool.matrix()).allFinite() ||
          (T.matrix() - T_base_tool.matrix()).cwiseAbs().maxCoeff() > 1e-4) {
        reuleaux::fuzz::finding("an IK solution does not reach the pose");
      }
    }
  } catch (const reuleaux::Error&) {
  }
  return 0;
}
