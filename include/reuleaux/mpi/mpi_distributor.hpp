// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// A job (map build, map evaluation, collision analysis) shared by the ranks of an MPI job. Rank 0
/// is the root: it computes with its own worker threads like every rank, and a service thread of
/// its own hands out chunks, in the order of the job, to the other ranks on request and receives
/// their results, as bytes, which it passes to the job's receive function. Each other rank keeps as
/// many chunks in hand as it has worker threads and asks for more while they compute (so that no
/// thread waits for an answer, and a slow chunk holds up only the thread computing it), and sends
/// each result to the root as soon as it is computed, keeping nothing.
///
/// Waiting for small messages (requests, chunk numbers) tests for them with short sleeps in
/// between instead of blocking in MPI, which would keep a core busy: the ranks of a job often
/// share cores with worker threads. A result, large, is sent while both sides keep testing,
/// since MPI moves large messages only while both call it. Every MPI call of a process goes
/// through one mutex (MPI_THREAD_SERIALIZED).
///
/// All ranks must run the same program on the same kind of machine: results travel as raw
/// values. A result message is the job's encoding of the result followed by the chunk's
/// index (8 bytes).

#include "reuleaux/mpi/mpi_session.hpp"
#include "reuleaux/pipeline/work_distributor.hpp"

#include <cstdint>
#include <memory>

namespace reuleaux::mpi {

/// What the ranks exchanged, as seen by one rank.
struct MpiTraffic {
  std::uint64_t messages = 0;  ///< sent and received
  /// Bytes of chunk results sent (other ranks) or received (root), chunk indices included.
  std::uint64_t result_bytes = 0;
  std::uint64_t chunks_remote = 0;  ///< chunks computed by other ranks (root) or by this one
};

/// The WorkDistributor of one rank of MPI_COMM_WORLD for one job. Every rank makes one, and every
/// rank must then call agree() (a collective call).
class MpiWorkDistributor final : public pipeline::WorkDistributor {
 public:
  /// `session` must outlive the distributor.
  explicit MpiWorkDistributor(const MpiSession& session);
  MpiWorkDistributor(const MpiWorkDistributor&) = delete;
  MpiWorkDistributor& operator=(const MpiWorkDistributor&) = delete;
  MpiWorkDistributor(MpiWorkDistributor&&) = delete;
  MpiWorkDistributor& operator=(MpiWorkDistributor&&) = delete;
  /// Stops the root's service thread if it still runs (after an error).
  ~MpiWorkDistributor() override;

  [[nodiscard]] bool is_root() const noexcept override;
  /// Collective. On the root, throws reuleaux::Error naming every rank whose job differs from
  /// the root's and the first item that differs; the other ranks then get no work and wait for
  /// the job to be stopped (the root's error is the job's).
  [[nodiscard]] pipeline::ProcessLayout agree(const std::string& build,
                                              std::size_t threads) override;
  void begin(std::span<const std::size_t> pending, Receive receive) override;
  [[nodiscard]] std::optional<std::size_t> next() override;
  /// Throws reuleaux::Error when the result is too large for one MPI message.
  void send(std::size_t chunk, ChunkBytes&& bytes) override;
  void finish(const std::function<void()>& poll, double interval_s) override;

  /// The traffic so far.
  [[nodiscard]] MpiTraffic traffic() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reuleaux::mpi
