// SPDX-License-Identifier: BSD-3-Clause
#include "reuleaux/mpi/mpi_session.hpp"

#include "reuleaux/core/error.hpp"

#include <mpi.h>

#include <cstdlib>
#include <string>

namespace reuleaux::mpi {

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised != 0) {
    throw Error("MPI is already initialised in this process");
  }
  int provided = MPI_THREAD_SINGLE;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    throw Error("MPI_Init_thread failed");
  }
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw Error("the MPI library offers thread support level " + std::to_string(provided) +
                ", below MPI_THREAD_SERIALIZED (" + std::to_string(MPI_THREAD_SERIALIZED) +
                ") which the worker threads need");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::abort(int exit_code) const noexcept {
  MPI_Abort(MPI_COMM_WORLD, exit_code);
  // MPI_Abort does not return; should an implementation return anyway, leave all the same.
  std::_Exit(exit_code);
}

}  // namespace reuleaux::mpi
