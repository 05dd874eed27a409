#include "exec/mpi_executor.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <string_view>
#include <thread>
#include <utility>

#include "core/sealed_text.hpp"
#include "exec/payload.hpp"

#ifdef FIRETRACK_HAVE_MPI
#include <mpi.h>
#endif

namespace firetrack::exec {

bool MpiWorld::Launched() {
  // Open MPI's mpirun, Slurm's srun and PMIx launchers all set one of these.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

std::chrono::duration<double> MpiExecutor::TimeoutFromEnvironment() {
  const char* text = std::getenv("FIRETRACK_MPI_TIMEOUT_S");
  if (text == nullptr) return std::chrono::duration<double>(60.0);
  char* end = nullptr;
  const double s = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(s > 0.0 && s <= 1e6)) {
    throw std::invalid_argument(std::string("FIRETRACK_MPI_TIMEOUT_S: expected a number of seconds in (0, 1e6], got '") +
                                text + "'");
  }
  return std::chrono::duration<double>(s);
}

#ifndef FIRETRACK_HAVE_MPI

bool MpiWorld::Built() { return false; }
MpiWorld::MpiWorld(int&, char**&) {}
MpiWorld::~MpiWorld() = default;
int MpiWorld::Finish(int code, const std::string&) { return code; }

MpiExecutor::MpiExecutor(MpiWorld& world, int threads, std::chrono::duration<double> timeout)
    : world_(world), threads_(threads), timeout_(timeout) {
  throw std::invalid_argument("this firetrack was built without MPI");
}
MpiExecutor::~MpiExecutor() = default;
int MpiExecutor::concurrency() const { return threads_; }
std::vector<JobResult> MpiExecutor::Map(const std::vector<Payload>&, const JobFunction&, const ProgressFunction&) {
  throw std::logic_error("MpiExecutor without MPI");
}

#else

namespace {

using Clock = std::chrono::steady_clock;

// Message tags. Everything but kTagFailed travels as doubles.
enum Tag : int {
  kTagReady = 1,      // worker -> 0: [batch serial, jobs, payload hash (two 32-bit halves), threads]
  kTagJob = 2,        // 0 -> worker: [job index]
  kTagResult = 3,     // worker -> 0: [job index, status, values (counted), error (counted text)]
  kTagHeartbeat = 4,  // worker -> 0: [] while it has jobs running
  kTagResults = 5,    // 0 -> worker: every result of the batch, in order
  kTagFinish = 6,     // 0 -> worker: [exit code]
  kTagFailed = 7,     // worker -> 0: chars "CODE message"
};

// A busy worker's sign of life: every 5 s, or a quarter of rank 0's timeout if that is shorter.
std::chrono::duration<double> HeartbeatPeriod(std::chrono::duration<double> timeout) {
  return std::min(std::chrono::duration<double>(5.0), timeout / 4.0);
}

// Waiting: poll, and sleep a little between polls, so that a rank that waits gives its core
// to the ranks that compute (Open MPI's blocking calls spin). The sleep doubles from 20 us to
// 250 us while nothing arrives: a few thousand cheap polls a second, and a message waits at
// most a quarter of a millisecond for its reader.
class Backoff {
 public:
  void Reset() { us_ = kFirst; }
  std::chrono::microseconds Next() {
    const std::chrono::microseconds d(us_);
    us_ = std::min(us_ * 2, kLast);
    return d;
  }
  void Wait() { std::this_thread::sleep_for(Next()); }

