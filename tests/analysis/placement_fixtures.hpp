// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Independent references for the base-placement tests: a closed-form IK solver of planar 3R
// arms, inverse reachability maps sampled by forward kinematics (no IK, no map builder), and
// planar arms with chosen joint limits.

#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/robot_model.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace reuleaux::test {

/// A planar arm (joints about z, links along x; see planar_arm) with limits [lower_i, upper_i].
RobotModel planar_arm_limited(const std::vector<double>& lengths, const std::vector<double>& lower,
                              const std::vector<double>& upper);

/// Closed-form IK of a planar 3R chain with link lengths l (the chain of planar_arm(l)). A target
/// off the plane z = 0, or tilted out of it, has no solution.
class Planar3RIk final : public IkSolver {
 public:
  Planar3RIk(const KinematicChain& chain, std::array<double, 3> lengths)
      : chain_(chain), l_(lengths) {}
  [[nodiscard]] std::string_view name() const noexcept override { return "planar3r"; }
  [[nodiscard]] std::size_t dof() const noexcept override { return 3; }
  [[nodiscard]] bool exhaustive() const noexcept override { return true; }
  [[nodiscard]] std::unique_ptr<IkWorkspace> make_workspace() const override;
  void solve(const Pose& T_base_tool, IkWorkspace& ws, IkResult& result) const override;

 private:
  const KinematicChain& chain_;
  std::array<double, 3> l_;
};

/// An inverse reachability map of `chain` from `samples` random configurations (seeded): each
/// tool pose FK(q) is inverted and binned into voxels of `resolution_m`.
ReachabilityMap fk_sampled_irm(const KinematicChain& chain, std::size_t samples,
                               double resolution_m, std::uint64_t seed);

/// Closed-form reach test of a planar 3R arm whose base is at `T_world_armbase` (upright in the
/// plane z = 0) for the planar task `T_world_task`, with joint limits: true when some (q1, q2,
/// q3) within the limits reaches the task. Brute-force over both elbow branches and 2 pi shifts.
bool planar_reaches(const Pose& T_world_armbase, const Pose& T_world_task, std::array<double, 3> l,
                    const KinematicChain& chain);

}  // namespace reuleaux::test
