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

  double seconds_1 = 0.0, seconds_2 = 0.0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const pagmo::vector_double f1 = optimizer::ThreadEvaluator(1)(problem, dvs);
    auto t1 = std::chrono::steady_clock::now();
    const pagmo::vector_double f2 = optimizer::ThreadEvaluator(2)(problem, dvs);
    auto t2 = std::chrono::steady_clock::now();
    if (f1 != f2) state.SkipWithError("1 and 2 threads disagree");
    seconds_1 += std::chrono::duration<double>(t1 - t0).count();
    seconds_2 += std::chrono::duration<double>(t2 - t1).count();
  }
  const double evaluations = static_cast<double>(batch) * static_cast<double>(state.iterations());
  state.counters["evals_per_s_1_thread"] = evaluations / seconds_1;
  state.counters["evals_per_s_2_threads"] = evaluations / seconds_2;
  state.counters["speedup_2_over_1"] = seconds_1 / seconds_2;
}

}  // namespace

BENCHMARK(BM_PaperProblemEvaluations)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
