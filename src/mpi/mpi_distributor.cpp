// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/mpi/mpi_distributor.hpp"

#include "reuleaux/core/error.hpp"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace reuleaux::mpi {
namespace {

// Message tags. Requests and the end of a rank's work carry no data.
constexpr int kTagRequest = 1;  // worker rank -> root: uint64 k, up to k chunks please
constexpr int kTagChunk = 2;    // root -> worker rank: int64 chunk indices, fewer than k at the end
// worker rank -> root: an encoded chunk result, then the chunk's index (uint64; at the end, so
// that the root takes it off without moving the result)
constexpr int kTagResult = 3;
constexpr int kTagDone = 4;                 // worker rank -> root: this rank's workers have stopped
constexpr std::uint64_t kMostAsked = 1024;  // chunks one request may ask for

/// Waits with growing sleeps (20 us to 1 ms): quick answers for quick replies, little CPU spent on
/// long waits (the root's service thread wakes at most 1000 times a second when idle).
class Backoff {
 public:
  void wait() {
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us_));
    delay_us_ = std::min(delay_us_ * 2, 1000);
  }
  void reset() noexcept { delay_us_ = 20; }

 private:
  int delay_us_ = 20;
};

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) {
    throw Error(std::string("MPI call failed: ") + what + " (code " + std::to_string(code) + ")");
  }
}

std::vector<std::string> split_items(const std::string& s) {
  std::vector<std::string> items;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, ';');) {
    items.push_back(item);
  }
  return items;
}

/// The first item of `mine` that differs from `root`'s, as "x=1 (rank 0: x=2)"; empty when the
/// same.
std::string first_difference(const std::string& mine, const std::string& root) {
  if (mine == root) {
    return {};
  }
  const std::vector<std::string> a = split_items(mine);
  const std::vector<std::string> b = split_items(root);
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    const std::string x = i < a.size() ? a[i] : "(nothing)";
    const std::string y = i < b.size() ? b[i] : "(nothing)";
    if (x != y) {
      return x + " (rank 0: " + y + ")";
    }
  }
  return "the build description";
}

}  // namespace

struct MpiWorkDistributor::Impl {
  const MpiSession& session;
  std::mutex mpi;  // every MPI call of this process, one at a time

  // What agree() found.
  bool refused = false;  // another rank's build differs: no work here

  // Root: the chunks not yet handed out, in order, and where results go.
  std::mutex queue_mutex;
  std::vector<std::size_t> queue;
  std::size_t queue_next = 0;
  std::size_t chunk_limit = 0;  // above every chunk of the queue
  Receive receive;

  // Root: the service thread serving the other ranks.
  std::thread service;
  std::atomic<bool> stop{false};
  std::mutex state_mutex;
  std::condition_variable state_changed;
  bool service_done = false;
  std::exception_ptr service_error;

  // Other ranks: the chunks received and not yet taken, and the one request in flight. A rank
  // keeps as many chunks in hand as it has worker threads, asking for more while they compute,
  // so that no thread waits for the root's answer.
  std::mutex local;
  std::deque<std::size_t> ready;
  std::size_t keep = 1;
  bool in_flight = false;
  bool exhausted = false;  // the root answered with fewer chunks than asked: none is left
  std::uint64_t asked = 0;
  std::vector<std::int64_t> reply;
  MPI_Request reply_request = MPI_REQUEST_NULL;

  std::atomic<std::uint64_t> messages{0};
  std::atomic<std::uint64_t> result_bytes{0};
  std::atomic<std::uint64_t> chunks_remote{0};

  explicit Impl(const MpiSession& s) : session(s) {}

  [[nodiscard]] bool root() const noexcept { return session.rank() == 0; }

  std::optional<std::size_t> pop() {
    const std::lock_guard lock(queue_mutex);
    if (queue_next == queue.size()) {
      return std::nullopt;
    }
    return queue[queue_next++];
  }

