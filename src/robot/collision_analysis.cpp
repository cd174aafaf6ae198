// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/robot/collision_analysis.hpp"

#include "reuleaux/core/byte_codec.hpp"
#include "reuleaux/core/chunk_distributor.hpp"
#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include "collision_detail.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>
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

constexpr std::size_t kSamplesPerChunk = 8;

/// What one chunk of samples showed, per candidate pair.
struct SampleChunk {
  /// Collisions among the chunk's samples below always_samples (empty when it has none).
  std::vector<std::uint32_t> counts;
  std::vector<std::uint8_t> seen;  ///< 1 when the chunk saw the pair in collision
};

/// A chunk's counts and sightings as bytes: the two sizes, then the values.
ChunkCodec<SampleChunk> sample_chunk_codec(std::size_t pairs, std::size_t always_samples) {
  return {[](std::size_t, const SampleChunk& chunk) {
            ByteWriter w;
            w.put(static_cast<std::uint64_t>(chunk.counts.size()));
            w.put(static_cast<std::uint64_t>(chunk.seen.size()));
            w.put_all(chunk.counts);
            w.put_all(chunk.seen);
            return w.take();
          },
          [pairs, always_samples](std::size_t c, const ChunkBytes& bytes, const std::string& from) {
            const std::string what =
                "collision analysis chunk " + std::to_string(c) + "'s result from " + from;
            ByteReader r(bytes, what);
            const auto counts = r.get<std::uint64_t>();
            const auto seen = r.get<std::uint64_t>();
            const std::uint64_t expected_counts = c * kSamplesPerChunk < always_samples ? pairs : 0;
            if (counts != expected_counts || seen != pairs) {
              throw Error(what + " holds " + std::to_string(counts) + " counts and " +
                          std::to_string(seen) + " pair flags, expected " +
                          std::to_string(expected_counts) + " and " + std::to_string(pairs));
            }
            SampleChunk chunk;
            r.get_all(chunk.counts, counts);
            r.get_all(chunk.seen, seen);
            r.expect_end();
            return chunk;
          }};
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

  // One pass over the samples in chunks. Over the first always_samples every pair is tested and
  // its collisions counted ("Always"); after them a pair is tested only until it is seen in
  // collision ("Never" is the pairs never seen). The counts are sums and the sightings unions
  // over the chunks, so the result does not depend on which thread or process ran a chunk. A
  // pair seen by any chunk this process computed or stored is not tested again here: the chunk
  // that saw it reports it.
  const std::size_t always_samples = std::min(options.always_samples, options.samples);
  const std::size_t pairs = candidates.size();
  const std::size_t chunks = (options.samples + kSamplesPerChunk - 1) / kSamplesPerChunk;
  std::vector<std::size_t> pending(chunks);
  std::iota(pending.begin(), pending.end(), std::size_t{0});
  const ParallelOptions loop{.threads = options.threads};
  std::vector<detail::NarrowPhase> phases(
      parallel_worker_count(chunk_loop_items(chunks, chunks, options.distributor), loop));
  std::vector<std::atomic<bool>> known(pairs);
  std::atomic<std::size_t> known_count{0};
  std::vector<std::size_t> totals(pairs, 0);
  std::vector<std::uint8_t> seen(pairs, 0);
  std::mutex totals_mutex;
  run_chunks(
      pending, chunks, loop, options.distributor, sample_chunk_codec(pairs, always_samples),
      [&](std::size_t w, std::size_t c, SampleChunk& out) {
        const std::size_t begin = c * kSamplesPerChunk;
        const std::size_t end = std::min(begin + kSamplesPerChunk, options.samples);
        out.seen.assign(pairs, 0);
        if (begin < always_samples) {
          out.counts.assign(pairs, 0);
        }
        for (std::size_t s = begin; s < end; ++s) {
          const bool counting = s < always_samples;
          if (!counting && known_count.load(std::memory_order_relaxed) == pairs) {
            break;  // every pair has been seen: nothing left to learn from these samples
          }
          const std::vector<Pose> T = model.link_poses(configurations[s]);
          for (std::size_t p = 0; p < pairs; ++p) {
            if (!counting && known[p].load(std::memory_order_relaxed)) {
              continue;
            }
            if (!collides(T, candidates[p].first, candidates[p].second, phases[w])) {
              continue;
            }
            if (counting) {
              ++out.counts[p];
            }
            out.seen[p] = 1;
            if (!known[p].exchange(true, std::memory_order_relaxed)) {
              known_count.fetch_add(1, std::memory_order_relaxed);
            }
          }
        }
        return true;
      },
      [&](std::size_t, SampleChunk&& chunk) {
        const std::lock_guard lock(totals_mutex);
        for (std::size_t p = 0; p < chunk.counts.size(); ++p) {
          totals[p] += chunk.counts[p];
        }
        for (std::size_t p = 0; p < pairs; ++p) {
          seen[p] |= chunk.seen[p];
          // What another process saw, this one need not test again (its chunk has reported it).
          if (chunk.seen[p] != 0 && !known[p].exchange(true, std::memory_order_relaxed)) {
            known_count.fetch_add(1, std::memory_order_relaxed);
          }
        }
      });
  if (options.distributor != nullptr && !options.distributor->is_root()) {
    return result;  // the sightings are the root's
  }
  // "Always" pairs first, then "Never", each in pair order.
  std::vector<std::uint8_t> always(pairs, 0);
  for (std::size_t p = 0; p < pairs; ++p) {
    if (always_samples > 0 && static_cast<double>(totals[p]) >=
                                  options.always_fraction * static_cast<double>(always_samples)) {
      always[p] = 1;
      disable(acm, candidates[p].first, candidates[p].second, "Always");
      ++result.always;
    }
  }
  for (std::size_t p = 0; p < pairs; ++p) {
    if (always[p] != 0) {
      continue;
    }
    if (seen[p] == 0) {
      disable(acm, candidates[p].first, candidates[p].second, "Never");
      ++result.never;
    } else {
      ++result.checked;
    }
  }
  return result;
}

}  // namespace reuleaux