 private:
  static constexpr int kFirst = 20, kLast = 250;
  int us_ = kFirst;
};

void Send(const std::vector<double>& v, int to, int tag) {
  MPI_Send(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, to, tag, MPI_COMM_WORLD);
}

std::vector<double> ReceiveDoubles(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_DOUBLE, &n);
  std::vector<double> v(static_cast<std::size_t>(n));
  MPI_Recv(v.data(), n, MPI_DOUBLE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return v;
}

std::string ReceiveChars(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string s(static_cast<std::size_t>(n), '\0');
  MPI_Recv(s.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return s;
}

// A message waiting for this rank, if any.
bool Probe(int from, MPI_Status& status) {
  int flag = 0;
  MPI_Iprobe(from, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  return flag != 0;
}

// The FNV-1a hash of the payloads' bits: a worker whose batch differs from rank 0's (other
// input files on its node) is found before it runs anything.
std::uint64_t HashPayloads(const std::vector<Payload>& payloads) {
  std::string bytes;
  for (const Payload& p : payloads) {
    const double n = static_cast<double>(p.size());
    bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
    bytes.append(reinterpret_cast<const char*>(p.data()), p.size() * sizeof(double));
  }
  return core::Fnv1a64(bytes);
}

void WriteResult(PayloadWriter& w, const JobResult& r) {
  w.Integer(static_cast<int>(r.status)).Numbers(r.values).Text(r.error);
}

JobResult ReadResult(PayloadReader& r) {
  JobResult result;
  const long long status = r.Integer();
  if (status < 0 || status > static_cast<long long>(JobStatus::kError)) throw std::invalid_argument("mpi: bad status");
  result.status = static_cast<JobStatus>(status);
  result.values = r.Numbers();
  result.error = r.Text();
  return result;
}

// Rank 0's view of one worker during a batch.
struct WorkerState {
  bool ready = false;
  int slots = 0;          // jobs it runs at once
  int out = 0;            // jobs sent, result not back
  Clock::time_point heard;
};

}  // namespace

bool MpiWorld::Built() { return true; }

MpiWorld::MpiWorld(int& argc, char**& argv) {
  if (!Launched()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (initialised_ && !finished_) Finish(1);
}

int MpiWorld::Finish(int code, const std::string& failure) {
  if (!initialised_ || finished_) return code;
  finished_ = true;
  if (size_ == 1) {
    MPI_Finalize();
    return code;
  }
  if (rank_ == 0) {
    if (batch_out_) MPI_Abort(MPI_COMM_WORLD, code);  // workers may be inside a job: stop them all
    // Drop what workers sent after the last batch (a failure report on the same error).
    MPI_Status status;
    while (Probe(MPI_ANY_SOURCE, status)) {
      if (status.MPI_TAG == kTagFailed) ReceiveChars(status);
      else ReceiveDoubles(status);
    }
    for (int w = 1; w < size_; ++w) Send({static_cast<double>(code)}, w, kTagFinish);
    MPI_Finalize();
    return code;
  }
  if (!failure.empty()) {
    const std::string text = std::to_string(code) + " " + failure;
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, kTagFailed, MPI_COMM_WORLD);
  }
  Backoff backoff;
  MPI_Status status;
  for (;;) {
    if (!Probe(0, status)) {
      backoff.Wait();
      continue;
    }
    const std::vector<double> v = ReceiveDoubles(status);
    if (status.MPI_TAG != kTagFinish || v.size() != 1) continue;  // a stray batch message
    code = static_cast<int>(v[0]);
    break;
  }
  MPI_Finalize();
  return code;
}

MpiExecutor::MpiExecutor(MpiWorld& world, int threads, std::chrono::duration<double> timeout)
    : world_(world), threads_(threads), timeout_(timeout) {
  if (!world.parallel()) throw std::invalid_argument("MpiExecutor: a job of one rank runs on threads");
  if (threads < 1) throw std::invalid_argument("MpiExecutor: threads must be >= 1");
}

MpiExecutor::~MpiExecutor() = default;

int MpiExecutor::concurrency() const { return (world_.size() - 1) * threads_; }

std::vector<JobResult> MpiExecutor::Map(const std::vector<Payload>& payloads, const JobFunction& job,
                                        const ProgressFunction& progress) {
  ++world_.batches_;
  if (payloads.empty()) return {};
  return world_.rank() == 0 ? Master(payloads, progress) : Worker(payloads, job);
}

std::vector<JobResult> MpiExecutor::Master(const std::vector<Payload>& payloads, const ProgressFunction& progress) {
  world_.batch_out_ = true;
  const std::size_t n = payloads.size();
  const std::uint64_t hash = HashPayloads(payloads);
  std::vector<JobResult> results(n);
  std::vector<WorkerState> workers(static_cast<std::size_t>(world_.size()));
  for (WorkerState& w : workers) w.heard = Clock::now();
  std::size_t next = 0, done = 0;
  const auto hand_out = [&](int rank) {
    WorkerState& w = workers[static_cast<std::size_t>(rank)];
    while (w.out < w.slots && next < n) {
      Send({static_cast<double>(next++)}, rank, kTagJob);
      ++w.out;
    }
  };
  Backoff backoff;
  MPI_Status status;
  while (done < n) {
    if (!Probe(MPI_ANY_SOURCE, status)) {
      const auto now = Clock::now();
      for (int r = 1; r < world_.size(); ++r) {
        const WorkerState& w = workers[static_cast<std::size_t>(r)];
        if ((!w.ready || w.out > 0) && now - w.heard > timeout_) {
          throw WorkerFailure(r, 1, "sent nothing for " + std::to_string(std::lround(timeout_.count())) +
                                        " s (FIRETRACK_MPI_TIMEOUT_S): it died or hangs");
        }
      }
      backoff.Wait();
      continue;
    }
    backoff.Reset();
    const int from = status.MPI_SOURCE;
    WorkerState& w = workers[static_cast<std::size_t>(from)];
    w.heard = Clock::now();
    if (status.MPI_TAG == kTagFailed) {
      const std::string text = ReceiveChars(status);
      const std::size_t space = text.find(' ');
      throw WorkerFailure(from, std::atoi(text.substr(0, space).c_str()),
                          space == std::string::npos ? text : text.substr(space + 1));
    }
    const std::vector<double> v = ReceiveDoubles(status);
    if (status.MPI_TAG == kTagReady) {
      if (v.size() != 5 || v[0] != static_cast<double>(world_.batches_) || v[1] != static_cast<double>(n) ||
          v[2] != static_cast<double>(hash >> 32) || v[3] != static_cast<double>(hash & 0xffffffffu)) {
        throw WorkerFailure(from, 1,
                            "its batch differs from rank 0's: every rank must read the same input files");
      }
      w.ready = true;
      w.slots = static_cast<int>(v[4]);
      hand_out(from);
    } else if (status.MPI_TAG == kTagResult) {
      PayloadReader r(v);
      const auto i = static_cast<std::size_t>(r.Integer());
      if (i >= n) throw WorkerFailure(from, 1, "sent a result for job " + std::to_string(i));
      results[i] = ReadResult(r);
      --w.out;
      ++done;
      if (progress) progress(done, n, i);
      hand_out(from);
    }  // a heartbeat only says the worker lives
  }
  PayloadWriter all;
  for (const JobResult& r : results) WriteResult(all, r);
  const std::vector<double> message = all.Take();
  for (int r = 1; r < world_.size(); ++r) Send(message, r, kTagResults);
  world_.batch_out_ = false;
  return results;
}

namespace {

// A worker's jobs in flight: the MPI thread queues indices, `threads` job threads take
// them in order and queue what they return.
class JobThreads {
 public:
  JobThreads(int threads, const std::vector<Payload>& payloads, const JobFunction& job) {
    for (int t = 0; t < threads; ++t) {
      threads_.emplace_back([this, &payloads, &job] {
        for (;;) {
          std::size_t i = 0;
          {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [this] { return stop_ || !todo_.empty(); });
            if (stop_) return;
            i = todo_.front();
            todo_.pop_front();
          }
          JobResult r = RunJobCatching(job, payloads[i]);
          {
            const std::lock_guard lock(mutex_);
            finished_.emplace_back(i, std::move(r));
          }
          done_.notify_one();
        }
      });
    }
  }
  ~JobThreads() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : threads_) t.join();
  }
  JobThreads(const JobThreads&) = delete;
  JobThreads& operator=(const JobThreads&) = delete;

