// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Checks shared by the analytic IK tests: FK -> IK -> FK round trips on seeded random
// configurations, and an independent brute-force multi-start damped-least-squares search used
// as an oracle for the number of solutions.

#include "reuleaux/io/urdf_loader.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematics.hpp"

#include "support/test_support.hpp"
#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace reuleaux::test {

inline KinematicChain load_chain(const std::filesystem::path& urdf, const std::string& base,
                                 const std::string& tip,
                                 const Pose& T_tip_tool = Pose::Identity()) {
  const io::UrdfLoadResult loaded = io::load_urdf(urdf);
  return KinematicChain(loaded.model, {base, tip, T_tip_tool, {}});
}

/// A tool offset with a translation and a rotation (a tilted gripper).
inline Pose example_tool_offset() {
  Pose T = Pose::Identity();
  T.translation() = Vector3(0.02, -0.03, 0.15);
  T.linear() = Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  return T;
}

/// A joint vector of at most 16 entries, without heap allocation.
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>;

/// Each entry wrapped into [-pi, pi].
inline SmallVector wrapped(const Eigen::Ref<const JointVector>& q) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  SmallVector w(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    w[i] = q[i] - kTwoPi * std::floor(q[i] / kTwoPi + 0.5);
  }
  return w;
}

/// Whether two wrapped vectors are equal modulo 2 pi within tol.
inline bool same_class(const SmallVector& a, const SmallVector& b, double tol) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (d > tol && d < kTwoPi - tol) {
      return false;
    }
  }
  return true;
}

