// SPDX-License-Identifier: BSD-3-Clause
#include "ranks.hpp"

#include "reuleaux/core/error.hpp"

#include "options.hpp"

#ifdef REULEAUX_HAVE_MPI
#include "reuleaux/mpi/mpi_distributor.hpp"
#endif

#include <cstdlib>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <string>

namespace reuleaux::cli {
namespace {

/// A count in the variable `name`; nothing when it is unset or not a number.
std::optional<std::size_t> count_variable(const char* name) {
  // The launcher's variables are the one way to learn, before MPI starts, whether it should.
  const char* value = std::getenv(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  char* end = nullptr;
  const unsigned long n = std::strtoul(value, &end, 10);
  if (end == value || *end != '\0') {
    return std::nullopt;
  }
  return static_cast<std::size_t>(n);
}

/// "map create" for the parsed subcommands of `app`.
std::string command_of(const CLI::App& app) {
  std::string command;
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) {
    at = at->get_subcommands().front();
    command += (command.empty() ? "" : " ") + at->get_name();
  }
  return command;
}

/// The commands that share their work between the processes of an MPI job.
bool shared_command(const std::string& command) {
  return command == "map create" || command == "map evaluate" || command == "collision analyse";
}

#ifdef REULEAUX_HAVE_MPI
constexpr bool kHaveMpi = true;
#else
constexpr bool kHaveMpi = false;
#endif

}  // namespace

std::size_t launched_processes() {
  // mpirun of Open MPI; PMI-2 launchers (srun --mpi=pmi2, MPICH's hydra).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const std::optional<std::size_t> n = count_variable(name)) {
      return *n;
    }
  }
  // PMIx (srun --mpi=pmix) names the rank but not the job's size; Slurm has it.
  if (count_variable("PMIX_RANK")) {
    for (const char* name : {"SLURM_STEP_NUM_TASKS", "SLURM_NTASKS"}) {
      if (const std::optional<std::size_t> n = count_variable(name)) {
        return *n;
      }
    }
    return 1;
  }
  return 0;
}

bool shares_work() { return kHaveMpi && launched_processes() > 0; }

void check_launch(const CLI::App& app) {
  const std::size_t n = launched_processes();
  if (n <= 1) {
    return;
  }
  const std::string command = command_of(app);
  if (kHaveMpi && shared_command(command)) {
    return;
  }
  const std::string head =
      "launched as one of " + std::to_string(n) + " processes (by mpirun or srun), but ";
  if (!kHaveMpi) {
    throw Error(head +
                "this reuleaux was built without MPI (-DREULEAUX_MPI=OFF), so every "
                "process would compute the same result; run it as one process, or build "
                "with MPI (libopenmpi-dev) to share `map create`, `map evaluate` or "
                "`collision analyse` between them");
  }
  throw Error(head + "`reuleaux " + command +
              "` does not share its work between processes (only `map create`, `map evaluate` and "
              "`collision analyse` do), so every process would compute the same result; run it "
              "as one process");
}

int run_on_ranks(const std::function<int(pipeline::WorkDistributor&)>& work) {
#ifdef REULEAUX_HAVE_MPI
  const mpi::MpiSession session;
  try {
    mpi::MpiWorkDistributor distributor(session);
    const int code = work(distributor);
    if (session.rank() == 0 && session.size() > 1) {
      const mpi::MpiTraffic t = distributor.traffic();
      std::cerr << "ranks: " << t.chunks_remote << " chunks from the other ranks, "
                << t.result_bytes << " bytes of results, " << t.messages << " messages\n";
    }
    return code;
  } catch (const std::exception& e) {
    // Printed before MPI_Abort, which ends every rank with the error's exit code. The line is
    // written whole, in one call: the launcher prints its own abort banner on the same stream,
    // and a message written piece by piece could be cut by it.
    const std::string line = "error: rank " + std::to_string(session.rank()) + " of " +
                             std::to_string(session.size()) + ": " + e.what() + '\n';
    std::cerr.write(line.data(), static_cast<std::streamsize>(line.size()));
    std::cerr.flush();
    session.abort(kExitError);
  }
#else
  (void)work;
  throw Error("this reuleaux was built without MPI (-DREULEAUX_MPI=OFF)");
#endif
}

}  // namespace reuleaux::cli
