// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A job shared by several processes (e.g. the ranks of an MPI job: a map build, a map
/// evaluation, a collision analysis): the chunk exchange of reuleaux/core/chunk_distributor.hpp
/// plus what the pipeline needs around it, namely a check, before any work, that every process is
/// about to compute the same job, and the layout of the processes. The root alone reads the
/// checkpoint, reports progress and writes the files.

#include "reuleaux/core/chunk_distributor.hpp"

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

/// Shares one job among processes. One per process and job, used by build_reachability_map,
/// evaluate_accuracy and analyse_collisions.
class WorkDistributor : public ChunkDistributor {
 public:
  /// Called by every process before any work with its description of the job (everything the
  /// results depend on, as "key=value" items separated by ';') and its worker thread count;
  /// returns the layout of all processes. Throws reuleaux::Error, naming the processes and the
  /// first item that differs, when a process's job is not the root's.
  [[nodiscard]] virtual ProcessLayout agree(const std::string& build, std::size_t threads) = 0;
};

}  // namespace reuleaux::pipeline