/// Checks one IK result for target T: every solution finite and within limits, FK(solution) =
/// T (1e-9 m and rad; checked on one member of each class of 2 pi equivalents, FK being
/// periodic), solutions pairwise distinct, at most 8 classes, and (when `compare_expansion`)
/// the set as large as what append_solution makes of the classes' members (quadratic in the
/// count, so callers use it on a subset).
inline ::testing::AssertionResult check_solutions(const KinematicChain& chain, const Pose& T,
                                                  const IkResult& result, KinematicsWorkspace& kin,
                                                  bool compare_expansion = true) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::vector<SmallVector> classes;
  std::vector<std::size_t> class_member;
  // Per solution: its class and which 2 pi multiples separate it from the class's first member.
  std::vector<std::pair<std::size_t, std::int64_t>> keys;
  for (std::size_t k = 0; k < result.count; ++k) {
    const auto s = result.solution(k);
    if (!s.allFinite()) {
      return ::testing::AssertionFailure() << "solution " << k << " is not finite";
    }
    if (!chain.within_limits(s, 1e-12)) {
      return ::testing::AssertionFailure() << "solution " << s.transpose() << " outside limits";
    }
    const SmallVector w = wrapped(s);
    std::size_t c = 0;
    while (c < classes.size() && !same_class(classes[c], w, 1e-9)) {
      ++c;
    }
    if (c == classes.size()) {
      classes.push_back(w);
      class_member.push_back(k);
      const Pose T_s = forward_kinematics(chain, s, kin);
      if (auto near = pose_near(T_s, T, 1e-9, 1e-9); !near) {
        return near << "\n  for solution " << s.transpose();
      }
    }
    const auto first = result.solution(class_member[c]);
    std::int64_t key = 0;
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      key = key * 64 + std::llround((s[i] - first[i]) / kTwoPi) + 32;
    }
    keys.emplace_back(c, key);
  }
  if (classes.size() > 8) {
    return ::testing::AssertionFailure() << classes.size() << " classes of solutions (> 8)";
  }
  // Distinct: classes differ modulo 2 pi; within a class, members differ by distinct multiples.
  for (std::size_t a = 0; a < classes.size(); ++a) {
    for (std::size_t b = a + 1; b < classes.size(); ++b) {
      if (same_class(classes[a], classes[b], 2e-9)) {
        return ::testing::AssertionFailure()
               << "near-duplicate solutions " << result.solution(class_member[a]).transpose();
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
    return ::testing::AssertionFailure() << "duplicate solutions";
  }
  if (!compare_expansion) {
    return ::testing::AssertionSuccess();
  }
  // As many as append_solution gives for the classes: all solutions are distinct, within limits
  // and equivalent to a class member, so equal counts mean equal sets.
  IkResult reference;
  reference.reset(chain.dof());
  for (const std::size_t k : class_member) {
    append_solution(chain, result.solution(k), reference);
  }
  if (reference.count != result.count) {
    return ::testing::AssertionFailure() << result.count << " solutions, but append_solution "
                                         << "expands their classes to " << reference.count;
  }
  return ::testing::AssertionSuccess();
}

/// FK -> IK round trips on `samples` random configurations within the limits.
inline ::testing::AssertionResult round_trips(const KinematicChain& chain, const IkSolver& solver,
                                              int samples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicsWorkspace kin(chain);
  const std::unique_ptr<IkWorkspace> ws = solver.make_workspace();
  IkResult result;
  for (int s = 0; s < samples; ++s) {
    const JointVector q = random_configuration(chain, rng);
    const Pose T = forward_kinematics(chain, q, kin);
    solver.solve(T, *ws, result);
    if (result.status != IkStatus::Solved) {
      return ::testing::AssertionFailure()
             << "sample " << s << ": status " << to_string(result.status)
             << " for q = " << q.transpose();
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < result.count; ++k) {
      best = std::min(best, (result.solution(k) - q).cwiseAbs().maxCoeff());
    }
    if (best > 1e-9) {
      // Near a singularity the pose determines q only to about rounding / (smallest singular
      // value of the Jacobian); allow that, not more.
      Jacobian J(6, q.size());
      jacobian(chain, kin, J);
      const double sigma_min = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
      if (best > std::max(1e-9, 1e-14 / sigma_min)) {
        return ::testing::AssertionFailure()
               << "sample " << s << ": q = " << q.transpose() << " not recovered (closest " << best
               << " rad, " << result.count << " solutions, smallest singular value " << sigma_min
               << ")";
      }
    }
    if (auto ok = check_solutions(chain, T, result, kin, s < 3); !ok) {
      return ok << "\n  sample " << s << ", q = " << q.transpose();
    }
  }
  return ::testing::AssertionSuccess();
}

/// Brute force: damped least squares from `seeds` random starts within the limits; returns the
/// distinct converged solutions (pose error < 1e-10, within limits). With `held_joint` >= 0,
/// that joint stays at `held_value` (a redundant arm's free joint) and the others are searched.
inline std::vector<JointVector> multistart_solutions(const KinematicChain& chain, const Pose& T,
                                                     int seeds, std::mt19937_64& rng,
                                                     Eigen::Index held_joint = -1,
                                                     double held_value = 0.0) {
  const auto n = static_cast<Eigen::Index>(chain.dof());
  KinematicsWorkspace kin(chain);
  Jacobian J(6, n);
  std::vector<JointVector> found;
  for (int s = 0; s < seeds; ++s) {
    JointVector q = random_configuration(chain, rng);
    if (held_joint >= 0) {
      q[held_joint] = held_value;
    }
    for (int it = 0; it < 100; ++it) {
      const Pose C = forward_kinematics(chain, q, kin);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = T.translation() - C.translation();
      const Eigen::AngleAxisd dR(T.linear() * C.linear().transpose());
      e.tail<3>() = dR.angle() * dR.axis();
      if (e.norm() < 1e-12) {
        break;
      }
      jacobian(chain, kin, J);
      if (held_joint >= 0) {
        J.col(held_joint).setZero();
      }
      const double lambda2 = std::min(1e-2, e.squaredNorm());
      const Eigen::Matrix<double, 6, 6> A =
          J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      q += J.transpose() * A.partialPivLu().solve(e);
      q = q.cwiseMax(chain.lower_limits()).cwiseMin(chain.upper_limits());
    }
    const Pose C = forward_kinematics(chain, q, kin);
    if (!pose_near(C, T, 1e-10, 1e-10)) {
      continue;
    }
    bool known = false;
    for (const JointVector& f : found) {
      known = known || (f - q).cwiseAbs().maxCoeff() < 1e-6;
    }
    if (!known) {
      found.push_back(q);
    }
  }
  return found;
}

/// For `poses` random reachable poses: the brute-force search finds no solution the solver
/// missed, and the solver returns at least as many distinct solutions.
inline ::testing::AssertionResult agrees_with_exhaustive_search(const KinematicChain& chain,
                                                                const IkSolver& solver, int poses,
                                                                int seeds, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  KinematicsWorkspace kin(chain);
  const std::unique_ptr<IkWorkspace> ws = solver.make_workspace();
  IkResult result;
  std::size_t numeric_total = 0;
  for (int p = 0; p < poses; ++p) {
    const JointVector q = random_configuration(chain, rng);
    const Pose T = forward_kinematics(chain, q, kin);
    solver.solve(T, *ws, result);
    const std::vector<JointVector> numeric = multistart_solutions(chain, T, seeds, rng);
    numeric_total += numeric.size();
    for (const JointVector& f : numeric) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < result.count; ++k) {
        best = std::min(best, (result.solution(k) - f).cwiseAbs().maxCoeff());
      }
      if (best > 1e-6) {
        return ::testing::AssertionFailure()
               << "pose " << p << ": the search found " << f.transpose()
               << ", which the solver missed (closest " << best << ")";
      }
    }
    if (result.count < numeric.size()) {
      return ::testing::AssertionFailure()
             << "pose " << p << ": " << result.count << " analytic solutions < " << numeric.size()
             << " found by search";
    }
  }
  if (numeric_total == 0) {
    return ::testing::AssertionFailure() << "the search found nothing: the oracle is broken";
  }
  return ::testing::AssertionSuccess();
}

/// Reads "key: value" (value possibly deg(x)) from a small YAML file; NaN when absent.
inline double yaml_number(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      continue;
    }
    std::string name = line.substr(0, colon);
    name.erase(0, name.find_first_not_of(" \t"));
    if (name == key) {
      return std::stod(line.substr(colon + 1));
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// Reads "key: [a, deg(b), ...]" from a small YAML file (deg() converted to rad).
inline std::vector<double> yaml_list(const std::filesystem::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  std::vector<double> values;
  while (std::getline(in, line)) {
    if (line.find(key + ":") == std::string::npos) {
      continue;
    }
    std::string list = line.substr(line.find('[') + 1);
    list = list.substr(0, list.find(']'));
    std::stringstream items(list);
    std::string item;
    while (std::getline(items, item, ',')) {
      const auto deg = item.find("deg(");
      values.push_back(deg == std::string::npos
                           ? std::stod(item)
                           : std::stod(item.substr(deg + 4)) * std::numbers::pi / 180.0);
    }
  }
  return values;
}

}  // namespace reuleaux::test