  void Add(std::size_t index) {
    {
      const std::lock_guard lock(mutex_);
      todo_.push_back(index);
    }
    wake_.notify_one();
  }
  std::deque<std::pair<std::size_t, JobResult>> TakeFinished() {
    const std::lock_guard lock(mutex_);
    return std::exchange(finished_, {});
  }
  /// Waits until a job has finished or `timeout` has passed.
  void WaitFinished(std::chrono::microseconds timeout) {
    std::unique_lock lock(mutex_);
    done_.wait_for(lock, timeout, [this] { return !finished_.empty(); });
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;  // a job to run, or stop
  std::condition_variable done_;  // a job finished
  std::deque<std::size_t> todo_;
  std::deque<std::pair<std::size_t, JobResult>> finished_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace

std::vector<JobResult> MpiExecutor::Worker(const std::vector<Payload>& payloads, const JobFunction& job) {
  const std::uint64_t hash = HashPayloads(payloads);
  Send({static_cast<double>(world_.batches_), static_cast<double>(payloads.size()),
        static_cast<double>(hash >> 32), static_cast<double>(hash & 0xffffffffu), static_cast<double>(threads_)},
       0, kTagReady);
  JobThreads threads(threads_, payloads, job);
  const std::chrono::duration<double> heartbeat = HeartbeatPeriod(timeout_);
  int running = 0;
  auto last_sent = Clock::now();
  Backoff backoff;
  MPI_Status status;
  for (;;) {
    bool busy = false;
    for (auto& [i, r] : threads.TakeFinished()) {
      PayloadWriter w;
      w.Integer(static_cast<long long>(i));
      WriteResult(w, r);
      Send(w.Take(), 0, kTagResult);
      --running;
      last_sent = Clock::now();
      busy = true;
    }
    if (Probe(0, status)) {
      busy = true;
      const std::vector<double> v = ReceiveDoubles(status);
      if (status.MPI_TAG == kTagJob && v.size() == 1) {
        threads.Add(static_cast<std::size_t>(v[0]));
        ++running;
      } else if (status.MPI_TAG == kTagResults) {
        PayloadReader r(v);
        std::vector<JobResult> results;
        results.reserve(payloads.size());
        for (std::size_t i = 0; i < payloads.size(); ++i) results.push_back(ReadResult(r));
        return results;
      } else if (status.MPI_TAG == kTagFinish) {
        // Rank 0 stopped while this batch was out: the job is over; nothing here is owed.
        MPI_Finalize();
        std::_Exit(v.empty() ? 1 : static_cast<int>(v[0]));
      }
    }
    if (running > 0 && Clock::now() - last_sent > heartbeat) {
      Send({}, 0, kTagHeartbeat);
      last_sent = Clock::now();
    }
    if (busy) backoff.Reset();
    else threads.WaitFinished(backoff.Next());  // wakes at once when a job finishes
  }
}

#endif  // FIRETRACK_HAVE_MPI

}  // namespace firetrack::exec
