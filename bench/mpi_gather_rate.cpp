// SPDX-License-Identifier: BSD-3-Clause
// The cost of gathering chunk results on rank 0 the way a shared map build does (a sender testing
// its MPI_Isend continuously, the root finding the message with MPI_Iprobe and receiving it),
// without any map work: seconds per gathered byte. Not part of the CMake build:
//   mpicxx -O2 -std=c++17 bench/mpi_gather_rate.cpp -o mpi_gather_rate
//   mpirun --bind-to none -np 2 ./mpi_gather_rate [bytes per message] [messages]
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int bytes = argc > 1 ? std::atoi(argv[1]) : 90000;
  const int messages = argc > 2 ? std::atoi(argv[2]) : 2000;
  std::vector<unsigned char> buffer(static_cast<std::size_t>(bytes), 1);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto t0 = std::chrono::steady_clock::now();
  if (rank == 0) {
    for (int received = 0; received < messages * (size - 1);) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, 3, MPI_COMM_WORLD, &flag, &status);
      if (flag == 0) {
        std::this_thread::sleep_for(std::chrono::microseconds(20));
        continue;
      }
      MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, 3, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      ++received;
    }
  } else {
    for (int m = 0; m < messages; ++m) {
      MPI_Request request = MPI_REQUEST_NULL;
      MPI_Isend(buffer.data(), bytes, MPI_BYTE, 0, 3, MPI_COMM_WORLD, &request);
      for (int done = 0; done == 0;) {
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done == 0) {
          std::this_thread::yield();
        }
      }
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rank == 0) {
    const double total = static_cast<double>(bytes) * messages * (size - 1);
    std::printf("%d x %d bytes from %d ranks in %.3f s: %.1f MB/s, %.2f ns per byte\n", messages,
                bytes, size - 1, s, total / s / 1e6, s / total * 1e9);
  }
  MPI_Finalize();
  return 0;
}
