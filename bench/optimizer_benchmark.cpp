// Throughput of the paper problem's batch evaluation (issue 3): one NSGA-II generation's
// worth of evaluations (20 chromosomes, each flown on the three training scenarios for
// 6000 steps with 15 UAVs: one batch of 60 jobs through the batch seam) on 1 and on 2
// threads, timed side by side in one run.
// Target: 2 threads >= 1.8x the evaluations per second of 1 thread on 2 cores.

#include <benchmark/benchmark.h>

#include <chrono>

#include "core/gains.hpp"
#include "core/rng.hpp"
#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "config/experiment_config.hpp"
#include "sim/batch.hpp"

namespace {

using namespace firetrack;

void BM_PaperProblemEvaluations(benchmark::State& state) {
  const config::ExperimentConfig e = config::ReadExperiment("paper");
  sim::RunContext train;
  for (const std::string& name : e.train_scenarios) train.AddScenario(config::ReadExperimentScenario(name, e));
  // A generation of uniformly drawn chromosomes, as NSGA-II's initial population is.
  const int batch = e.optimizer.nsga2.population;
  core::Rng rng(2026);
  std::vector<std::vector<double>> genes(batch, std::vector<double>(core::kGeneCount));
  for (std::vector<double>& x : genes) {
    for (int g = 0; g < core::kGeneCount; ++g) x[g] = rng.Uniform(core::Gains::LowerBound(g), core::Gains::UpperBound(g));
  }
  exec::ThreadExecutor one(1), two(2);
  const sim::ObjectivesBatch fitness_1 = sim::MeanObjectivesFitness(train, one);
  const sim::ObjectivesBatch fitness_2 = sim::MeanObjectivesFitness(train, two);

  // ABBA order (1, 2, 2, 1 threads) so that a drift of the machine's speed during the run
  // weighs on both thread counts alike.
  double seconds_1 = 0.0, seconds_2 = 0.0;
  auto timed = [&](const sim::ObjectivesBatch& fitness, double& seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::vector<double>> f = fitness(genes);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return f;
  };
  for (auto _ : state) {
    const auto a = timed(fitness_1, seconds_1);
    const auto b = timed(fitness_2, seconds_2);
    const auto c = timed(fitness_2, seconds_2);
    const auto d = timed(fitness_1, seconds_1);
    if (a != b || b != c || c != d) state.SkipWithError("1 and 2 threads disagree");
  }
  const double evaluations = 2.0 * static_cast<double>(batch) * static_cast<double>(state.iterations());
  state.counters["evals_per_s_1_thread"] = evaluations / seconds_1;
  state.counters["evals_per_s_2_threads"] = evaluations / seconds_2;
  state.counters["speedup_2_over_1"] = seconds_1 / seconds_2;
}

}  // namespace

BENCHMARK(BM_PaperProblemEvaluations)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
