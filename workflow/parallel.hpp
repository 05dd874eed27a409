#pragma once
// Which executor a batch command runs on (docs/design.md section 16): threads on one machine, or,
// under `mpirun -np N firetrack ...` with N > 1, MPI master-worker over the ranks. main()
// sets up the MPI world once; every command asks here for its executor.

#include <chrono>
#include <memory>

#include "exec/executor.hpp"
#include "exec/mpi_executor.hpp"
#include "workflow/progress.hpp"

namespace firetrack::workflow {

/// The process's MPI world (main owns it; unset, batches run on threads) and how long rank 0
/// waits for a silent worker.
void SetMpiWorld(exec::MpiWorld* world, std::chrono::duration<double> timeout);

/// The executor for a batch: with more than one MPI rank, master-worker with `threads` jobs
/// at once on each worker (0: one, so that one rank per core fills the cores); else a
/// ThreadExecutor of `threads` threads (0: one per core), with a note to `say` when it runs
/// fewer than asked.
std::unique_ptr<exec::Executor> MakeExecutor(unsigned threads, const ProgressSink& say);

}  // namespace firetrack::workflow
