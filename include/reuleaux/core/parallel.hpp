// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// The library's one parallel loop: `parallel_for(items, options, fn)` calls `fn(worker, i)` once
/// for every item i in [0, items) on a few threads.
///
/// - Items are handed out `chunk` at a time through a shared counter, so the order in which they
///   run depends on timing. Results are deterministic when `fn` writes each item's result by its
///   index (pre-sized outputs) and keeps per-worker state only for scratch space or for sums that
///   do not depend on the order (integer counts, flags).
/// - `worker` is in [0, parallel_worker_count(items, options)) and no two threads run with the
///   same worker id at the same time, so `fn` may use one workspace per worker without locking.
/// - The first exception thrown by `fn` (or by `poll`) stops the loop: every worker finishes its
///   current item and takes no more, and the exception is rethrown on the calling thread once all
///   of them have stopped.
/// - When `*options.cancel` becomes true, workers take no more items and the loop returns
///   ParallelStatus::Cancelled (unless every item had already run).
/// - Without `poll`, the calling thread is worker 0 and works along; with a single worker no
///   thread is started. With `poll`, the calling thread only coordinates: the workers run on
///   threads of their own while the calling thread calls `poll()` every `poll_interval_s`, e.g.
///   to report progress or write a checkpoint; `poll` never runs on a worker thread and never
///   concurrently with itself.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <type_traits>

namespace reuleaux {

/// How a parallel_for ended (an exception is rethrown instead).
enum class ParallelStatus {
  Completed,  ///< fn ran for every item
  Cancelled,  ///< options.cancel stopped the loop before every item ran
};

/// How parallel_for runs.
struct ParallelOptions {
  /// Worker threads; 0: std::thread::hardware_concurrency(). Never more than there are chunks.
  std::size_t threads = 0;
  /// Consecutive items a worker takes at a time (0 counts as 1): larger chunks cost less
  /// coordination, smaller ones balance uneven items better.
  std::size_t chunk = 1;
  /// Optional: when it becomes true, workers take no further item (the item being run finishes).
  /// Must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
  /// Optional: called on the calling thread every poll_interval_s while the workers run (not
  /// after the last worker has finished, not at all for 0 items). It may read results the
  /// workers publish under its own synchronisation. An exception from it stops the loop and is
  /// rethrown.
  std::function<void()> poll{};
  /// Seconds between calls of poll (at least 1 ms).
  double poll_interval_s = 0.1;
};

/// The number of workers parallel_for uses for `items` items: options.threads (0: the hardware's
/// concurrency), at most one per chunk of items, at least 1. Worker ids are below it.
[[nodiscard]] std::size_t parallel_worker_count(std::size_t items,
                                                const ParallelOptions& options) noexcept;

namespace detail {

/// Runs items [begin, end) of a loop for `worker`; returns how many ran before `stop` said to stop.
using ParallelChunk = std::size_t (*)(void* fn, std::size_t worker, std::size_t begin,
                                      std::size_t end, const std::atomic<bool>& stop,
                                      const std::atomic<bool>* cancel);

/// The thread management behind parallel_for.
[[nodiscard]] ParallelStatus run_parallel(std::size_t items, const ParallelOptions& options,
                                          ParallelChunk chunk, void* fn);

}  // namespace detail

/// Calls `fn(worker, i)` for every i in [0, items), in parallel as described in this file's
/// overview. Returns Completed, or Cancelled (only possible when options.cancel is set); rethrows
/// the first exception of `fn` or `options.poll`. 0 items return Completed at once.
template <typename Fn>
ParallelStatus parallel_for(std::size_t items, const ParallelOptions& options, Fn&& fn) {
  using Body = std::remove_reference_t<Fn>;
  const detail::ParallelChunk chunk = [](void* f, std::size_t worker, std::size_t begin,
                                         std::size_t end, const std::atomic<bool>& stop,
                                         const std::atomic<bool>* cancel) -> std::size_t {
    Body& body = **static_cast<Body**>(f);
    for (std::size_t i = begin; i < end; ++i) {
      if (stop.load(std::memory_order_relaxed) ||
          (cancel != nullptr && cancel->load(std::memory_order_relaxed))) {
        return i - begin;
      }
      body(worker, i);
    }
    return end - begin;
  };
  Body* body = std::addressof(fn);
  return detail::run_parallel(items, options, chunk, static_cast<void*>(&body));
}

}  // namespace reuleaux