  /// Completes `request` with the MPI mutex held only while testing. Sleeping in between suits
  /// small messages; a large one moves only while both sides call MPI, so `spin` keeps testing.
  void wait_for(MPI_Request& request, const char* what, bool spin = false) {
    Backoff backoff;
    for (;;) {
      int flag = 0;
      {
        const std::lock_guard lock(mpi);
        check(MPI_Test(&request, &flag, MPI_STATUS_IGNORE), what);
      }
      if (flag != 0) {
        return;
      }
      if (spin) {
        std::this_thread::yield();
      } else {
        backoff.wait();
      }
    }
  }

  void send(const void* data, int count, int dest, int tag, const char* what, bool spin = false) {
    MPI_Request request = MPI_REQUEST_NULL;
    {
      const std::lock_guard lock(mpi);
      check(MPI_Isend(data, count, MPI_BYTE, dest, tag, MPI_COMM_WORLD, &request), what);
    }
    wait_for(request, what, spin);
    messages.fetch_add(1, std::memory_order_relaxed);
  }

  /// The root's service loop: answers requests and takes results until every other rank has
  /// said it is done (a rank says so only after all its results, so none is missed).
  void serve() {
    const int others = session.size() - 1;
    int done = 0;
    Backoff backoff;
    std::vector<unsigned char> bytes;
    while (done < others && !stop.load()) {
      int flag = 0;
      MPI_Status status;
      {
        const std::lock_guard lock(mpi);
        check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status),
              "MPI_Iprobe");
      }
      if (flag == 0) {
        backoff.wait();
        continue;
      }
      backoff.reset();
      messages.fetch_add(1, std::memory_order_relaxed);
      const int source = status.MPI_SOURCE;
      if (status.MPI_TAG == kTagRequest) {
        std::uint64_t wanted = 0;
        {
          const std::lock_guard lock(mpi);
          check(MPI_Recv(&wanted, sizeof(wanted), MPI_BYTE, source, kTagRequest, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE),
                "MPI_Recv (request)");
        }
        std::vector<std::int64_t> chunks;
        for (std::uint64_t k = 0; k < std::min(wanted, kMostAsked); ++k) {
          const std::optional<std::size_t> c = pop();
          if (!c) {
            break;
          }
          chunks.push_back(static_cast<std::int64_t>(*c));
        }
        send(chunks.data(), static_cast<int>(chunks.size() * sizeof(std::int64_t)), source,
             kTagChunk, "MPI_Isend (chunks)");
      } else if (status.MPI_TAG == kTagResult) {
        int count = 0;
        {
          const std::lock_guard lock(mpi);
          check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
          bytes.resize(static_cast<std::size_t>(count));
          check(MPI_Recv(bytes.data(), count, MPI_BYTE, source, kTagResult, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE),
                "MPI_Recv (result)");
        }
        result_bytes.fetch_add(static_cast<std::uint64_t>(count), std::memory_order_relaxed);
        chunks_remote.fetch_add(1, std::memory_order_relaxed);
        const std::string from = "rank " + std::to_string(source);
        std::uint64_t chunk = 0;
        if (bytes.size() < sizeof(chunk)) {
          throw Error("a chunk result from " + from + " has " + std::to_string(bytes.size()) +
                      " bytes, too few for its chunk index");
        }
        std::memcpy(&chunk, bytes.data() + bytes.size() - sizeof(chunk), sizeof(chunk));
        if (chunk >= chunk_limit) {
          throw Error("a chunk result from " + from + " names chunk " + std::to_string(chunk) +
                      ", which was not handed out");
        }
        bytes.resize(bytes.size() - sizeof(chunk));
        receive(static_cast<std::size_t>(chunk), std::move(bytes), from);
        bytes = {};
      } else if (status.MPI_TAG == kTagDone) {
        const std::lock_guard lock(mpi);
        check(MPI_Recv(nullptr, 0, MPI_BYTE, source, kTagDone, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "MPI_Recv (done)");
        ++done;
      } else {
        throw Error("unexpected MPI message with tag " + std::to_string(status.MPI_TAG) +
                    " from rank " + std::to_string(source));
      }
    }
  }

  /// Asks the root for chunks up to `keep` in hand (with `local` held, none in flight).
  void ask() {
    asked = std::min<std::uint64_t>(keep > ready.size() ? keep - ready.size() : 1, kMostAsked);
    reply.assign(asked, 0);
    {
      const std::lock_guard lock(mpi);
      check(MPI_Irecv(reply.data(), static_cast<int>(asked * sizeof(std::int64_t)), MPI_BYTE, 0,
                      kTagChunk, MPI_COMM_WORLD, &reply_request),
            "MPI_Irecv (chunks)");
    }
    send(&asked, sizeof(asked), 0, kTagRequest, "MPI_Isend (request)");
    in_flight = true;
  }

  /// Takes the answer to the request in flight when it has come (waiting for it when `wait`),
  /// with `local` held.
  void take_answer(bool wait) {
    MPI_Status status;
    int flag = 0;
    Backoff backoff;
    for (;;) {
      {
        const std::lock_guard lock(mpi);
        check(MPI_Test(&reply_request, &flag, &status), "MPI_Test (chunks)");
      }
      if (flag != 0 || !wait) {
        break;
      }
      backoff.wait();
    }
    if (flag == 0) {
      return;
    }
    int bytes = 0;
    {
      const std::lock_guard lock(mpi);
      check(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count (chunks)");
    }
    const auto n = static_cast<std::size_t>(bytes) / sizeof(std::int64_t);
    messages.fetch_add(1, std::memory_order_relaxed);
    for (std::size_t k = 0; k < n; ++k) {
      ready.push_back(static_cast<std::size_t>(reply[k]));
    }
    exhausted = n < asked;
    in_flight = false;
  }

  void run_service() {
    try {
      serve();
    } catch (...) {
      const std::lock_guard lock(state_mutex);
      service_error = std::current_exception();
    }
    {
      const std::lock_guard lock(state_mutex);
      service_done = true;
    }
    state_changed.notify_all();
  }

  void rethrow_service_error() {
    const std::lock_guard lock(state_mutex);
    if (service_error) {
      std::rethrow_exception(service_error);
    }
  }
};

