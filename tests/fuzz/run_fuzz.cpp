// libFuzzer target: the run-directory reader of `firetrack replay RUN_DIR`
// (replay::ParseRecordedRun: metrics.json, then trajectory.csv). The input is metrics.json's text,
// a NUL byte, then trajectory.csv's text (no NUL: trajectory.csv empty). Refusing it with
// core::InputError is the expected outcome for bad input. A run that is accepted and short
// (at most 50 steps) is replayed over train-1's fire with its fleet size and steps, so that a
// run the reader lets through but the replay writer cannot take is a finding too.

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.hpp"
#include "fire/fire_history.hpp"
#include "config/config_reader.hpp"
#include "replay/replay.hpp"
#include "replay/replay_input.hpp"

namespace {

using namespace firetrack;

constexpr int kMaxReplayedSteps = 50;

void Replay(const replay::RecordedRun& run) {
  sim::Scenario scenario = config::ReadScenario("train-1");
  scenario.fleet.uav_count = run.metrics.uav_count;
  scenario.steps = run.metrics.steps;
  const fire::FireHistory history(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s);
  const replay::ReplaySource source{scenario, history, run.metrics, run.trajectory, run.tilt_recorded,
                                run.idealised_recorded};
  static_cast<void>(replay::ReplayHtml(source));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string metrics = input.substr(0, nul);
  std::string trajectory = nul == std::string::npos ? std::string() : input.substr(nul + 1);
  try {
    const replay::RecordedRun run = replay::ParseRecordedRun(metrics, "fuzz/metrics.json", std::move(trajectory), "fuzz/trajectory.csv");
    if (run.metrics.steps <= kMaxReplayedSteps) Replay(run);
  } catch (const core::InputError&) {
    // bad input, refused as it should be
  }
  return 0;
}
