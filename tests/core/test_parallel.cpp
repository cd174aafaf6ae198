// SPDX-License-Identifier: BSD-3-Clause
// The parallel loop: coverage of the items, worker ids, exceptions, cancellation and polling.

#include "reuleaux/core/error.hpp"
#include "reuleaux/core/parallel.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <numeric>
#include <set>
#include <thread>
#include <vector>

namespace reuleaux {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

/// A little real work per item, so that workers overlap.
void spin(std::size_t i) {
  volatile double x = 0.0;
  for (std::size_t k = 0; k < 200 + i % 7; ++k) {
    x = x + static_cast<double>(k);
  }
}

TEST(ParallelFor, VisitsEveryIndexExactlyOnce) {
  for (const std::size_t threads : {1U, 2U, 3U, 8U}) {
    for (const std::size_t chunk : {0U, 1U, 3U, 7U, 100U}) {
      for (const std::size_t items : {1U, 5U, 1000U}) {
        for (const bool poll : {false, true}) {
          std::vector<std::atomic<int>> visits(items);
          ParallelOptions options;
          options.threads = threads;
          options.chunk = chunk;
          if (poll) {
            options.poll = [] {};
            options.poll_interval_s = 0.001;
          }
          const ParallelStatus status =
              parallel_for(items, options, [&](std::size_t, std::size_t i) {
                spin(i);
                visits.at(i).fetch_add(1);
              });
          EXPECT_EQ(status, ParallelStatus::Completed);
          for (std::size_t i = 0; i < items; ++i) {
            ASSERT_EQ(visits[i].load(), 1) << "item " << i << " of " << items << ", " << threads
                                           << " threads, chunk " << chunk << ", poll " << poll;
          }
        }
      }
    }
  }
}

TEST(ParallelFor, WorkerCountFollowsThreadsAndChunks) {
  ParallelOptions options;
  options.threads = 4;
  EXPECT_EQ(parallel_worker_count(0, options), 1U);
  EXPECT_EQ(parallel_worker_count(3, options), 3U);
  EXPECT_EQ(parallel_worker_count(100, options), 4U);
  options.chunk = 4;
  EXPECT_EQ(parallel_worker_count(9, options), 3U);  // chunks of 4, 4 and 1
  EXPECT_EQ(parallel_worker_count(8, options), 2U);
  options.threads = 0;
  const std::size_t hardware = std::max(1U, std::thread::hardware_concurrency());
  EXPECT_EQ(parallel_worker_count(1U << 20, options), hardware);
}

TEST(ParallelFor, OneWorkspacePerWorkerIsNeverShared) {
  constexpr std::size_t kItems = 3000;
  for (const bool poll : {false, true}) {
    ParallelOptions options;
    options.threads = 4;
    options.chunk = 2;
    if (poll) {
      options.poll = [] {};
    }
    const std::size_t workers = parallel_worker_count(kItems, options);
    ASSERT_EQ(workers, 4U);
    // A worker's flag is raised while it runs an item: finding it raised means two threads
    // share the worker id.
    std::vector<std::atomic<bool>> busy(workers);
    std::vector<std::vector<std::size_t>> seen(workers);  // one unsynchronised workspace each
    std::atomic<bool> shared{false};
    std::atomic<bool> out_of_range{false};
    const ParallelStatus status =
        parallel_for(kItems, options, [&](std::size_t worker, std::size_t i) {
          if (worker >= workers) {
            out_of_range = true;
            return;
          }
          if (busy[worker].exchange(true)) {
            shared = true;
          }
          seen[worker].push_back(i);
          spin(i);
          busy[worker] = false;
        });
    EXPECT_EQ(status, ParallelStatus::Completed);
    EXPECT_FALSE(out_of_range);
    EXPECT_FALSE(shared);
    std::vector<std::size_t> all;
    for (const auto& s : seen) {
      all.insert(all.end(), s.begin(), s.end());
    }
    std::sort(all.begin(), all.end());
    std::vector<std::size_t> expected(kItems);
    std::iota(expected.begin(), expected.end(), 0U);
    EXPECT_EQ(all, expected);
  }
}

TEST(ParallelFor, CallingThreadIsWorkerZeroWithoutPoll) {
  const std::thread::id caller = std::this_thread::get_id();
  std::mutex mutex;
  std::set<std::pair<std::size_t, std::thread::id>> pairs;
  ParallelOptions options;
  options.threads = 3;
  const ParallelStatus status = parallel_for(600, options, [&](std::size_t worker, std::size_t i) {
    spin(i);
    const std::lock_guard lock(mutex);
    pairs.emplace(worker, std::this_thread::get_id());
  });
  EXPECT_EQ(status, ParallelStatus::Completed);
  for (const auto& [worker, id] : pairs) {
    EXPECT_EQ(worker == 0, id == caller) << "worker " << worker;
  }
}

TEST(ParallelFor, ExceptionOfAWorkerReachesTheCallerAndStopsTheOthers) {
  constexpr std::size_t kItems = 20000;
  for (const std::size_t threads : {1U, 2U, 4U}) {
    for (const bool poll : {false, true}) {
      std::atomic<std::size_t> ran{0};
      ParallelOptions options;
      options.threads = threads;
      if (poll) {
        options.poll = [] {};
      }
      EXPECT_THAT(
          [&] {
            (void)parallel_for(kItems, options, [&](std::size_t, std::size_t i) {
              if (i == 10) {
                throw Error("item 10 is bad");
              }
              std::this_thread::sleep_for(std::chrono::microseconds(20));
              ran.fetch_add(1);
            });
          },
          ThrowsMessage<Error>(HasSubstr("item 10 is bad")));
      // Without the stop, the others would run every item (taking at least 0.1 s per thread).
      EXPECT_LT(ran.load(), kItems / 4) << threads << " threads, poll " << poll;
    }
  }
}

TEST(ParallelFor, CancellationStopsTheLoop) {
  constexpr std::size_t kItems = 20000;
  for (const std::size_t threads : {1U, 2U, 4U}) {
    std::atomic<bool> cancel{false};
    std::atomic<std::size_t> ran{0};
    ParallelOptions options;
    options.threads = threads;
    options.chunk = 3;
    options.cancel = &cancel;
    const ParallelStatus status = parallel_for(kItems, options, [&](std::size_t, std::size_t i) {
      if (i == 50) {
        cancel = true;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(20));
      ran.fetch_add(1);
    });
    EXPECT_EQ(status, ParallelStatus::Cancelled);
    EXPECT_GT(ran.load(), 0U);
    EXPECT_LT(ran.load(), kItems / 4) << threads << " threads";
  }
  // Cancelled before the start: nothing runs.
  std::atomic<bool> cancel{true};
  ParallelOptions options;
  options.cancel = &cancel;
  std::atomic<std::size_t> ran{0};
  EXPECT_EQ(parallel_for(100, options, [&](std::size_t, std::size_t) { ran.fetch_add(1); }),
            ParallelStatus::Cancelled);
  EXPECT_EQ(ran.load(), 0U);
}

TEST(ParallelFor, CancellingDuringTheLastItemStillCompletes) {
  std::atomic<bool> cancel{false};
  ParallelOptions options;
  options.threads = 1;
  options.cancel = &cancel;
  std::size_t ran = 0;
  EXPECT_EQ(parallel_for(10, options,
                         [&](std::size_t, std::size_t i) {
                           ++ran;
                           cancel = i == 9;
                         }),
            ParallelStatus::Completed);
  EXPECT_EQ(ran, 10U);
}

TEST(ParallelFor, ZeroItemsRunNothing) {
  ParallelOptions options;
  std::size_t polls = 0;
  options.poll = [&] { ++polls; };
  std::size_t calls = 0;
  EXPECT_EQ(parallel_for(0, options, [&](std::size_t, std::size_t) { ++calls; }),
            ParallelStatus::Completed);
  EXPECT_EQ(calls, 0U);
  EXPECT_EQ(polls, 0U);
}

TEST(ParallelFor, PollRunsOnTheCallingThreadWhileWorkersRun) {
  const std::thread::id caller = std::this_thread::get_id();
  for (const std::size_t threads : {1U, 2U}) {
    std::vector<std::thread::id> poll_threads;
    std::atomic<std::size_t> done{0};
    std::vector<std::size_t> done_at_poll;
    std::atomic<bool> item_on_caller{false};
    ParallelOptions options;
    options.threads = threads;
    options.poll_interval_s = 0.005;
    options.poll = [&] {
      poll_threads.push_back(std::this_thread::get_id());
      done_at_poll.push_back(done.load());
    };
    constexpr std::size_t kItems = 40;
    const ParallelStatus status = parallel_for(kItems, options, [&](std::size_t, std::size_t) {
      if (std::this_thread::get_id() == caller) {
        item_on_caller = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(3));
      done.fetch_add(1);
    });
    EXPECT_EQ(status, ParallelStatus::Completed);
    EXPECT_FALSE(item_on_caller);
    // About 120 ms / threads of work, polled every 5 ms.
    ASSERT_GE(poll_threads.size(), 3U);
    for (const std::thread::id id : poll_threads) {
      EXPECT_EQ(id, caller);
    }
    // Polls happen while the work goes on, not after it.
    EXPECT_LT(done_at_poll.front(), kItems);
    EXPECT_TRUE(std::is_sorted(done_at_poll.begin(), done_at_poll.end()));
  }
}

TEST(ParallelFor, ExceptionOfThePollStopsTheWorkers) {
  constexpr std::size_t kItems = 2000;
  std::atomic<std::size_t> ran{0};
  std::size_t polls = 0;
  ParallelOptions options;
  options.threads = 2;
  options.poll_interval_s = 0.002;
  options.poll = [&] {
    if (++polls == 2) {
      throw Error("checkpoint failed");
    }
  };
  EXPECT_THAT(
      [&] {
        (void)parallel_for(kItems, options, [&](std::size_t, std::size_t) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
          ran.fetch_add(1);
        });
      },
      ThrowsMessage<Error>(HasSubstr("checkpoint failed")));
  EXPECT_EQ(polls, 2U);  // not called again after it threw
  EXPECT_LT(ran.load(), kItems / 2);
}

}  // namespace
}  // namespace reuleaux
