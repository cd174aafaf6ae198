// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/analysis/map_evaluation.hpp"

#include "reuleaux/analysis/reachability_builder.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include <exception>
#include <optional>
#include <random>
#include <string>

namespace reuleaux {
namespace {

double ratio(std::size_t a, std::size_t b) noexcept {
  return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b);
}

/// The number after `key` in a region text such as "cube:half_width=1,lattice=centred".
std::optional<double> region_value(const std::string& region, const std::string& key) {
  const std::size_t at = region.find(key);
  if (at == std::string::npos) {
    return std::nullopt;
  }
  try {
    return std::stod(region.substr(at + key.size()));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

double EvaluationResult::accuracy() const noexcept {
  return ratio(true_positive + true_negative, total());
}
double EvaluationResult::precision() const noexcept {
  return ratio(true_positive, true_positive + false_positive);
}
double EvaluationResult::recall() const noexcept {
  return ratio(true_positive, true_positive + false_negative);
}
double EvaluationResult::false_positive_rate() const noexcept {
  return ratio(false_positive, false_positive + true_negative);
}

void evaluation_box(const ReachabilityMap& map, Vector3& lo, Vector3& hi) {
  const std::string& region = map.metadata.region;
  std::optional<double> r = region_value(region, "half_width=");
  if (!r) {
    r = region_value(region, "radius=");
  }
  if (r && *r > 0.0) {
    lo = Vector3::Constant(-*r);
    hi = Vector3::Constant(*r);
    return;
  }
  if (map.spheres.empty()) {
    throw Error("the map has no spheres and records no workspace region: nothing to evaluate");
  }
  lo = hi = map.spheres.front().centre;
  for (const MapSphere& s : map.spheres) {
    lo = lo.cwiseMin(s.centre);
    hi = hi.cwiseMax(s.centre);
  }
  lo -= Vector3::Constant(map.resolution_m);
  hi += Vector3::Constant(map.resolution_m);
}

EvaluationResult evaluate_map(const ReachabilityMap& map, const KinematicChain& chain,
                              const IkSolver& solver, const MapEvaluationOptions& options) {
  if (map.kind != MapKind::Reachability) {
    throw Error("only a reachability map (not an inverse map) can be evaluated against IK");
  }
  std::optional<SphereOffsets> offsets;
  if (!map.metadata.sampling.empty()) {
    offsets.emplace(sphere_offsets(parse_sampling(map.metadata.sampling)));
  }
  EvaluationResult result;
  evaluation_box(map, result.box_min, result.box_max);
  const MapLookup lookup(map);

  // Draw every pose first, from one seeded generator: the set does not depend on threads.
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss;
  std::vector<Pose> poses(options.samples, Pose::Identity());
  for (Pose& T : poses) {
    Vector3 p;
    for (int a = 0; a < 3; ++a) {
      p[a] = result.box_min[a] + unit(rng) * (result.box_max[a] - result.box_min[a]);
    }
    Eigen::Quaterniond q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    q.normalize();
    T.linear() = q.toRotationMatrix();
    T.translation() = p;
  }

  std::vector<std::uint8_t> truth(poses.size(), 0);
  std::vector<std::uint8_t> predicted(poses.size(), 0);
  // One evaluator per worker, made by the worker itself on its first pose.
  const ParallelOptions loop{.threads = options.threads, .chunk = 256};
  std::vector<std::optional<PoseEvaluator>> evaluators(parallel_worker_count(poses.size(), loop));
  parallel_for(poses.size(), loop, [&](std::size_t worker, std::size_t i) {
    std::optional<PoseEvaluator>& evaluator = evaluators[worker];
    if (!evaluator) {
      evaluator.emplace(chain, solver, options.validator);
    }
    truth[i] = evaluator->evaluate(poses[i]) > 0 ? 1 : 0;
    predicted[i] =
        estimate_pose(map, lookup, offsets ? &*offsets : nullptr, poses[i]).predicted_reachable ? 1
                                                                                                : 0;
  });
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (predicted[i] != 0) {
      (truth[i] != 0 ? result.true_positive : result.false_positive)++;
    } else {
      (truth[i] != 0 ? result.false_negative : result.true_negative)++;
    }
  }
  return result;
}

}  // namespace reuleaux
