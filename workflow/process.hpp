#pragma once
// What main() sets up once for every command (docs/design.md sections 13 and 16): the MPI
// world (rank 0 prints and writes, the workers run the same command in step and write
// nothing), the stop-signal cleanup, and how a worker's failure maps to an exit code.

#include <exception>
#include <optional>

#include "exec/mpi_executor.hpp"
#include "workflow/progress.hpp"

namespace firetrack::workflow {

/// The process's MPI world: a world of one rank unless started by mpirun or srun.
using MpiWorld = exec::MpiWorld;

/// A worker rank writes no file (rank 0 owns every output).
void DisableFileOutput();

/// SIGINT, SIGTERM, SIGHUP: remove what the run staged, say so to `notice`, die of the
/// signal; SIGXFSZ ignored (output/signal_cleanup.hpp). After MPI is initialised.
void InstallStopSignals(const ProgressSink& notice);

/// Batches run on `world` (master-worker when it has several ranks), rank 0 waiting for a
/// silent worker as long as FIRETRACK_MPI_TIMEOUT_S says. Throws std::invalid_argument for a
/// bad value of it.
void UseMpiWorld(MpiWorld& world);

/// The exit code a failed worker rank asks for, when `e` is such a failure
/// (exec::WorkerFailure); nullopt otherwise.
std::optional<int> WorkerExitCode(const std::exception& e);

}  // namespace firetrack::workflow
