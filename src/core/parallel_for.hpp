// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// A small parallel loop used by the placement code: items are handed out in chunks through an
// atomic counter; each worker gets its own id so that callers can keep one scratch workspace per
// worker. Results must be written by item index, so they do not depend on the thread count. The
// first exception thrown by a worker is rethrown on the calling thread.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace reuleaux::detail {

/// Workers to use for `items` items when `threads` are asked for (0 = hardware concurrency).
[[nodiscard]] inline std::size_t worker_count(std::size_t threads, std::size_t items) noexcept {
  std::size_t n =
      threads == 0 ? std::max<std::size_t>(1, std::thread::hardware_concurrency()) : threads;
  return std::max<std::size_t>(1, std::min(n, items));
}

/// Calls fn(worker, i) for every i in [0, items) on `workers` threads (the calling thread is
/// worker 0). `chunk` items are taken at a time.
template <typename Fn>
void parallel_for(std::size_t items, std::size_t workers, std::size_t chunk, Fn&& fn) {
  chunk = std::max<std::size_t>(1, chunk);
  if (workers <= 1 || items <= chunk) {
    for (std::size_t i = 0; i < items; ++i) {
      fn(std::size_t{0}, i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](std::size_t worker) {
    try {
      while (true) {
        const std::size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
        if (begin >= items) {
          return;
        }
        const std::size_t end = std::min(items, begin + chunk);
        for (std::size_t i = begin; i < end; ++i) {
          fn(worker, i);
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) {
        error = std::current_exception();
      }
      next.store(items, std::memory_order_relaxed);
    }
  };
  std::vector<std::jthread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) {
    pool.emplace_back(work, w);
  }
  work(0);
  pool.clear();  // joins
  if (error) {
    std::rethrow_exception(error);
  }
}

}  // namespace reuleaux::detail
