// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// Work shared by several processes (e.g. the ranks of an MPI job): the items [0, n) of a job cut
/// into chunks, handed out to the worker threads of every process on request, and each chunk's
/// result gathered, as bytes, on one process, the root, which combines them. The same mechanism
/// serves every shared job (map builds, map evaluations, collision analyses): only the result
/// of a chunk and its encoding differ, and run_chunks() drives both sides.
///
/// The processes are symmetric except for the root: it holds the job's results, and its own
/// workers' results are stored as they are (never encoded). Results gathered by chunk index and
/// combined on the root do not depend on which process computed which chunk, so a job is
/// deterministic for any number of processes and threads when its chunks are. An implementation
/// over MPI lives in its own layer (reuleaux/mpi).

#include "reuleaux/core/parallel.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace reuleaux {

/// A chunk's result as it travels between processes.
using ChunkBytes = std::vector<unsigned char>;

/// Hands out the chunks of one job to the processes sharing it and gathers their results on the
/// root. One per process and job; next() and send() are called concurrently by the worker threads.
class ChunkDistributor {
 public:
  /// On the root: takes the result of chunk `chunk` that the process named `from` (e.g. "rank 2")
  /// computed and sent as `bytes`. May be called concurrently with the root's own workers.
  using Receive =
      std::function<void(std::size_t chunk, ChunkBytes&& bytes, const std::string& from)>;

  ChunkDistributor() = default;
  ChunkDistributor(const ChunkDistributor&) = delete;
  ChunkDistributor& operator=(const ChunkDistributor&) = delete;
  ChunkDistributor(ChunkDistributor&&) = delete;
  ChunkDistributor& operator=(ChunkDistributor&&) = delete;
  virtual ~ChunkDistributor() = default;

  /// True on the process that holds the results (and writes the files).
  [[nodiscard]] virtual bool is_root() const noexcept = 0;
  /// Called once before the workers start. On the root, `pending` lists the chunks still to
  /// compute (in the order they are handed out) and `receive` takes each chunk another process
  /// computed; the other processes receive their chunks from the root and ignore both.
  virtual void begin(std::span<const std::size_t> pending, Receive receive) = 0;
  /// The next chunk this process computes; nothing when all chunks have been handed out. May
  /// block for a reply from the root. Thread-safe. Throws reuleaux::Error on a failed exchange.
  [[nodiscard]] virtual std::optional<std::size_t> next() = 0;
  /// Sends the encoded result of a chunk this process got from next() to the root; never called
  /// on the root (its results stay where they are). Thread-safe. Throws reuleaux::Error when the
  /// result cannot be sent.
  virtual void send(std::size_t chunk, ChunkBytes&& bytes) = 0;
  /// Called once after this process's workers have stopped: returns when the job is done
  /// everywhere (on the root: every result received), calling `poll` about every `interval_s`
  /// seconds while it waits. An exception from `poll` or from the root's `receive` is passed on.
  virtual void finish(const std::function<void()>& poll, double interval_s) = 0;
};

/// How the result of one kind of chunk travels: encoded where it was computed, decoded on the
/// root. `decode` throws reuleaux::Error naming `from` when the bytes are not a well-formed result
/// of chunk `chunk`.
template <typename Result>
struct ChunkCodec {
  std::function<ChunkBytes(std::size_t chunk, const Result& result)> encode;
  std::function<Result(std::size_t chunk, const ChunkBytes& bytes, const std::string& from)> decode;
};

/// The items run_chunks() gives parallel_for: the pending chunks alone, or with a distributor one
/// request per chunk of the job (`chunk_count`). Sizes per-worker state (parallel_worker_count).
[[nodiscard]] inline std::size_t chunk_loop_items(std::size_t pending, std::size_t chunk_count,
                                                  const ChunkDistributor* distributor) noexcept {
  return distributor != nullptr ? chunk_count : pending;
}

/// Computes the chunks of a job with parallel_for(`loop`) and stores their results on the root.
///
/// - `compute(worker, chunk, result)` fills `result` for one chunk and returns false when it
///   stopped midway (e.g. cancelled), which leaves the chunk out; `worker` is parallel_for's.
/// - `store(chunk, result)` keeps a finished result on the root (thread-safe: it is called by
///   the root's workers and, for chunks of other processes, by the distributor's thread).
/// - Without `distributor`, every chunk of `pending` is computed here. With one, this process
///   computes the chunks it hands out (the job has `chunk_count` of them; on the root, `pending`
///   lists those still to do), the other processes send theirs to the root through `codec`, and
///   the call returns once the job is done everywhere, with loop.poll called on the calling thread
///   while it waits.
///
/// The first exception of `compute`, `store`, the codec or the distributor is rethrown.
template <typename Result, typename Compute, typename Store>
void run_chunks(std::span<const std::size_t> pending, std::size_t chunk_count,
                const ParallelOptions& loop, ChunkDistributor* distributor,
                const ChunkCodec<Result>& codec, Compute&& compute, Store&& store) {
  if (distributor == nullptr) {
    parallel_for(pending.size(), loop, [&](std::size_t worker, std::size_t i) {
      Result result{};
      if (compute(worker, pending[i], result)) {
        store(pending[i], std::move(result));
      }
    });
    return;
  }
  ChunkDistributor& d = *distributor;
  const bool root = d.is_root();
  d.begin(pending, [&](std::size_t chunk, ChunkBytes&& bytes, const std::string& from) {
    store(chunk, codec.decode(chunk, bytes, from));
  });
  // No process computes more chunks than the job has: each item asks for one, and the items left
  // once the chunks run out return at once.
  parallel_for(chunk_count, loop, [&](std::size_t worker, std::size_t) {
    const std::optional<std::size_t> chunk = d.next();
    if (!chunk) {
      return;
    }
    Result result{};
    if (!compute(worker, *chunk, result)) {
      return;
    }
    if (root) {
      store(*chunk, std::move(result));
    } else {
      d.send(*chunk, codec.encode(*chunk, result));
    }
  });
  d.finish(loop.poll, loop.poll_interval_s);
}

}  // namespace reuleaux
