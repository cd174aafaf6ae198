// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A build shared by several processes (e.g. the ranks of an MPI job): the chunk exchange of
/// reuleaux/analysis/chunk_distributor.hpp plus what the pipeline needs around it, namely which
/// process is the root (it alone reads the checkpoint, reports progress and writes the files)
/// and a check, before any work, that every process is about to compute the same build.

#include "reuleaux/analysis/chunk_distributor.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace reuleaux::pipeline {

/// The processes of a build and their worker threads, as recorded in the map's metadata.
struct ProcessLayout {
  std::size_t ranks = 1;
  std::vector<std::size_t> threads;  ///< worker threads of each process, by rank
};

/// "ranks: 2, threads: 4" (or "threads: 4,2" when the processes differ).
[[nodiscard]] std::string to_string(const ProcessLayout& layout);

/// Shares one build among processes. One per process, used by build_reachability_map.
class WorkDistributor : public ChunkDistributor {
 public:
  /// True on the process that holds the results and writes the files.
  [[nodiscard]] virtual bool is_root() const noexcept = 0;
  /// Called by every process before any work with its description of the build (everything the
  /// results depend on) and its worker thread count; returns the layout of all processes. Throws
  /// reuleaux::Error, naming this process and the first item that differs, when its build is not
  /// the root's.
  [[nodiscard]] virtual ProcessLayout agree(const std::string& build, std::size_t threads) = 0;
};

}  // namespace reuleaux::pipeline
