// Throughput of the idealised pipeline (issue 2 targets, measured on one core):
//  - fire history build per scenario (target <= 0.5 s);
//  - a whole 15-UAV, 6000-step kinematic run of train-1 with the history prebuilt
//    (target: real-time factor >= 60,000, i.e. 6000 simulated s in <= 0.1 s).

#include <benchmark/benchmark.h>

#include <string>

#include "dynamics/kinematic_fleet.hpp"
#include "fire/fire_history.hpp"
#include "io/config_reader.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace firetrack;

void BM_FireHistoryBuild(benchmark::State& state, const std::string& name) {
  const sim::Scenario s = io::ReadScenario(name);
  std::size_t points = 0;
  for (auto _ : state) {
    const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
    points = history.stored_points();
    benchmark::DoNotOptimize(points);
  }
  state.counters["boundary_points_per_step"] = static_cast<double>(points) / s.steps;
  state.counters["stored_MiB"] = static_cast<double>(points * sizeof(core::BoundaryPoint)) / (1 << 20);
}

void BM_KinematicRun(benchmark::State& state, const std::string& name) {
  const sim::Scenario s = io::ReadScenario(name);
  const core::Gains gains = io::ReadGains("hand-tuned");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  double coverage = 0.0;
  for (auto _ : state) {
    const sim::RunResult r = sim::Fly(s, gains, history, sim::FlightModel{});
    // The result is used below, and Fly lives in another translation unit, so the
    // call cannot be elided. (Debian's benchmark 1.7 DoNotOptimize corrupts a double held
    // in a register with GCC 12: do not pass it doubles.)
    coverage = r.metrics.coverage_final;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] =
      benchmark::Counter(iterations * s.steps * s.dt_s, benchmark::Counter::kIsRate);
  state.counters["uav_steps_per_s"] =
      benchmark::Counter(iterations * s.steps * s.fleet.uav_count, benchmark::Counter::kIsRate);
  state.counters["coverage_final"] = coverage;
}

}  // namespace

BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_1, std::string("train-1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_2, std::string("train-2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_3, std::string("train-3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_1, std::string("test-1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_2, std::string("test-2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_3, std::string("test-3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinematicRun, train_1, std::string("train-1"))->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();  // one main for every benchmark file of firetrack_bench
