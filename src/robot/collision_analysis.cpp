// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/collision_analysis.hpp"

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include "collision_detail.hpp"

#include <algorithm>
#include <atomic>
#include <numbers>
#include <numeric>
#include <random>

namespace reuleaux {
namespace {

/// One random position per movable joint, within its limits (continuous joints in [-pi, pi]),
/// mimic joints following their master.
std::vector<double> random_positions(const RobotModel& model, const std::vector<double>& defaults,
                                     std::mt19937_64& rng) {
  std::vector<double> q = defaults;
  const auto& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    if (!is_single_dof(joint.type) || joint.mimic) {
      continue;
    }
    double lo = -std::numbers::pi;
    double hi = std::numbers::pi;
    if (joint.limits.has_position_limits && joint.type != JointType::Continuous) {
      lo = joint.limits.lower;
      hi = joint.limits.upper;
    }
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (const auto& m = joints[j].mimic; m && is_single_dof(joints[j].type)) {
      if (const auto master = model.find_joint(m->joint)) {
        q[j] = m->multiplier * q[*master] + m->offset;
      }
    }
  }
  return q;
}

}  // namespace

CollisionAnalysisResult analyse_self_collisions(const RobotModel& model,
                                                const CollisionModel& collision,
                                                const AllowedCollisionMatrix& start,
                                                const CollisionAnalysisOptions& options) {
  const std::size_t n = model.links().size();
  if (start.link_count != n || collision.link_count() != n) {
    throw Error(model.source() + ": the allowed-collision matrix or collision model given to " +
                "the analysis was made for another robot");
  }
  if (options.samples == 0) {
    throw Error("collision analysis: the number of samples must be > 0, got 0");
  }
  if (!(options.always_fraction > 0.0 && options.always_fraction <= 1.0)) {
    throw Error("collision analysis: the 'always' fraction must be in (0, 1], got " +
                std::to_string(options.always_fraction));
  }
  CollisionAnalysisResult result;
  result.acm = start;
  AllowedCollisionMatrix& acm = result.acm;

  const AllowedCollisionMatrix adjacent = adjacent_links_matrix(model);
  for (const AcmEntry& e : adjacent.disabled) {
    if (!is_disabled(acm, e.link1, e.link2)) {
      disable(acm, e.link1, e.link2, e.reason);
      ++result.adjacent;
    }
  }

  const detail::CollisionModelData& d = collision.data();
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (collision.has_geometry(a) && collision.has_geometry(b) && !is_disabled(acm, a, b)) {
        candidates.emplace_back(a, b);
      }
    }
  }
  const detail::PairTest test = detail::pair_test(options.mesh_test, true);
  auto collides = [&](const std::vector<Pose>& T, std::size_t a, std::size_t b,
                      detail::NarrowPhase& np) {
    return detail::bodies_collide(d.links[a], T[a], d.links[b], T[b], test, np);
  };

  // Default configuration.
  const std::vector<double> defaults = model.default_positions();
  {
    const std::vector<Pose> T = model.link_poses(defaults);
    detail::NarrowPhase np;
    std::vector<std::pair<std::size_t, std::size_t>> remaining;
    for (const auto& [a, b] : candidates) {
      if (collides(T, a, b, np)) {
        disable(acm, a, b, "Default");
        ++result.default_state;
      } else {
        remaining.emplace_back(a, b);
      }
    }
    candidates = std::move(remaining);
  }

  std::mt19937_64 rng(options.seed);
  std::vector<std::vector<double>> configurations;
  configurations.reserve(options.samples);
  for (std::size_t s = 0; s < options.samples; ++s) {
    configurations.push_back(random_positions(model, defaults, rng));
  }
  // Per-worker scratch; the per-worker counts and the shared flags below are sums and unions,
  // which do not depend on how the samples were spread over the workers.
  struct Scratch {
    detail::NarrowPhase np;
    std::vector<std::size_t> counts;
    std::vector<std::size_t> open;
    bool started = false;
  };
  ParallelOptions loop{.threads = options.threads, .chunk = 8};
  std::vector<Scratch> scratch(parallel_worker_count(options.samples, loop));

  // "Always": count collisions over the first always_samples configurations.
  const std::size_t always_samples = std::min(options.always_samples, options.samples);
  if (always_samples > 0) {
    for (Scratch& w : scratch) {
      w.counts.assign(candidates.size(), 0);
    }
    parallel_for(always_samples, loop, [&](std::size_t w, std::size_t s) {
      const std::vector<Pose> T = model.link_poses(configurations[s]);
      for (std::size_t p = 0; p < candidates.size(); ++p) {
        scratch[w].counts[p] +=
            collides(T, candidates[p].first, candidates[p].second, scratch[w].np) ? 1U : 0U;
      }
    });
    std::vector<std::pair<std::size_t, std::size_t>> remaining;
    for (std::size_t p = 0; p < candidates.size(); ++p) {
      std::size_t total = 0;
      for (const Scratch& w : scratch) {
        total += w.counts[p];
      }
      if (static_cast<double>(total) >=
          options.always_fraction * static_cast<double>(always_samples)) {
        disable(acm, candidates[p].first, candidates[p].second, "Always");
        ++result.always;
      } else {
        remaining.push_back(candidates[p]);
      }
    }
    candidates = std::move(remaining);
  }

  // "Never": a pair seen in collision once is not tested again. A worker's open list drops only
  // pairs seen, so once one list is empty every pair has been seen and the rest is skipped.
  std::vector<std::atomic<bool>> seen(candidates.size());
  std::atomic<bool> all_seen{candidates.empty()};
  loop.cancel = &all_seen;
  parallel_for(options.samples, loop, [&](std::size_t w, std::size_t s) {
    Scratch& ws = scratch[w];
    if (!ws.started) {
      ws.open.resize(candidates.size());
      std::iota(ws.open.begin(), ws.open.end(), std::size_t{0});
      ws.started = true;
    }
    const std::vector<Pose> T = model.link_poses(configurations[s]);
    std::erase_if(ws.open, [&](std::size_t p) {
      if (seen[p].load(std::memory_order_relaxed)) {
        return true;
      }
      if (collides(T, candidates[p].first, candidates[p].second, ws.np)) {
        seen[p].store(true, std::memory_order_relaxed);
        return true;
      }
      return false;
    });
    if (ws.open.empty()) {
      all_seen = true;
    }
  });
  for (std::size_t p = 0; p < candidates.size(); ++p) {
    if (!seen[p].load()) {
      disable(acm, candidates[p].first, candidates[p].second, "Never");
      ++result.never;
    } else {
      ++result.checked;
    }
  }
  return result;
}

}  // namespace reuleaux
