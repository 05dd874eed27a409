#pragma once
// The executor across machines (docs/design.md section 16): Open MPI master-worker. Every rank runs
// the same command on the same inputs, so every rank builds the same batches and the same
// job function, and the ranks meet only in Map:
//  - rank 0, the master, hands job indices out dynamically (the next free job to the first
//    idle worker slot, in index order, so a batch that puts its longest jobs first keeps
//    every worker busy to the end), places the results by index and sends the whole result
//    vector back to every worker, so that every rank leaves Map with the same results and
//    goes on in step with rank 0;
//  - a worker runs the jobs it is given on its own threads and sends each result's numbers
//    back bit for bit.
// Only indices and result numbers travel. A batch's results are those of a ThreadExecutor,
// whatever the number of ranks or threads.
//
// Faults: a rank that dies ends the job through mpirun (Open MPI's default). A worker that
// stops answering is noticed by rank 0: a worker with jobs out sends a heartbeat every few
// seconds, and one silent for longer than the timeout (FIRETRACK_MPI_TIMEOUT_S, default 60 s)
// ends the job with exit 1 naming its rank.
//
// MPI types stay inside exec/mpi_executor.cpp. In a build without MPI, MpiWorld is one
// rank and MpiExecutor cannot be made.

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "exec/executor.hpp"

namespace firetrack::exec {

/// The MPI job this process is a rank of.
class MpiWorld {
 public:
  /// True when this build has MPI.
  static bool Built();
  /// True when this process was started by mpirun or srun (its environment says so).
  static bool Launched();

  /// Initialises MPI (MPI_THREAD_FUNNELED: only the calling thread talks to other ranks)
  /// when the build has it and Launched(); otherwise a world of one rank.
  MpiWorld(int& argc, char**& argv);
  /// Finalises MPI if Finish has not been called (after an exception that escaped main).
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// True with more than one rank: batches go through MpiExecutor.
  bool parallel() const { return size_ > 1; }

  /// Ends this rank with the job's exit code and returns that code. On rank 0 it tells every
  /// worker the job is over with `code` (or, while a batch is out, aborts the whole job with
  /// `code`: a worker may be busy in a job); on a worker it waits for rank 0's word and
  /// returns rank 0's code, so every rank exits alike. `failure`, on a worker whose command
  /// stopped with an error, is sent to rank 0 first (rank 0 reports it if it is still in a
  /// batch; it ignores it if it stopped on the same error itself).
  int Finish(int code, const std::string& failure = {});

 private:
  friend class MpiExecutor;
  int rank_ = 0;
  int size_ = 1;
  bool initialised_ = false;
  bool finished_ = false;
  bool batch_out_ = false;      // rank 0: a Map left by an exception, jobs may be running
  std::uint64_t batches_ = 0;   // Map calls so far: every rank counts the same
};

/// A worker rank that went silent, or that stopped with an error of its own.
class WorkerFailure : public std::runtime_error {
 public:
  WorkerFailure(int rank, int exit_code, const std::string& message)
      : std::runtime_error("rank " + std::to_string(rank) + ": " + message), rank_(rank), exit_code_(exit_code) {}
  int rank() const { return rank_; }
  int exit_code() const { return exit_code_; }

 private:
  int rank_;
  int exit_code_;
};

class MpiExecutor final : public Executor {
 public:
  /// Master-worker over `world` (which must be parallel()), `threads` jobs at once on each
  /// worker (>= 1). `timeout` is how long rank 0 waits for a sign of life from a worker that
  /// has jobs out. Throws std::invalid_argument for a world of one rank.
  MpiExecutor(MpiWorld& world, int threads, std::chrono::duration<double> timeout);
  ~MpiExecutor() override;
  MpiExecutor(const MpiExecutor&) = delete;
  MpiExecutor& operator=(const MpiExecutor&) = delete;

  std::vector<JobResult> Map(const std::vector<Payload>& payloads, const JobFunction& job,
                             const ProgressFunction& progress = {}) override;
  /// Jobs at once over all workers: (ranks - 1) x threads, the same on every rank.
  int concurrency() const override;

  /// The timeout of FIRETRACK_MPI_TIMEOUT_S (seconds, > 0), else 60 s. Throws
  /// std::invalid_argument naming the variable for a value that is no positive number.
  static std::chrono::duration<double> TimeoutFromEnvironment();

 private:
  std::vector<JobResult> Master(const std::vector<Payload>& payloads, const ProgressFunction& progress);
  std::vector<JobResult> Worker(const std::vector<Payload>& payloads, const JobFunction& job);

  MpiWorld& world_;
  int threads_;
  std::chrono::duration<double> timeout_;
};

}  // namespace firetrack::exec
