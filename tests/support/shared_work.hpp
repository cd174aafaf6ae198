// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Jobs shared by several "processes" in one test: threads, each with its own distributor,
// exchanging chunks and encoded results through memory as the ranks of an MPI job do through
// messages. Process 0 is the root. A process that holds a chunk gets another only once every
// other process holds one (or has stopped), so that each process computes part of the job.

#include "reuleaux/core/error.hpp"
#include "reuleaux/pipeline/work_distributor.hpp"

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace reuleaux::test {

/// What the processes of one job share.
struct SharedWork {
  explicit SharedWork(std::size_t n)
      : processes(n), jobs(n), threads(n, 0), taken(n, 0), stopped(n, 0) {}

  std::size_t processes;
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::string> jobs;     // each process's job description
  std::vector<std::size_t> threads;  // each process's worker threads
  std::size_t arrived = 0;           // processes past agree() (or failed)
  std::vector<std::size_t> queue;    // the root's pending chunks
  std::size_t next = 0;
  bool begun = false;  // the root has begun (or failed): the queue is final
  ChunkDistributor::Receive receive;
  std::vector<std::size_t> taken;     // chunks handed to each process
  std::vector<std::uint8_t> stopped;  // 1 for a process whose workers have stopped (or failed)
  std::size_t finished = 0;           // other processes stopped
  std::size_t bytes_sent = 0;

  /// True when process `p` may take a chunk: its first, or every other process has one.
  [[nodiscard]] bool may_take(std::size_t p) const {
    if (taken[p] == 0 && p != 0) {
      return true;
    }
    for (std::size_t q = 1; q < processes; ++q) {
      if (q != p && taken[q] == 0 && stopped[q] == 0) {
        return false;
      }
    }
    return true;
  }
};

class InMemoryDistributor final : public pipeline::WorkDistributor {
 public:
  InMemoryDistributor(SharedWork& work, std::size_t process) : w_(work), p_(process) {}

  [[nodiscard]] bool is_root() const noexcept override { return p_ == 0; }

  pipeline::ProcessLayout agree(const std::string& job, std::size_t threads) override {
    std::unique_lock lock(w_.mutex);
    w_.jobs[p_] = job;
    w_.threads[p_] = threads;
    ++w_.arrived;
    w_.changed.notify_all();
    w_.changed.wait(lock, [&] { return w_.arrived >= w_.processes; });
    if (p_ == 0) {
      for (std::size_t q = 1; q < w_.processes; ++q) {
        if (w_.jobs[q] != w_.jobs[0]) {
          throw Error("process " + std::to_string(q) + " was given another job: " + w_.jobs[q]);
        }
      }
    }
    return {w_.processes, w_.threads};
  }

  void begin(std::span<const std::size_t> pending, Receive receive) override {
    std::unique_lock lock(w_.mutex);
    if (p_ == 0) {
      w_.queue.assign(pending.begin(), pending.end());
      w_.receive = std::move(receive);
      w_.begun = true;
      w_.changed.notify_all();
    } else {
      w_.changed.wait(lock, [&] { return w_.begun; });
    }
  }

  std::optional<std::size_t> next() override {
    std::unique_lock lock(w_.mutex);
    w_.changed.wait(lock, [&] { return w_.may_take(p_) || w_.next == w_.queue.size(); });
    if (w_.next == w_.queue.size()) {
      return std::nullopt;
    }
    ++w_.taken[p_];
    w_.changed.notify_all();
    return w_.queue[w_.next++];
  }

  void send(std::size_t chunk, ChunkBytes&& bytes) override {
    if (p_ == 0) {
      throw Error("the root sent a result");
    }
    {
      const std::lock_guard lock(w_.mutex);
      w_.bytes_sent += bytes.size();
    }
    w_.receive(chunk, std::move(bytes), "process " + std::to_string(p_));
  }

  void finish(const std::function<void()>& poll, double interval_s) override {
    std::unique_lock lock(w_.mutex);
    if (p_ != 0) {
      w_.stopped[p_] = 1;
      ++w_.finished;
      w_.changed.notify_all();
      return;
    }
    while (!w_.changed.wait_for(lock, std::chrono::duration<double>(interval_s),
                                [&] { return w_.finished == w_.processes - 1; })) {
      if (poll) {
        lock.unlock();
        poll();
        lock.lock();
      }
    }
  }

  /// After an error in this process: lets the others go on without it.
  void abandon(bool agreed) {
    const std::lock_guard lock(w_.mutex);
    if (!agreed) {
      ++w_.arrived;
    }
    if (p_ == 0) {
      w_.begun = true;  // with whatever queue there is: the others run out of chunks
      w_.next = w_.queue.size();
    } else if (w_.stopped[p_] == 0) {
      w_.stopped[p_] = 1;
      ++w_.finished;
    }
    w_.changed.notify_all();
  }

 private:
  SharedWork& w_;
  std::size_t p_;
};

/// What run_shared returns: each process's result (nothing for a process that failed), the chunks
/// each computed, and the bytes the other processes sent.
template <typename R>
struct SharedRun {
  std::vector<std::optional<R>> results;
  std::vector<std::size_t> chunks_taken;
  std::size_t bytes_sent = 0;
};

/// Runs `fn(distributor)` as each of `processes` processes of one job (process 0 on the calling
/// thread) and returns their results; rethrows the first error (the root's first).
template <typename Fn>
auto run_shared(std::size_t processes, Fn&& fn)
    -> SharedRun<decltype(fn(std::declval<pipeline::WorkDistributor&>()))> {
  using R = decltype(fn(std::declval<pipeline::WorkDistributor&>()));
  SharedWork work(processes);
  std::vector<std::unique_ptr<InMemoryDistributor>> distributors;
  for (std::size_t p = 0; p < processes; ++p) {
    distributors.push_back(std::make_unique<InMemoryDistributor>(work, p));
  }
  SharedRun<R> run;
  run.results.resize(processes);
  std::vector<std::exception_ptr> errors(processes);
  const auto run_process = [&](std::size_t p) {
    try {
      run.results[p].emplace(fn(*distributors[p]));
    } catch (...) {
      errors[p] = std::current_exception();
      bool agreed = false;
      {
        const std::lock_guard lock(work.mutex);
        agreed = !work.jobs[p].empty();
      }
      distributors[p]->abandon(agreed);
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t p = 1; p < processes; ++p) {
    threads.emplace_back(run_process, p);
  }
  run_process(0);
  for (std::thread& t : threads) {
    t.join();
  }
  for (const std::exception_ptr& e : errors) {
    if (e) {
      std::rethrow_exception(e);
    }
  }
  run.chunks_taken = work.taken;
  run.bytes_sent = work.bytes_sent;
  return run;
}

}  // namespace reuleaux::test
