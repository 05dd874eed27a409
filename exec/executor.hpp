#pragma once
// The batch seam (docs/design.md sections 2 and 16): an executor runs one job function on every
// payload of a batch and returns one result per payload, placed by index, so that what a
// batch computes never depends on the executor, its thread count or (later) its rank count.
// Payloads and results are vectors of numbers: every worker builds the same job function
// from the same inputs, so only these vectors need to travel.

#include <cstddef>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace firetrack::exec {

/// The numbers that describe one job.
using Payload = std::vector<double>;

/// How a job ended.
enum class JobStatus {
  kOk,          // it returned its numbers
  kRunFailure,  // it threw core::RunError: the run could not complete (a result in itself)
  kError,       // it threw anything else: a bug or bad input, which ends the batch's caller
};

/// What one job gave back.
struct JobResult {
  std::vector<double> values;  // the job's numbers; empty unless status is kOk
  JobStatus status = JobStatus::kOk;
  std::string error;           // what() of the exception that stopped it, else empty
};

/// The work of one job: its payload -> its numbers. Called concurrently from several
/// threads; it must be deterministic and must not share mutable state between calls.
using JobFunction = std::function<std::vector<double>(std::span<const double> payload)>;

/// Called after each finished job with (jobs finished so far, jobs in the batch, index of the
/// job that just finished); never concurrently with itself.
using ProgressFunction = std::function<void(std::size_t done, std::size_t total, std::size_t index)>;

/// Runs one job, turning its exception (if any) into the result's status: core::RunError is
/// kRunFailure, any other exception kError. What every executor does with each job.
JobResult RunJobCatching(const JobFunction& job, std::span<const double> payload);

/// Maps batches of payloads to results by index.
class Executor {
 public:
  virtual ~Executor() = default;

  /// Runs `job` on every payload and returns result i for payload i. Exceptions of a job are
  /// caught and reported in its result (JobStatus); the other jobs still run.
  virtual std::vector<JobResult> Map(const std::vector<Payload>& payloads, const JobFunction& job,
                                     const ProgressFunction& progress = {}) = 0;

  /// How many jobs it runs at once.
  virtual int concurrency() const = 0;
};

/// A job that failed with JobStatus::kError, named by its index in the batch.
class JobError : public std::runtime_error {
 public:
  JobError(std::size_t index, const std::string& message)
      : std::runtime_error("job " + std::to_string(index) + ": " + message), index_(index) {}
  std::size_t index() const { return index_; }

 private:
  std::size_t index_;
};

/// Throws JobError for the lowest-indexed result whose status is kError (also kRunFailure
/// when `run_failures_too`); `describe(i)`, when given, names job i in the message
/// ("train-1, 15 UAVs") before the job's own error text.
void ThrowOnError(const std::vector<JobResult>& results, bool run_failures_too = false,
                  const std::function<std::string(std::size_t)>& describe = {});

}  // namespace firetrack::exec
