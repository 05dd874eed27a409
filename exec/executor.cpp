#include "exec/executor.hpp"

#include "core/error.hpp"

namespace firetrack::exec {

JobResult RunJobCatching(const JobFunction& job, std::span<const double> payload) {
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

void ThrowOnError(const std::vector<JobResult>& results, bool run_failures_too,
                  const std::function<std::string(std::size_t)>& describe) {
  for (std::size_t i = 0; i < results.size(); ++i) {
    const JobResult& r = results[i];
    const bool fatal = r.status == JobStatus::kError || (run_failures_too && r.status == JobStatus::kRunFailure);
    if (!fatal) continue;
    throw JobError(i, describe ? describe(i) + ": " + r.error : r.error);
  }
}

}  // namespace firetrack::exec
