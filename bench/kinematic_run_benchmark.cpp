// Throughput of the idealised pipeline (issue 2 targets, measured on one core):
//  - fire history build per scenario (target <= 0.5 s);
//  - a whole 15-UAV, 6000-step kinematic run of train-1 with the history prebuilt
//    (target: real-time factor >= 60,000, i.e. 6000 simulated s in <= 0.1 s);
// and how a kinematic run scales with the fleet (issue 13 target: the cost per UAV-step
// with 120 UAVs <= 1.3 x that with 15):
//  - BM_KinematicFleetScaling: train-1, hand-tuned gains, kinematic, idealised energy, the
//    history prebuilt, flown with 15 UAVs (A) and 120 UAVs (B) in one process, thread CPU
//    time, A x 4, B, A x 4 per round (so that both get about the same time and clock or
//    cache drift hits both alike), three rounds. Counters: ns per UAV-step of each and
//    their ratio B / A from the summed times, with the median, minimum and maximum of the
//    rounds' ratios;
//  - BM_KinematicStepPhases/N: where a step's time goes with N UAVs: association (with
//    nI and neighbours), the potential fields, coverage of B(k) after the move, and the
//    whole step, each in thread CPU ns per UAV-step. The phases are timed on copies fed
//    the run's own inputs (the step's figure is the run itself, and includes its own
//    phases), so they are a profile, not parts that add up. Also the mean neighbours per
//    UAV, the share of UAVs with no associated point and the boundary points per step.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "bench/thread_cpu_clock.hpp"
#include "dynamics/kinematic_fleet.hpp"
#include "fire/fire_history.hpp"
#include "config/config_reader.hpp"
#include "sim/association.hpp"
#include "sim/metrics.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace firetrack;

using Clock = bench::ThreadCpuClock;  // thread CPU time (bench/thread_cpu_clock.hpp)

constexpr int kSmallFleet = 15;    // the paper's fleet [UAVs]
constexpr int kLargeFleet = 120;   // the scaling target's fleet [UAVs]
constexpr int kSmallRunsPerHalf = 4;  // small-fleet runs before and after each large one
constexpr int kScalingRounds = 3;  // rounds per measurement (this VM is noisy: report the median too)

