// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Accuracy of a reachability map against exact IK (as RM4D reports it): random tool poses off the
/// sampling grid (positions uniform in the map's workspace, orientations uniform on SO(3)), the
/// map's prediction (estimate_pose) compared with the exact answer (IK within the limits, then the
/// validator). Positive = reachable.

#include "reuleaux/core/map_lookup.hpp"
#include "reuleaux/core/reachability_map.hpp"
#include "reuleaux/robot/ik.hpp"
#include "reuleaux/robot/kinematic_chain.hpp"
#include "reuleaux/robot/state_validity.hpp"

#include <cstddef>
#include <cstdint>

namespace reuleaux {

/// Options of evaluate_map (named apart from BaseEvaluationOptions, which scores base poses).
struct MapEvaluationOptions {
  std::size_t samples = 100000;
  std::uint64_t seed = 1;
  std::size_t threads = 0;                    ///< 0: hardware_concurrency
  const StateValidator* validator = nullptr;  ///< the exact answer's validity check
};

struct EvaluationResult {
  std::size_t true_positive = 0;
  std::size_t false_positive = 0;
  std::size_t true_negative = 0;
  std::size_t false_negative = 0;
  Vector3 box_min = Vector3::Zero();  ///< the sampled position box (m)
  Vector3 box_max = Vector3::Zero();

  [[nodiscard]] std::size_t total() const noexcept {
    return true_positive + false_positive + true_negative + false_negative;
  }
  [[nodiscard]] double accuracy() const noexcept;
  [[nodiscard]] double precision() const noexcept;            ///< TP / (TP + FP); 0 when undefined
  [[nodiscard]] double recall() const noexcept;               ///< TP / (TP + FN); 0 when undefined
  [[nodiscard]] double false_positive_rate() const noexcept;  ///< FP / (FP + TN)
};

/// The position box sampled for a map: the cube (or ball's bounding cube) of its recorded region,
/// else the bounding box of its sphere centres grown by one voxel.
void evaluation_box(const ReachabilityMap& map, Vector3& lo, Vector3& hi);

/// Evaluates `map` (a forward map of `chain`) with `solver`. Deterministic for a seed, whatever
/// the thread count. Throws reuleaux::Error for an inverse map, an empty map without a region, or
/// a map whose sampling cannot be parsed.
[[nodiscard]] EvaluationResult evaluate_map(const ReachabilityMap& map, const KinematicChain& chain,
                                            const IkSolver& solver,
                                            const MapEvaluationOptions& options = {});

}  // namespace reuleaux
