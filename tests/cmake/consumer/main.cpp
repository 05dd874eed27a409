// A consumer of the installed package (tests/cmake/run_consumer.cmake, docs/cmake.md): flies
// the shipped scenario test-1 with 3 UAVs for 50 steps, kinematic, under the hand-tuned gains,
// twice, and checks what must hold of any such run. Run from a directory without models/ or
// viewer/, it also shows that the archives carry what they embed. Exit 0 when every check
// holds, 1 otherwise, with one line per failed check.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "config/config_reader.hpp"
#include "core/gains.hpp"
#include "fire/fire_history.hpp"
#include "output/metrics_json.hpp"
#include "replay/viewer_assets.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace {

constexpr int kUavs = 3;    // fleet size of the short run
constexpr int kSteps = 50;  // high-level steps of the short run

int failures = 0;

void Check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "firetrack_consumer: FAILED: %s\n", what);
    ++failures;
  }
}

// Whether two doubles are the same bits (NaN included).
bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Whether two runs are the same bits: their metrics and every trajectory sample's state.
bool SameRun(const firetrack::sim::RunResult& a, const firetrack::sim::RunResult& b) {
  if (!SameBits(a.metrics.coverage_final, b.metrics.coverage_final) ||
      !SameBits(a.metrics.coverage_mean, b.metrics.coverage_mean) ||
      !SameBits(a.metrics.energy_remaining, b.metrics.energy_remaining) ||
      !SameBits(a.metrics.distance_flown_m, b.metrics.distance_flown_m) ||
      a.trajectory.size() != b.trajectory.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (!SameBits(a.trajectory[i].p_WB[axis], b.trajectory[i].p_WB[axis]) ||
          !SameBits(a.trajectory[i].v_WB[axis], b.trajectory[i].v_WB[axis])) {
        return false;
      }
    }
    if (!SameBits(a.trajectory[i].energy_j, b.trajectory[i].energy_j)) return false;
  }
  return true;
}

}  // namespace

int main() {
  namespace ft = firetrack;
  try {
    // Shipped names resolve from the models embedded in config's archive.
    ft::sim::Scenario scenario = ft::config::ReadScenario("test-1");
    scenario.fleet.uav_count = kUavs;
    scenario.steps = kSteps;
    const ft::core::Gains gains = ft::config::ReadGains("hand-tuned");
    const ft::fire::FireHistory history(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s);
    const ft::sim::RunOptions options{.record_trajectory = true};
    const ft::sim::RunResult first = ft::sim::Fly(scenario, gains, history, ft::sim::FlightModel{}, options);
    const ft::sim::RunResult second = ft::sim::Fly(scenario, gains, history, ft::sim::FlightModel{}, options);
    const ft::sim::RunMetrics& m = first.metrics;

    Check(first.failure.empty(), "the run finished without a RunError");
    Check(m.uav_count == kUavs && m.steps == kSteps, "metrics name 3 UAVs and 50 steps");
    Check(first.trajectory.size() == static_cast<std::size_t>(kUavs * kSteps), "trajectory has 3 x 50 rows");
    Check(m.coverage_final >= 0.0 && m.coverage_final <= 1.0, "coverage_final is in [0, 1]");
    Check(m.coverage_mean >= 0.0 && m.coverage_mean <= 1.0, "coverage_mean is in [0, 1]");
    // Every UAV hovers at least, and hovering costs energy: RE is below 1, and far from 0.
    Check(m.energy_remaining > 0.9 && m.energy_remaining < 1.0, "energy_remaining is in (0.9, 1)");
    Check(m.crashed == 0, "no UAV crashed");
    Check(SameRun(first, second), "the same inputs fly the same bits twice");
    // metrics.json's codec (output/, nlohmann_json inside its archive) reads back its own FC.
    const ft::sim::RunMetrics back =
        ft::output::ReadMetricsJson(ft::output::MetricsJson(m, gains, {}), "metrics.json");
    Check(SameBits(back.coverage_final, m.coverage_final), "metrics.json gives back coverage_final's bits");
    // The replay page, embedded in replay's archive.
    const auto page = ft::replay::ViewerFile("replay.html");
    Check(page.has_value() && !page->empty(), "replay's archive carries viewer/replay.html");

    std::printf("firetrack_consumer: test-1, %d UAVs, %d steps, kinematic, hand-tuned: "
                "coverage_final %.6f, energy_remaining %.6f, two runs %s\n",
                kUavs, kSteps, m.coverage_final, m.energy_remaining,
                SameRun(first, second) ? "bit-identical" : "DIFFERENT");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "firetrack_consumer: FAILED: %s\n", e.what());
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
