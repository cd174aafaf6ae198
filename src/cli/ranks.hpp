// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Runs launched by an MPI launcher (mpirun, srun): how many processes it started, the commands
// that share their work between them (map create, map evaluate, collision analyse), and a job run
// on every rank with errors stopping all.

#include "reuleaux/pipeline/work_distributor.hpp"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace reuleaux::cli {

/// Processes the launcher started for this job, from its environment (OMPI_COMM_WORLD_SIZE of
/// Open MPI's mpirun, PMI_SIZE of PMI-2 launchers such as `srun --mpi=pmi2`, and PMIX_RANK with
/// Slurm's task count for `srun --mpi=pmix`); 0 when not launched by one.
[[nodiscard]] std::size_t launched_processes();

/// True when this process takes part in work shared by the processes of an MPI job: a launcher
/// started it (perhaps as the only one) and this reuleaux was built with MPI.
[[nodiscard]] bool shares_work();

/// Throws reuleaux::Error when this process is one of several a launcher started and the command
/// parsed into `app` cannot share its work between them: every process would compute and write
/// the same result.
void check_launch(const CLI::App& app);

/// Runs `work` on every rank of the MPI job this process belongs to, with the rank's share of the
/// job as its distributor (the root, rank 0, writes the results), and returns its exit code. An
/// error on any rank is printed with the rank's number and stops every rank (MPI_Abort), leaving
/// no output. Throws reuleaux::Error in a build without MPI.
[[nodiscard]] int run_on_ranks(const std::function<int(pipeline::WorkDistributor&)>& work);

}  // namespace reuleaux::cli
