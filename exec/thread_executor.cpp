#include "exec/thread_executor.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.hpp"

namespace firetrack::exec {

struct ThreadExecutor::Arena {
  explicit Arena(int threads) : arena(threads) {}
  tbb::task_arena arena;
};

namespace {

int ThreadCount(unsigned threads) {
  return static_cast<int>(threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency()));
}

// Runs one job, turning its exception (if any) into the result's status.
JobResult RunOne(const JobFunction& job, const Payload& payload) {
  JobResult r;
  try {
    r.values = job(payload);
  } catch (const core::RunError& e) {
    r = {{}, JobStatus::kRunFailure, e.what()};
  } catch (const std::exception& e) {
    r = {{}, JobStatus::kError, e.what()};
  } catch (...) {
    r = {{}, JobStatus::kError, "unknown exception"};
  }
  return r;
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
  auto run = [&](std::size_t i) {
    results[i] = RunOne(job, payloads[i]);  // placed by index
    if (!progress) return;
    const std::lock_guard lock(progress_mutex);
    progress(++done, payloads.size(), i);
  };
  // One job per task, in an arena of threads_ threads, so that parallel work inside a job is
  // bounded by it too.
  arena_->arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, payloads.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) run(i);
                      },
                      tbb::simple_partitioner());
  });
  return results;
}

}  // namespace firetrack::exec