MpiWorkDistributor::MpiWorkDistributor(const MpiSession& session)
    : impl_(std::make_unique<Impl>(session)) {}

MpiWorkDistributor::~MpiWorkDistributor() {
  if (impl_->service.joinable()) {
    impl_->stop = true;
    impl_->service.join();
  }
}

bool MpiWorkDistributor::is_root() const noexcept { return impl_->root(); }

pipeline::ProcessLayout MpiWorkDistributor::agree(const std::string& build, std::size_t threads) {
  Impl& d = *impl_;
  const std::lock_guard lock(d.mpi);
  const int size = d.session.size();
  const int rank = d.session.rank();
  pipeline::ProcessLayout layout;
  layout.ranks = static_cast<std::size_t>(size);
  std::vector<std::uint64_t> all_threads(static_cast<std::size_t>(size));
  const std::uint64_t mine = threads;
  check(MPI_Allgather(&mine, 1, MPI_UINT64_T, all_threads.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD),
        "MPI_Allgather (threads)");
  layout.threads.assign(all_threads.begin(), all_threads.end());

  // The root's description to every rank; each compares it with its own.
  std::uint64_t length = build.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast (length)");
  std::string root_build = rank == 0 ? build : std::string(length, '\0');
  check(MPI_Bcast(root_build.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Bcast (build)");
  const std::string difference = first_difference(build, root_build);

  // The differences to the root, which alone reports them.
  const int my_length = static_cast<int>(difference.size());
  std::vector<int> lengths(static_cast<std::size_t>(size));
  check(MPI_Gather(&my_length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD),
        "MPI_Gather (lengths)");
  std::vector<int> offsets(static_cast<std::size_t>(size), 0);
  int total = 0;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    offsets[r] = total;
    total += lengths[r];
  }
  std::string texts(static_cast<std::size_t>(rank == 0 ? total : 0), '\0');
  check(MPI_Gatherv(difference.data(), my_length, MPI_CHAR, texts.data(), lengths.data(),
                    offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Gatherv (differences)");
  int refused = rank == 0 && total > 0 ? 1 : 0;
  check(MPI_Bcast(&refused, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast (verdict)");
  d.refused = refused != 0;
  d.keep = std::max<std::size_t>(threads, 1);
  if (rank == 0 && d.refused) {
    std::string message = "the ranks were given different jobs:";
    for (std::size_t r = 0; r < lengths.size(); ++r) {
      if (lengths[r] > 0) {
        message += " rank " + std::to_string(r) + " has " +
                   texts.substr(static_cast<std::size_t>(offsets[r]),
                                static_cast<std::size_t>(lengths[r])) +
                   ";";
      }
    }
    message.back() = '.';
    throw Error(message + " Give every rank the same robot files and options.");
  }
  return layout;
}

void MpiWorkDistributor::begin(std::span<const std::size_t> pending, Receive receive) {
  Impl& d = *impl_;
  if (!d.root()) {
    return;
  }
  d.queue.assign(pending.begin(), pending.end());
  d.queue_next = 0;
  d.chunk_limit = d.queue.empty() ? 0 : *std::max_element(d.queue.begin(), d.queue.end()) + 1;
  d.receive = std::move(receive);
  if (d.session.size() > 1) {
    d.service = std::thread([&d] { d.run_service(); });
  } else {
    d.service_done = true;
  }
}

std::optional<std::size_t> MpiWorkDistributor::next() {
  Impl& d = *impl_;
  if (d.root()) {
    d.rethrow_service_error();
    return d.pop();
  }
  if (d.refused) {
    return std::nullopt;
  }
  const std::lock_guard lock(d.local);
  for (;;) {
    if (d.in_flight) {
      d.take_answer(d.ready.empty());
    }
    if (!d.ready.empty()) {
      const std::size_t c = d.ready.front();
      d.ready.pop_front();
      // Ask for the next ones while this one is computed.
      if (!d.in_flight && !d.exhausted && d.ready.size() < d.keep) {
        d.ask();
      }
      return c;
    }
    if (d.exhausted) {
      return std::nullopt;
    }
    if (!d.in_flight) {
      d.ask();
    }
  }
}

void MpiWorkDistributor::send(std::size_t chunk, ChunkBytes&& bytes) {
  Impl& d = *impl_;
  const auto index = static_cast<std::uint64_t>(chunk);
  ChunkBytes message = std::move(bytes);
  message.resize(message.size() + sizeof(index));
  std::memcpy(message.data() + message.size() - sizeof(index), &index, sizeof(index));
  if (message.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw Error("chunk " + std::to_string(chunk) + "'s result has " +
                std::to_string(message.size()) +
                " bytes, too many for one MPI message; use smaller chunks (map create: --chunk)");
  }
  // The root receives as soon as it sees the message; both sides then keep MPI moving.
  d.send(message.data(), static_cast<int>(message.size()), 0, kTagResult, "MPI_Isend (result)",
         true);
  d.result_bytes.fetch_add(message.size(), std::memory_order_relaxed);
  d.chunks_remote.fetch_add(1, std::memory_order_relaxed);
}

void MpiWorkDistributor::finish(const std::function<void()>& poll, double interval_s) {
  Impl& d = *impl_;
  if (!d.root()) {
    if (!d.refused) {
      d.send(nullptr, 0, 0, kTagDone, "MPI_Isend (done)");
    }
    return;
  }
  const auto interval = std::chrono::duration<double>(std::max(interval_s, 0.001));
  for (;;) {
    {
      std::unique_lock lock(d.state_mutex);
      if (d.state_changed.wait_for(lock, interval, [&d] { return d.service_done; })) {
        break;
      }
    }
    if (poll) {
      poll();
    }
  }
  if (d.service.joinable()) {
    d.service.join();
  }
  d.rethrow_service_error();
}

MpiTraffic MpiWorkDistributor::traffic() const noexcept {
  return {impl_->messages.load(), impl_->result_bytes.load(), impl_->chunks_remote.load()};
}

}  // namespace reuleaux::mpi
