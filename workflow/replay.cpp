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

sim::Scenario RunScenario(const std::string& scenario_arg, const sim::RunMetrics& m, const std::string& metrics_file) {
  sim::Scenario scenario;
  if (scenario_arg.empty()) {
    try {
      scenario = config::ReadScenario(m.scenario);
    } catch (const core::InputError& e) {
      throw core::InputError(metrics_file, 0, "scenario", "names scenario '" + core::Printable(m.scenario) +
                                                              "', which is not a shipped one (" + e.what() +
                                                              "); pass the run's scenario file with --scenario");
    }
  } else {
    scenario = config::ReadScenario(scenario_arg);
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

// The scenario given for run r of n (none, one for all, or one per run).
std::string ScenarioOf(const ReplayRequest& o, std::size_t r) {
  if (o.scenarios.empty()) return {};
  return o.scenarios.size() == 1 ? o.scenarios.front() : o.scenarios.at(r);
}

// The request's own faults, before any file is read; and the page's path.
std::filesystem::path CheckedOut(const ReplayRequest& o) {
  if (o.run_dirs.empty()) throw core::InputError("", 0, "RUN_DIR", "is missing; give a run directory");
  if (o.scenarios.size() > 1 && o.scenarios.size() != o.run_dirs.size()) {
    throw core::InputError("", 0, "--scenario", "is given " + std::to_string(o.scenarios.size()) + " times for " +
                                                    std::to_string(o.run_dirs.size()) + " run directories; give it once for all or once per run");
  }
  if (o.run_dirs.size() > 1 && o.out.empty()) {
    throw core::InputError("", 0, "--out", "is needed for a comparison of " + std::to_string(o.run_dirs.size()) +
                                               " runs (say where the page goes, e.g. --out compare.html)");
  }
  if (!o.out.empty() && !std::filesystem::path(o.out).has_filename()) {
    throw core::InputError(core::Printable(o.out), 0, "--out", "ends in '/'; give a file");
  }
  const std::filesystem::path out = o.out.empty() ? std::filesystem::path(o.run_dirs.front()) / "replay.html" : std::filesystem::path(o.out);
  output::PathPlan paths;
  for (const std::string& dir : o.run_dirs) {
    paths.Input(std::filesystem::path(dir) / "trajectory.csv", "RUN_DIR's");
    paths.Input(std::filesystem::path(dir) / "metrics.json", "RUN_DIR's");
  }
  for (const std::string& scenario : o.scenarios) paths.Input(scenario, "--scenario");
  paths.OutputFile(out, "--out");
  paths.Check();
  return out;
}

// The runs read back, their scenarios' fires rebuilt in `context`, each checked against its
// fire (CheckRecordedFire): the page's sources, referring to `recorded` and `context`.
std::vector<replay::ReplaySource> ReadSources(const ReplayRequest& o, const std::vector<replay::RecordedRun>& recorded,
                                              sim::RunContext& context) {
  const std::vector<std::filesystem::path> dirs(o.run_dirs.begin(), o.run_dirs.end());
  const std::vector<std::string> names = replay::DistinctRunNames(dirs);
  std::vector<std::size_t> index;
  for (std::size_t r = 0; r < recorded.size(); ++r) {
    index.push_back(context.AddScenario(RunScenario(ScenarioOf(o, r), recorded[r].metrics, (dirs[r] / "metrics.json").string())));
  }
  std::vector<replay::ReplaySource> sources;
  for (std::size_t r = 0; r < recorded.size(); ++r) {
    const replay::RecordedRun& run = recorded[r];
    replay::ReplaySource source{context.scenario(index[r]), context.history(index[r]), run.metrics, run.trajectory,
                                run.tilt_recorded, run.idealised_recorded, run.shaped_recorded};
    source.name = recorded.size() > 1 ? names[r] : std::string();
    source.gains = run.gains_file;
    CheckRecordedFire(run, source, (dirs[r] / "metrics.json").string());
    sources.push_back(std::move(source));
  }
  return sources;
}

}  // namespace

Written Replay(const ReplayRequest& o, const ProgressSink& say) {
  const auto start = Clock::now();
  const std::filesystem::path out = CheckedOut(o);
  // Every run is read and checked before anything is written.
  std::vector<replay::RecordedRun> recorded;
  recorded.reserve(o.run_dirs.size());
  for (const std::string& dir : o.run_dirs) recorded.push_back(replay::ReadRecordedRun(dir));
  sim::RunContext context;
  const std::vector<replay::ReplaySource> sources = ReadSources(o, recorded, context);
  // Staged in out's directory: a refused or failed replay leaves no file and no directory.
  output::StagedOutput staged(out.has_parent_path() ? out.parent_path().string() : std::string("."), "--out");
  for (const replay::ReplaySource& source : sources) {
    const sim::RunMetrics& m = source.metrics;
    Line(say) << "firetrack replay: " << (source.name.empty() ? std::string() : source.name + ": ") << m.scenario << ", "
              << m.uav_count << " UAVs, " << m.steps << " steps, " << sim::DynamicsName(m.dynamics) << ", "
              << sim::EnergyModelName(m.energy_model) << " energy, " << sim::FieldModeName(m.field_mode) << " field"
              << (source.tilt_recorded ? "" : " (no tilt_deg column: tilt not shown)");
  }
  const replay::PageStrides strides = replay::ReplayPageStrides(sources, o.stride);
  replay::WriteReplay(staged.dir() / out.filename(), sources, strides);
  Written written{staged.Commit()};
  Line(say) << "  wrote " << out.string() << " (" << std::filesystem::file_size(out) / 1024 << " KiB, boundary every "
            << strides.boundary << " steps, UAV series every " << strides.series << ") in " << SecondsSince(start) << " s";
  return written;
}

}  // namespace firetrack::workflow
