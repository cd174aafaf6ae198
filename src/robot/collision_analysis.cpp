// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/collision_analysis.hpp"

#include "reuleaux/core/error.hpp"

#include "collision_detail.hpp"

#include <algorithm>
#include <numbers>
#include <random>
#include <thread>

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

/// Runs body(thread, first, last) over [0, count) split into contiguous chunks.
template <typename Body>
void parallel_chunks(std::size_t count, std::size_t threads, const Body& body) {
  threads = std::max<std::size_t>(1, std::min(threads, count));
  std::vector<std::thread> workers;
  workers.reserve(threads);
  for (std::size_t t = 0; t < threads; ++t) {
    const std::size_t first = count * t / threads;
    const std::size_t last = count * (t + 1) / threads;
    workers.emplace_back([&body, t, first, last] { body(t, first, last); });
  }
  for (std::thread& w : workers) {
    w.join();
  }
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
  const std::size_t threads = options.threads != 0
                                  ? options.threads
                                  : std::max<std::size_t>(1, std::thread::hardware_concurrency());

  // "Always": count collisions over the first always_samples configurations.
  const std::size_t always_samples = std::min(options.always_samples, options.samples);
  if (always_samples > 0) {
    std::vector<std::vector<std::size_t>> counts(threads,
                                                 std::vector<std::size_t>(candidates.size(), 0));
    parallel_chunks(
        always_samples, threads, [&](std::size_t t, std::size_t first, std::size_t last) {
          detail::NarrowPhase np;
          for (std::size_t s = first; s < last; ++s) {
            const std::vector<Pose> T = model.link_poses(configurations[s]);
            for (std::size_t p = 0; p < candidates.size(); ++p) {
              counts[t][p] += collides(T, candidates[p].first, candidates[p].second, np) ? 1U : 0U;
            }
          }
        });
    std::vector<std::pair<std::size_t, std::size_t>> remaining;
    for (std::size_t p = 0; p < candidates.size(); ++p) {
      std::size_t total = 0;
      for (const auto& c : counts) {
        total += c[p];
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

  // "Never": a pair seen in collision once is dropped from its thread's list.
  std::vector<std::vector<char>> seen(threads, std::vector<char>(candidates.size(), 0));
  parallel_chunks(options.samples, threads,
                  [&](std::size_t t, std::size_t first, std::size_t last) {
                    detail::NarrowPhase np;
                    std::vector<std::size_t> open(candidates.size());
                    for (std::size_t p = 0; p < open.size(); ++p) {
                      open[p] = p;
                    }
                    for (std::size_t s = first; s < last && !open.empty(); ++s) {
                      const std::vector<Pose> T = model.link_poses(configurations[s]);
                      std::erase_if(open, [&](std::size_t p) {
                        if (collides(T, candidates[p].first, candidates[p].second, np)) {
                          seen[t][p] = 1;
                          return true;
                        }
                        return false;
                      });
                    }
                  });
  for (std::size_t p = 0; p < candidates.size(); ++p) {
    const bool ever = std::any_of(seen.begin(), seen.end(), [p](const auto& v) { return v[p]; });
    if (!ever) {
      disable(acm, candidates[p].first, candidates[p].second, "Never");
      ++result.never;
    } else {
      ++result.checked;
    }
  }
  return result;
}

}  // namespace reuleaux
