#include "workflow/commands.hpp"

#include <cmath>
#include <filesystem>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"
#include "fire/fire_history.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "replay/replay.hpp"
#include "replay/replay_input.hpp"
#include "sim/run_context.hpp"

namespace firetrack::workflow {

namespace {

// The recorded FC and the one recomputed from the trajectory over the rebuilt fire agree to
// rounding when the scenario is the run's (both are sums of the same doubles in one order).
constexpr double kCoverageTolerance = 1e-9;

sim::Scenario RunScenario(const ReplayRequest& o, const sim::RunMetrics& m, const std::string& metrics_file) {
  sim::Scenario scenario;
  if (o.scenario.empty()) {
    try {
      scenario = config::ReadScenario(m.scenario);
    } catch (const core::InputError& e) {
      throw core::InputError(metrics_file, 0, "scenario", "names scenario '" + core::Printable(m.scenario) +
                                                              "', which is not a shipped one (" + e.what() +
                                                              "); pass the run's scenario file with --scenario");
    }
  } else {
    scenario = config::ReadScenario(o.scenario);
  }
  if (scenario.dt_s != m.dt_s) {
    throw core::InputError(metrics_file, 0, "dt_s", "is " + core::FormatNumber(m.dt_s) + " s, the scenario's dt_s " +
                                                        core::FormatNumber(scenario.dt_s) + " s: not the run's scenario");
  }
  scenario.fleet.uav_count = m.uav_count;
  scenario.steps = m.steps;
  return scenario;
}

// The run's fire against the one rebuilt in `source`: metrics.json's fire_digest, where it has
// one, must be the rebuilt fire's (another one is another scenario's, whatever FC says), and
// its coverage_final the trajectory's FC at the last step over that fire. Says what differs
// and only what the files show: with the digests equal the fire is the run's, so a different
// FC means a file was changed; without a digest (an older run) either may be the cause.
// Throws core::InputError naming `metrics_file` and the key.
void CheckRecordedFire(const replay::RecordedRun& run, const replay::ReplaySource& source,
                       const std::string& metrics_file) {
  const sim::RunMetrics& m = run.metrics;
  const std::string scenario = core::Printable(source.scenario.name);
  if (!run.fire_digest.empty()) {
    const std::string rebuilt = fire::FireDigest(source.history);
    if (run.fire_digest != rebuilt) {
      throw core::InputError(metrics_file, 0, "fire_digest",
                             "is " + run.fire_digest + ", but scenario '" + scenario + "' builds fire " + rebuilt +
                                 ": the run was made from another scenario (pass it with --scenario)");
    }
  }
  const double fc = replay::ReplayFinalCoverage(source);
  if (std::abs(fc - m.coverage_final) <= kCoverageTolerance) return;
  std::string says = "is " + core::FormatNumber(m.coverage_final);
  if (!run.fire_digest.empty()) {
    says.append(", but the trajectory's FC at the last step over the run's own fire (its fire_digest agrees) is ")
        .append(core::FormatNumber(fc))
        .append(": metrics.json or trajectory.csv was changed after the run");
  } else {
    says.append(", but the trajectory's FC at the last step over scenario '")
        .append(scenario)
        .append("' is ")
        .append(core::FormatNumber(fc))
        .append("; without a fire_digest (a run of an older version) it cannot tell whether metrics.json was "
                "edited or the run came from another scenario (if so, pass it with --scenario)");
  }
  throw core::InputError(metrics_file, 0, "coverage_final", says);
}

}  // namespace

Written Replay(const ReplayRequest& o, const ProgressSink& say) {
  const std::filesystem::path dir(o.run_dir);
  const std::string metrics_file = (dir / "metrics.json").string();
  const auto start = Clock::now();
  if (!o.out.empty() && !std::filesystem::path(o.out).has_filename()) {
    throw core::InputError(core::Printable(o.out), 0, "--out", "ends in '/'; give a file");
  }
  const std::filesystem::path out = o.out.empty() ? dir / "replay.html" : std::filesystem::path(o.out);
  output::PathPlan paths;
  paths.Input(dir / "trajectory.csv", "RUN_DIR's");
  paths.Input(dir / "metrics.json", "RUN_DIR's");
  if (!o.scenario.empty()) paths.Input(o.scenario, "--scenario");
  paths.OutputFile(out, "--out");
  paths.Check();
  replay::RecordedRun run = replay::ReadRecordedRun(dir);
  const sim::RunMetrics& m = run.metrics;
  sim::RunContext context;
  const std::size_t index = context.AddScenario(RunScenario(o, m, metrics_file));
  // Staged in out's directory: a refused or failed replay leaves no file and no directory.
  output::StagedOutput staged(out.has_parent_path() ? out.parent_path().string() : std::string("."), "--out");

  const replay::ReplaySource source{context.scenario(index), context.history(index), m, run.trajectory,
                                run.tilt_recorded, run.idealised_recorded};
  CheckRecordedFire(run, source, metrics_file);
  Line(say) << "firetrack replay: " << m.scenario << ", " << m.uav_count << " UAVs, " << m.steps << " steps, "
            << sim::DynamicsName(m.dynamics) << ", " << sim::EnergyModelName(m.energy_model) << " energy"
            << (run.tilt_recorded ? "" : " (no tilt_deg column: tilt not shown)");
  const int stride = o.stride > 0 ? o.stride : replay::AutomaticReplayStride(source);
  replay::WriteReplay(staged.dir() / out.filename(), source, stride);
  Written written{staged.Commit()};
  Line(say) << "  wrote " << out.string() << " (" << std::filesystem::file_size(out) / 1024 << " KiB, boundary every "
            << stride << " steps) in " << SecondsSince(start) << " s";
  return written;
}

}  // namespace firetrack::workflow
