// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The inverse-kinematics interface. A solver is built once for a KinematicChain and is then
/// immutable: `solve` is const and thread-safe; per-thread scratch lives in an IkWorkspace made by
/// the solver. A solver returns *all* distinct joint solutions within the joint limits that it
/// finds (for revolute joints whose range exceeds 2 pi, the equivalents q +- 2 pi k inside the
/// limits are distinct solutions). Unreachable is a normal result, never an exception.

#include "reuleaux/core/types.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace reuleaux {

enum class IkStatus {
  Solved,        ///< at least one solution within limits
  NoSolution,    ///< an exact solver proved there is none within the limits
  OutOfReach,    ///< the target is plainly beyond the chain's reach (fast rejection)
  NotConverged,  ///< a numeric solver found none; the pose may still be reachable
};

[[nodiscard]] std::string_view to_string(IkStatus status) noexcept;

/// Solutions of one IK query. Storage is kept between calls, so a reused IkResult does not
/// allocate once it has grown to the largest solution count seen.
struct IkResult {
  IkStatus status = IkStatus::NoSolution;
  /// dof x capacity; columns [0, count) are the solutions.
  Eigen::MatrixXd solutions;
  std::size_t count = 0;
  /// Input to the solver: when false, each physical configuration is returned once (its first
  /// equivalent within the limits) instead of once per 2 pi equivalent; count_equivalents()
  /// tells how many each stands for. reset() keeps this setting.
  bool expand_equivalents = true;
  /// Input to searches that stop early (the numeric solver's max_solutions): when set, only the
  /// configurations it accepts (e.g. those free of collision) count towards that limit, so the
  /// search goes on, within its budget, past configurations it rejects; those are still
  /// returned. Closed-form solvers return every solution and ignore it. reset() keeps it.
  std::function<bool(const Eigen::Ref<const JointVector>&)> accept;

  /// Empties the result for a chain of `dof` joints (keeps the storage).
  void reset(std::size_t dof) noexcept;
  /// Appends one solution (grows the storage when full).
  void push(const Eigen::Ref<const JointVector>& q);
  [[nodiscard]] auto solution(std::size_t k) const {
    return solutions.col(static_cast<Eigen::Index>(k));
  }
};

/// Per-thread scratch of a solver; each solver defines its own.
class IkWorkspace {
 public:
  IkWorkspace() = default;
  IkWorkspace(const IkWorkspace&) = delete;
  IkWorkspace& operator=(const IkWorkspace&) = delete;
  IkWorkspace(IkWorkspace&&) = delete;
  IkWorkspace& operator=(IkWorkspace&&) = delete;
  virtual ~IkWorkspace() = default;
};

class IkSolver {
 public:
  IkSolver() = default;
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;
  IkSolver(IkSolver&&) = delete;
  IkSolver& operator=(IkSolver&&) = delete;
  virtual ~IkSolver() = default;

  /// Short name of the solver family: "ur", "opw", "shoulder", "numeric", "ikfast".
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  [[nodiscard]] virtual std::size_t dof() const noexcept = 0;
  /// True when the solver returns every solution (closed form), false for a numeric search.
  [[nodiscard]] virtual bool exhaustive() const noexcept = 0;
  /// True when each solve is a closed form (over sampled values of any free joints): a small,
  /// bounded amount of work, cheap enough to decide many cells of a map. Numeric searches are not.
  [[nodiscard]] virtual bool closed_form() const noexcept { return exhaustive(); }
  [[nodiscard]] virtual std::unique_ptr<IkWorkspace> make_workspace() const = 0;
  /// All solutions within the limits for the tool pose `T_base_tool` (chain base frame).
  /// `ws` must come from this solver's make_workspace(). Deterministic.
  virtual void solve(const Pose& T_base_tool, IkWorkspace& ws, IkResult& result) const = 0;
};

/// How many angles first + 2 pi k (k = 0, 1, ...) are at most `upper` + `tol`: at least 1 and at
/// most kMaxEquivalentsPerSolution. Computed in closed form, so it ends for any input.
[[nodiscard]] int equivalents_from(double first, double upper, double tol) noexcept;

/// How many joint vectors q + 2 pi k (revolute joints) lie within the chain's limits (to `tol`):
/// the number of solutions one physical configuration stands for. 0 when q itself cannot be
/// brought within the limits.
[[nodiscard]] std::size_t count_equivalents(const KinematicChain& chain,
                                            const Eigen::Ref<const JointVector>& q,
                                            double tol = 1e-9) noexcept;

/// Adds q and every equivalent q_i + 2 pi k of its revolute joints that lies within the chain's
/// limits (to `tol`) to `result`, skipping any already present (max-norm distance <= tol).
/// Values within `tol` outside a limit are clamped onto it. With result.expand_equivalents false,
/// only the first equivalent within the limits is added. Sets status Solved when the result
/// holds a solution. Returns how many solutions were added (0 when q is outside the limits).
std::size_t append_solution(const KinematicChain& chain, const Eigen::Ref<const JointVector>& q,
                            IkResult& result, double tol = 1e-9);

}  // namespace reuleaux
