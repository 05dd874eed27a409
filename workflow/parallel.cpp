#include "workflow/parallel.hpp"
#include "workflow/process.hpp"

#include <algorithm>

#include "workflow/progress.hpp"
#include "exec/thread_executor.hpp"
#include "output/atomic_file.hpp"
#include "output/signal_cleanup.hpp"

namespace firetrack::workflow {
namespace {

exec::MpiWorld* mpi_world = nullptr;
std::chrono::duration<double> mpi_timeout{60.0};

}  // namespace

void SetMpiWorld(exec::MpiWorld* world, std::chrono::duration<double> timeout) {
  mpi_world = world;
  mpi_timeout = timeout;
}

std::unique_ptr<exec::Executor> MakeExecutor(unsigned threads, const ProgressSink& say) {
  if (mpi_world != nullptr && mpi_world->parallel()) {
    const int per_worker = static_cast<int>(std::clamp(threads, 1u, 1024u));
    return std::make_unique<exec::MpiExecutor>(*mpi_world, per_worker, mpi_timeout);
  }
  auto executor = std::make_unique<exec::ThreadExecutor>(threads);
  NoteThreads(say, threads, *executor);
  return executor;
}

void DisableFileOutput() { output::SetFileOutput(false); }

void InstallStopSignals(const ProgressSink& notice) { output::InstallSignalCleanup(notice); }

void UseMpiWorld(MpiWorld& world) { SetMpiWorld(&world, exec::MpiExecutor::TimeoutFromEnvironment()); }

std::optional<int> WorkerExitCode(const std::exception& e) {
  if (const auto* failure = dynamic_cast<const exec::WorkerFailure*>(&e)) return failure->exit_code();
  return std::nullopt;
}

}  // namespace firetrack::workflow
