// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// How a build's chunks reach its worker threads when several processes share the build: an
/// interface run_build calls for the next chunk to compute and to hand in each result, in place
/// of its own list of pending chunks. The processes are symmetric except for one, the root, which
/// holds the build state: every result ends up there, stored through the `store` function it was
/// given. An implementation over MPI lives in its own layer (reuleaux/mpi).

#include "reuleaux/core/map_build.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <span>

namespace reuleaux {

/// Hands out the chunks of one build to the processes sharing it and gathers their results on the
/// root. One per process; next() and deliver() are called concurrently by the worker threads.
class ChunkDistributor {
 public:
  /// Puts a finished chunk into the root's build state; thread-safe.
  using Store = std::function<void(std::size_t chunk, ChunkResult&& result)>;

  ChunkDistributor() = default;
  ChunkDistributor(const ChunkDistributor&) = delete;
  ChunkDistributor& operator=(const ChunkDistributor&) = delete;
  ChunkDistributor(ChunkDistributor&&) = delete;
  ChunkDistributor& operator=(ChunkDistributor&&) = delete;
  virtual ~ChunkDistributor() = default;

  /// Called once before the workers start. On the root, `pending` lists the chunks still to
  /// compute (in the order they are handed out) and `store` keeps each finished chunk, whichever
  /// process computed it; the other processes receive their chunks from the root and ignore both.
  virtual void begin(std::span<const std::size_t> pending, Store store) = 0;
  /// The next chunk this process computes; nothing when all chunks have been handed out. May
  /// block for a reply from the root. Thread-safe. Throws reuleaux::Error on a failed exchange.
  [[nodiscard]] virtual std::optional<std::size_t> next() = 0;
  /// The result of a chunk this process got from next(): stored on the root, sent there
  /// otherwise. Thread-safe.
  virtual void deliver(std::size_t chunk, ChunkResult&& result) = 0;
  /// Called once after this process's workers have stopped: returns when the build is done
  /// everywhere (on the root: every chunk stored), calling `poll` about every `interval_s`
  /// seconds while it waits. An exception from `poll` is passed on.
  virtual void finish(const std::function<void()>& poll, double interval_s) = 0;
};

}  // namespace reuleaux
