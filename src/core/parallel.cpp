// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace reuleaux {

std::size_t parallel_worker_count(std::size_t items, const ParallelOptions& options) noexcept {
  const std::size_t chunk = std::max<std::size_t>(1, options.chunk);
  const std::size_t chunks = items / chunk + (items % chunk != 0 ? 1 : 0);
  const std::size_t threads = options.threads != 0
                                  ? options.threads
                                  : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  return std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(chunks, 1));
}

namespace detail {
namespace {

/// What the workers of one loop share.
class Loop {
 public:
  Loop(std::size_t items, const ParallelOptions& options, ParallelChunk chunk, void* fn) noexcept
      : items_(items),
        chunk_size_(std::max<std::size_t>(1, options.chunk)),
        cancel_(options.cancel),
        chunk_(chunk),
        fn_(fn) {}

  /// Runs chunks as `worker` until none is left or the loop stops; records an exception.
  void work(std::size_t worker) noexcept {
    try {
      while (!stopping()) {
        const std::size_t begin = next_.fetch_add(chunk_size_, std::memory_order_relaxed);
        if (begin >= items_) {
          break;
        }
        const std::size_t end = std::min(items_, begin + chunk_size_);
        const std::size_t ran = chunk_(fn_, worker, begin, end, stop_, cancel_);
        done_.fetch_add(ran, std::memory_order_relaxed);
        if (ran != end - begin) {
          break;
        }
      }
    } catch (...) {
      fail(std::current_exception());
    }
  }

  /// Keeps the first exception and tells every worker to stop.
  void fail(std::exception_ptr error) noexcept {
    {
      const std::lock_guard lock(mutex_);
      if (!error_) {
        error_ = std::move(error);
      }
    }
    stop_.store(true, std::memory_order_relaxed);
  }

  /// Called by each worker thread when it has stopped working.
  void finished() noexcept {
    {
      const std::lock_guard lock(mutex_);
      ++finished_;
    }
    wake_.notify_all();
  }

  /// Waits until `threads` workers have finished or `timeout` has passed; true when finished.
  bool wait_finished(std::size_t threads, std::chrono::duration<double> timeout) {
    std::unique_lock lock(mutex_);
    return wake_.wait_for(lock, timeout, [&] { return finished_ == threads; });
  }

  /// After every worker has stopped: rethrows the recorded exception, or tells how it ended.
  ParallelStatus result() {
    if (error_) {
      std::rethrow_exception(error_);
    }
    return done_.load() == items_ ? ParallelStatus::Completed : ParallelStatus::Cancelled;
  }

 private:
  [[nodiscard]] bool stopping() const noexcept {
    return stop_.load(std::memory_order_relaxed) ||
           (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed));
  }

  const std::size_t items_;
  const std::size_t chunk_size_;
  const std::atomic<bool>* const cancel_;
  const ParallelChunk chunk_;
  void* const fn_;
  std::atomic<std::size_t> next_{0};
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::size_t finished_ = 0;  // guarded by mutex_
  std::exception_ptr error_;  // guarded by mutex_ until the workers are joined
};

}  // namespace

ParallelStatus run_parallel(std::size_t items, const ParallelOptions& options, ParallelChunk chunk,
                            void* fn) {
  if (items == 0) {
    return ParallelStatus::Completed;
  }
  const std::size_t workers = parallel_worker_count(items, options);
  Loop loop(items, options, chunk, fn);
  const bool coordinate = static_cast<bool>(options.poll);
  if (workers == 1 && !coordinate) {
    loop.work(0);
    return loop.result();
  }
  {
    std::vector<std::jthread> threads;  // declared after `loop`, so joined before it goes away
    // Without poll the calling thread is worker 0 and starts the others; with poll it starts
    // them all and coordinates.
    const std::size_t first = coordinate ? 0 : 1;
    try {
      threads.reserve(workers - first);
      for (std::size_t w = first; w < workers; ++w) {
        threads.emplace_back([&loop, w] {
          loop.work(w);
          loop.finished();
        });
      }
    } catch (...) {
      loop.fail(std::current_exception());  // could not start a thread: stop the others
    }
    const std::size_t started = threads.size();
    if (coordinate) {
      const double interval = std::clamp(
          std::isnan(options.poll_interval_s) ? 0.0 : options.poll_interval_s, 0.001, 86400.0);
      bool polling = true;
      while (!loop.wait_finished(started, std::chrono::duration<double>(interval))) {
        if (!polling) {
          continue;
        }
        try {
          options.poll();
        } catch (...) {
          loop.fail(std::current_exception());
          polling = false;
        }
      }
    } else {
      loop.work(0);
    }
    threads.clear();  // joins
  }
  return loop.result();
}

}  // namespace detail
}  // namespace reuleaux
