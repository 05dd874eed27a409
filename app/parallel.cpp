#include "app/parallel.hpp"

#include <algorithm>

#include "app/progress.hpp"
#include "exec/thread_executor.hpp"

namespace firetrack::app {
namespace {

exec::MpiWorld* mpi_world = nullptr;
std::chrono::duration<double> mpi_timeout{60.0};

}  // namespace

void SetMpiWorld(exec::MpiWorld* world, std::chrono::duration<double> timeout) {
  mpi_world = world;
  mpi_timeout = timeout;
}

std::unique_ptr<exec::Executor> MakeExecutor(unsigned threads) {
  if (mpi_world != nullptr && mpi_world->parallel()) {
    const int per_worker = static_cast<int>(std::clamp(threads, 1u, 1024u));
    return std::make_unique<exec::MpiExecutor>(*mpi_world, per_worker, mpi_timeout);
  }
  auto executor = std::make_unique<exec::ThreadExecutor>(threads);
  NoteThreads(threads, *executor);
  return executor;
}

}  // namespace firetrack::app
