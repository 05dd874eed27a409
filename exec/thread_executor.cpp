#include "exec/thread_executor.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>


namespace firetrack::exec {

struct ThreadExecutor::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

namespace {

int ThreadCount(unsigned threads) {
  const int hardware = std::max(1, tbb::this_task_arena::max_concurrency());
  return threads > 0 ? std::min(static_cast<int>(std::min(threads, 1u << 20)), hardware) : hardware;
}

}  // namespace

ThreadExecutor::ThreadExecutor(unsigned threads)
    : threads_(ThreadCount(threads)), arena_(std::make_unique<Arena>(threads_)) {}

ThreadExecutor::~ThreadExecutor() = default;

std::vector<JobResult> ThreadExecutor::Map(const std::vector<Payload>& payloads, const JobFunction& job,
                                           const ProgressFunction& progress) {
  std::vector<JobResult> results(payloads.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::atomic<std::size_t> next{0};
  // Dynamic hand-out in index order: each worker takes the next job not yet taken, as a
  // master hands the next free job to the first idle worker, so a batch that puts its
  // longest jobs first (reproduce's rigid-body runs) keeps every thread busy to the end.
  const auto work = [&] {
    for (std::size_t i = next++; i < payloads.size(); i = next++) {
      results[i] = RunJobCatching(job, payloads[i]);  // placed by index
      if (!progress) continue;
      const std::lock_guard lock(progress_mutex);
      progress(++done, payloads.size(), i);
    }
  };
  // One worker per thread of the arena; parallel work inside a job stays in the arena too.
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), payloads.size()));
  arena_->arena.execute([&] {
    tbb::parallel_for(0, workers, [&](int) { work(); }, tbb::simple_partitioner());
  });
  return results;
}

void ThreadExecutor::ForEach(std::size_t n, const std::function<void(std::size_t)>& body) {
  std::vector<std::exception_ptr> errors(n);
  arena_->arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) {
      try {
        body(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }, tbb::simple_partitioner());
  });
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace firetrack::exec
