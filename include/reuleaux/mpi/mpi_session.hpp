// SPDX-License-Identifier: BSD-3-Clause
#pragma once

/// @file
/// MPI for the lifetime of an object: MPI_Init_thread on construction, MPI_Finalize on
/// destruction. The program's processes are the ranks of MPI_COMM_WORLD.

namespace reuleaux::mpi {

/// One per process, at most one in a process's lifetime (MPI cannot be initialised twice).
class MpiSession {
 public:
  /// Initialises MPI with threads that call it one at a time (MPI_THREAD_SERIALIZED). Throws
  /// reuleaux::Error when MPI was already initialised or offers less thread support.
  MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  MpiSession(MpiSession&&) = delete;
  MpiSession& operator=(MpiSession&&) = delete;
  ~MpiSession();

  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int size() const noexcept { return size_; }
  /// Stops every rank of the job with `exit_code` (MPI_Abort); does not return.
  [[noreturn]] void abort(int exit_code) const noexcept;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace reuleaux::mpi
