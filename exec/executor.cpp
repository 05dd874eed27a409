#include "exec/executor.hpp"

namespace firetrack::exec {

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
