#pragma once
// The executor of one machine: a TBB arena of a fixed number of threads, each taking the next
// job not yet taken (jobs are long and of uneven cost; a batch puts its longest first),
// results placed by index.

#include <cstddef>
#include <functional>
#include <memory>

#include "exec/executor.hpp"

namespace firetrack::exec {

class ThreadExecutor final : public Executor {
 public:
  /// `threads` workers; 0 means one per hardware thread, and more than that are as many
  /// (TBB runs no more at once; asking it for more only makes it print a warning).
  explicit ThreadExecutor(unsigned threads = 0);
  ~ThreadExecutor() override;
  ThreadExecutor(const ThreadExecutor&) = delete;
  ThreadExecutor& operator=(const ThreadExecutor&) = delete;

  std::vector<JobResult> Map(const std::vector<Payload>& payloads, const JobFunction& job,
                             const ProgressFunction& progress = {}) override;
  int concurrency() const override { return threads_; }

  /// Calls body(i) for every i < n on the arena's threads, each index once, and returns when
  /// all are done: short, even work in lockstep (a vectorised environment's step), where Map's
  /// payloads would cost more than the work. The first exception (by index) is rethrown.
  void ForEach(std::size_t n, const std::function<void(std::size_t)>& body);

 private:
  struct Arena;
  int threads_;
  std::unique_ptr<Arena> arena_;
};

}  // namespace firetrack::exec
