// Throughput of the paper problem's batch evaluation (issue 3): one NSGA-II generation's
// worth of evaluations (20 chromosomes, each flown on the three training scenarios for
// 6000 steps with 15 UAVs) on 1 and on 2 threads, timed side by side in one run.
// Target: 2 threads >= 1.8x the evaluations per second of 1 thread on 2 cores.

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "core/gains.hpp"
#include "core/rng.hpp"
#include "io/config_reader.hpp"
#include "optimizer/fitness_problem.hpp"
#include "optimizer/thread_evaluator.hpp"
#include "sim/evaluation.hpp"

namespace {

using namespace firetrack;

void BM_PaperProblemEvaluations(benchmark::State& state) {
  const io::ExperimentConfig e = io::ReadExperiment("paper");
  auto train = std::make_shared<sim::ScenarioSet>();
  for (const std::string& name : e.train_scenarios) {
    sim::Scenario s = io::ReadScenario(name);
    s.fleet.uav_count = e.uav_count;
    s.steps = e.steps;
    train->Add(std::move(s));
  }
  auto fitness = std::make_shared<const optimizer::FitnessFunction>([train](const std::vector<double>& x) {
    const sim::MeanObjectives m = sim::EvaluateMean(*train, core::Gains::FromGenes(x));
    return std::vector<double>{-m.coverage, -m.energy_remaining};
  });
  std::vector<double> lo, hi;
  for (int g = 0; g < core::kGeneCount; ++g) {
    lo.push_back(core::Gains::LowerBound(g));
    hi.push_back(core::Gains::UpperBound(g));
  }
  const pagmo::problem problem(optimizer::FitnessProblem(lo, hi, 2, "paper", fitness));
  // A generation of uniformly drawn chromosomes, as NSGA-II's initial population is.
  const int batch = e.optimizer.population;
  core::Rng rng(2026);
  pagmo::vector_double dvs;
  for (int i = 0; i < batch; ++i)
    for (int g = 0; g < core::kGeneCount; ++g) dvs.push_back(rng.Uniform(lo[g], hi[g]));

  // ABBA order (1, 2, 2, 1 threads) so that a drift of the machine's speed during the run
  // weighs on both thread counts alike.
  double seconds_1 = 0.0, seconds_2 = 0.0;
  auto timed = [&](unsigned threads, double& seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    pagmo::vector_double f = optimizer::ThreadEvaluator(threads)(problem, dvs);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return f;
  };
  for (auto _ : state) {
    const pagmo::vector_double a = timed(1, seconds_1);
    const pagmo::vector_double b = timed(2, seconds_2);
    const pagmo::vector_double c = timed(2, seconds_2);
    const pagmo::vector_double d = timed(1, seconds_1);
    if (a != b || b != c || c != d) state.SkipWithError("1 and 2 threads disagree");
  }
  const double evaluations = 2.0 * static_cast<double>(batch) * static_cast<double>(state.iterations());
  state.counters["evals_per_s_1_thread"] = evaluations / seconds_1;
  state.counters["evals_per_s_2_threads"] = evaluations / seconds_2;
  state.counters["speedup_2_over_1"] = seconds_1 / seconds_2;
}

}  // namespace

BENCHMARK(BM_PaperProblemEvaluations)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
