// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/ik.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace reuleaux {

std::string_view to_string(IkStatus status) noexcept {
  switch (status) {
    case IkStatus::Solved:
      return "solved";
    case IkStatus::NoSolution:
      return "no solution";
    case IkStatus::OutOfReach:
      return "out of reach";
    case IkStatus::NotConverged:
      return "not converged";
  }
  return "unknown";
}

void IkResult::reset(std::size_t dof) noexcept {
  status = IkStatus::NoSolution;
  count = 0;
  if (static_cast<std::size_t>(solutions.rows()) != dof) {
    solutions.resize(static_cast<Eigen::Index>(dof), 0);
  }
}

void IkResult::push(const Eigen::Ref<const JointVector>& q) {
  assert(q.size() == solutions.rows() || count == 0);
  if (q.size() != solutions.rows()) {
    solutions.resize(q.size(), 0);
  }
  if (static_cast<Eigen::Index>(count) == solutions.cols()) {
    solutions.conservativeResize(Eigen::NoChange, std::max<Eigen::Index>(8, 2 * solutions.cols()));
  }
  solutions.col(static_cast<Eigen::Index>(count)) = q;
  ++count;
}

namespace {

bool same_solution(const Eigen::Ref<const JointVector>& a, const Eigen::Ref<const JointVector>& b,
                   double tol) {
  return (a - b).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

int equivalents_from(double first, double upper, double tol) noexcept {
  // Closed form rather than stepping by 2 pi, which never ends once v + 2 pi == v. The chain's
  // limits bound the count (kMaxRevoluteLimit); the clamp guards against rounding.
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double n = std::floor((upper + tol - first) / kTwoPi) + 1.0;
  return n >= 1.0 ? static_cast<int>(std::min(n, kMaxEquivalentsPerSolution)) : 1;
}

std::size_t count_equivalents(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                              double tol) noexcept {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  std::size_t total = 1;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double lo = chain.lower_limits()[i];
    const double hi = chain.upper_limits()[i];
    if (chain.joints()[static_cast<std::size_t>(i)].type == JointType::Prismatic) {
      if (q[i] < lo - tol || q[i] > hi + tol) {
        return 0;
      }
      continue;
    }
    const double first = q[i] + kTwoPi * std::ceil((lo - tol - q[i]) / kTwoPi);
    if (first > hi + tol) {
      return 0;
    }
    total *= static_cast<std::size_t>(equivalents_from(first, hi, tol));
  }
  return total;
}

std::size_t append_solution(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                            IkResult& result, double tol) {
  const auto n = static_cast<Eigen::Index>(chain.dof());
  assert(q.size() == n);
  const JointVector& lower = chain.lower_limits();
  const JointVector& upper = chain.upper_limits();
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Per joint: the first equivalent angle at or above the lower limit, and how many equivalents
  // fit below the upper limit. Prismatic joints have exactly one candidate.
  // Fixed-capacity storage: no allocation (chains are limited to kMaxChainDof joints).
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainDof, 1> first(n);
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxChainDof, 1> variants(n);
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxChainDof, 1> digit(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool revolute = chain.joints()[static_cast<std::size_t>(i)].type != JointType::Prismatic;
    if (!revolute) {
      if (q[i] < lower[i] - tol || q[i] > upper[i] + tol) {
        return 0;
      }
      first[i] = std::clamp(q[i], lower[i], upper[i]);
      variants[i] = 1;
    } else {
      double v = q[i] + kTwoPi * std::ceil((lower[i] - tol - q[i]) / kTwoPi);
      if (v > upper[i] + tol) {
        return 0;
      }
      first[i] = v;
      variants[i] = result.expand_equivalents ? equivalents_from(v, upper[i], tol) : 1;
    }
    digit[i] = 0;
  }
  std::size_t added = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainDof, 1> candidate(n);
  while (true) {
    for (Eigen::Index i = 0; i < n; ++i) {
      candidate[i] = std::clamp(first[i] + kTwoPi * digit[i], lower[i], upper[i]);
    }
    bool duplicate = false;
    for (std::size_t k = 0; k < result.count && !duplicate; ++k) {
      duplicate = same_solution(result.solution(k), candidate, tol);
    }
    if (!duplicate) {
      result.push(candidate);
      ++added;
    }
    // Next combination (odometer over the joints' equivalents).
    Eigen::Index i = 0;
    while (i < n && ++digit[i] == variants[i]) {
      digit[i] = 0;
      ++i;
    }
    if (i == n) {
      break;
    }
  }
  if (result.count > 0) {
    result.status = IkStatus::Solved;
  }
  return added;
}

}  // namespace reuleaux