void BM_FireHistoryBuild(benchmark::State& state, const std::string& name) {
  const sim::Scenario s = config::ReadScenario(name);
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
  const sim::Scenario s = config::ReadScenario(name);
  const core::Gains gains = config::ReadGains("hand-tuned");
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

sim::Scenario Train1WithFleet(int uavs) {
  sim::Scenario s = config::ReadScenario("train-1");
  s.fleet.uav_count = uavs;
  return s;
}

void BM_KinematicFleetScaling(benchmark::State& state) {
  const sim::Scenario small = Train1WithFleet(kSmallFleet), large = Train1WithFleet(kLargeFleet);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const fire::FireHistory history(small.fire, small.aoi, small.steps, small.dt_s);  // the same fire
  double coverage_small = 0.0, coverage_large = 0.0;
  // Thread CPU time of `runs` runs of `s`; the result is used, so no call can be elided.
  const auto fly = [&](const sim::Scenario& s, int runs, double& coverage) {
    const auto t0 = Clock::now();
    for (int i = 0; i < runs; ++i) coverage = sim::Fly(s, gains, history, sim::FlightModel{}).metrics.coverage_final;
    return Clock::now() - t0;
  };
  const auto per_uav_step_ns = [](Clock::duration t, double runs, const sim::Scenario& s) {
    return std::chrono::duration<double, std::nano>(t).count() / (runs * s.steps * s.fleet.uav_count);
  };
  Clock::duration a{}, b{};
  std::vector<double> ratios;
  for (auto _ : state) {
    for (int round = 0; round < kScalingRounds; ++round) {
      Clock::duration ra = fly(small, kSmallRunsPerHalf, coverage_small);
      const Clock::duration rb = fly(large, 1, coverage_large);
      ra += fly(small, kSmallRunsPerHalf, coverage_small);
      a += ra;
      b += rb;
      ratios.push_back(per_uav_step_ns(rb, 1, large) / per_uav_step_ns(ra, 2 * kSmallRunsPerHalf, small));
    }
  }
  const double rounds = static_cast<double>(state.iterations()) * kScalingRounds;
  const double a_ns = per_uav_step_ns(a, rounds * 2 * kSmallRunsPerHalf, small);
  const double b_ns = per_uav_step_ns(b, rounds, large);
  std::sort(ratios.begin(), ratios.end());
  state.counters["ns_per_uav_step_15"] = a_ns;
  state.counters["ns_per_uav_step_120"] = b_ns;
  state.counters["ratio_120_to_15"] = b_ns / a_ns;  // from the summed times
  state.counters["ratio_median"] = ratios[ratios.size() / 2];
  state.counters["ratio_min"] = ratios.front();
  state.counters["ratio_max"] = ratios.back();
  state.counters["coverage_final_15"] = coverage_small;
  state.counters["coverage_final_120"] = coverage_large;
}

// Time of one phase, added to `sum`.
template <class F>
void Timed(Clock::duration& sum, F&& phase) {
  const auto t0 = Clock::now();
  phase();
  sum += Clock::now() - t0;
}

void BM_KinematicStepPhases(benchmark::State& state) {
  const sim::Scenario s = Train1WithFleet(static_cast<int>(state.range(0)));
  const core::Gains gains = config::ReadGains("hand-tuned");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const sim::RunModel model(s, gains, history, sim::FlightModel{});
  Clock::duration associate{}, field{}, coverage{}, step{};
  sim::Association association;
  std::vector<core::Vec3> neighbour_p_W;
  std::vector<double> neighbour_nI;
  double neighbours = 0.0, unassociated = 0.0, points = 0.0;
  for (auto _ : state) {
    sim::RunState d(model);
    while (d.step < s.steps) {
      const core::BoundaryView b = history.Boundary(d.step);
      // The step's own association and potential fields, on copies of their inputs (in other
      // translation units, so that no call can be elided).
      Timed(associate, [&] { association.Compute(b, d.uavs, s.control); });
      points += static_cast<double>(b.size());
      for (int i = 0; i < s.fleet.uav_count; ++i) {
        neighbours += static_cast<double>(association.neighbours(i).size());
        unassociated += association.associated_count(i) == 0 ? 1.0 : 0.0;
      }
      Timed(field, [&] {
        if (!b.empty()) association.ComputeNeighbourMagnitudes(model.field(), d.uavs);
        for (int i = 0; i < s.fleet.uav_count && !b.empty(); ++i) {
          neighbour_p_W.clear();
          neighbour_nI.clear();
          for (int j : association.neighbours(i)) {
            neighbour_p_W.push_back(d.uavs[j].p_WB);
            neighbour_nI.push_back(association.covered_intensity(j));
          }
          control::PotentialFieldInput in;
          in.p_WB = d.uavs[i].p_WB;
          in.neighbour_p_WB = neighbour_p_W;
          in.neighbour_nI = neighbour_nI;
          in.targets = association.targets(i);
          in.target_weight = association.target_weight();
          in.neighbour_nd_magnitude = association.neighbour_nd_magnitude(i);
          in.neighbour_nI_magnitude = association.neighbour_nI_magnitude(i);
          const core::Vec3 f = model.field().Resultant(in);
          d.v_sp_W[i] = model.field().Setpoint(f, d.uavs[i].p_WB, s.aoi, s.dt_s);  // Step overwrites it
        }
      });
      Timed(step, [&] { sim::Step(model, d); });
      // The coverage the step measured after its move.
      Timed(coverage, [&] { sim::MeasureCoverage(b, d.uavs); });
    }
  }
  const double uav_steps = static_cast<double>(state.iterations()) * s.steps * s.fleet.uav_count;
  const auto per = [&](Clock::duration t) { return std::chrono::duration<double, std::nano>(t).count() / uav_steps; };
  state.counters["association_ns_per_uav_step"] = per(associate);
  state.counters["potential_field_ns_per_uav_step"] = per(field);
  state.counters["coverage_ns_per_uav_step"] = per(coverage);
  state.counters["step_ns_per_uav_step"] = per(step);
  state.counters["neighbours_per_uav"] = neighbours / uav_steps;
  state.counters["unassociated_share"] = unassociated / uav_steps;
  state.counters["boundary_points_per_step"] = points / (static_cast<double>(state.iterations()) * s.steps);
}

}  // namespace

BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_1, std::string("train-1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_2, std::string("train-2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, train_3, std::string("train-3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_1, std::string("test-1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_2, std::string("test-2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FireHistoryBuild, test_3, std::string("test-3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinematicRun, train_1, std::string("train-1"))->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KinematicFleetScaling)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_KinematicStepPhases)->Arg(kSmallFleet)->Arg(kLargeFleet)->ArgName("uavs")
    ->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();  // one main for every benchmark file of firetrack_bench
