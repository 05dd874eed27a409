// firetrack_mpi_probe: what bench/mpi_benchmark.cpp launches, alone (--threads T) or under
// `mpirun -np N`, to time the batch seam's executors on the same batch (docs/design.md section 16).
//  - evaluations: one batch of the paper problem's fitness (a generation of uniformly drawn
//    chromosomes, each flown on the three training fires, 15 UAVs, --steps steps), timed
//    after the fires are built; prints evals_per_s and a digest of the objectives' bits,
//    so the caller can check that every executor computed the same numbers;
//  - overhead: --trivial N jobs that return their payload, so the time per job is the
//    executor's own: for MPI, rank 0's hand-out, the messages both ways and the worker's
//    poll), and rank 0's CPU time per job (the master's own per-job overhead).
// Prints key=value lines on rank 0's stdout.

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/gains.hpp"
#include "core/rng.hpp"
#include "core/sealed_text.hpp"
#include "exec/mpi_executor.hpp"
#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "config/experiment_config.hpp"
#include "sim/batch.hpp"

namespace {

using namespace firetrack;
using Clock = std::chrono::steady_clock;

struct Options {
  int threads = 1;
  int steps = 1500;
  int population = 20;
  int trivial = 0;
};

Options Parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const int value = std::stoi(argv[i + 1]);
    if (key == "--threads") o.threads = value;
    else if (key == "--steps") o.steps = value;
    else if (key == "--population") o.population = value;
    else if (key == "--trivial") o.trivial = value;
  }
  return o;
}

// This process's CPU time (user + system) [s]: on rank 0, the master's own cost.
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void Evaluations(const Options& o, exec::Executor& executor, bool print) {
  config::ExperimentConfig e = config::ReadExperiment("paper");
  e.steps = o.steps;
  sim::RunContext train;
  for (const std::string& name : e.train_scenarios) train.AddScenario(config::ReadExperimentScenario(name, e));
  core::Rng rng(2026);
  std::vector<std::vector<double>> genes(static_cast<std::size_t>(o.population), std::vector<double>(core::kGeneCount));
  for (std::vector<double>& x : genes) {
    for (int g = 0; g < core::kGeneCount; ++g) x[g] = rng.Uniform(core::Gains::LowerBound(g), core::Gains::UpperBound(g));
  }
  const sim::ObjectivesBatch fitness = sim::MeanObjectivesFitness(train, executor);
  const auto t0 = Clock::now();
  const std::vector<std::vector<double>> f = fitness(genes);
  const double s = Seconds(t0);
  std::string bits;
  for (const std::vector<double>& v : f) bits.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  if (print) {
    std::printf("evaluations=%d\nseconds=%.6f\nevals_per_s=%.6f\ndigest=%s\n", o.population, s, o.population / s,
                core::Hex64(core::Fnv1a64(bits)).c_str());
  }
}

void Trivial(const Options& o, exec::Executor& executor, bool print) {
  std::vector<exec::Payload> payloads(static_cast<std::size_t>(o.trivial));
  for (std::size_t i = 0; i < payloads.size(); ++i) payloads[i] = {static_cast<double>(i)};
  const exec::JobFunction echo = [](std::span<const double> p) { return std::vector<double>(p.begin(), p.end()); };
  executor.Map(payloads, echo);  // warm-up
  const double cpu0 = CpuSeconds();
  const auto t0 = Clock::now();
  executor.Map(payloads, echo);
  const double s = Seconds(t0), cpu = CpuSeconds() - cpu0;
  if (print) {
    std::printf("trivial_jobs=%d\nus_per_trivial_job=%.3f\nrank0_cpu_us_per_job=%.3f\n", o.trivial, 1e6 * s / o.trivial,
                1e6 * cpu / o.trivial);
  }
}

}  // namespace

int main(int argc, char** argv) {
  exec::MpiWorld world(argc, argv);
  const Options o = Parse(argc, argv);
  std::unique_ptr<exec::Executor> executor;
  if (world.parallel()) {
    executor = std::make_unique<exec::MpiExecutor>(world, o.threads, std::chrono::duration<double>(60.0));
  } else {
    executor = std::make_unique<exec::ThreadExecutor>(static_cast<unsigned>(o.threads));
  }
  const bool print = world.rank() == 0;
  if (print) std::printf("ranks=%d\nthreads=%d\n", world.size(), o.threads);
  if (o.trivial > 0) Trivial(o, *executor, print);
  else Evaluations(o, *executor, print);
  std::fflush(stdout);
  return world.Finish(0);
}
