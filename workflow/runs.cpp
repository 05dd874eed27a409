#include "workflow/runs.hpp"

#include <chrono>
#include <stdexcept>

#include "config/config_reader.hpp"
#include "config/experiment_config.hpp"
#include "core/error.hpp"
#include "fire/fire_history.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/study.hpp"
#include "workflow/flight.hpp"
#include "workflow/parallel.hpp"

namespace firetrack::workflow {

namespace {

constexpr std::string_view kScenarioPrefix = "scenario.";

void RequireChoice(bool known, std::string_view key, const std::string& value, const char* choices) {
  if (!known) throw core::InputError("", 0, std::string(key), "expected " + std::string(choices) + ", got '" + value + "'");
}

// The request's names that the command line's parser checks (its choices): a library caller's
// are checked here.
void CheckRequest(const SimulateRequest& r) {
  RequireChoice(sim::ParseDynamics(r.flight.dynamics).has_value(), "dynamics", r.flight.dynamics,
                "kinematic or rigid-body");
  RequireChoice(r.flight.energy.empty() || sim::ParseEnergyModel(r.flight.energy).has_value(), "energy",
                r.flight.energy, "idealised or physical");
  RequireChoice(r.flight.field_mode.empty() || sim::ParseFieldMode(r.flight.field_mode).has_value(), "field_mode",
                r.flight.field_mode, "paper or smooth");
  const core::Range uavs = KeyRange(KeyFile::kScenario, "fleet.uav_count");
  const core::Range steps = KeyRange(KeyFile::kScenario, "steps");
  if (r.uavs != 0 && !uavs.Contains(r.uavs)) throw core::InputError("", 0, "uavs", "expected " + uavs.ToString() + " or 0 (the scenario's)");
  if (r.steps != 0 && !steps.Contains(r.steps)) throw core::InputError("", 0, "steps", "expected " + steps.ToString() + " or 0 (the scenario's)");
  if (r.replicate < 0 || r.replicate > kWindMaxReplicate) {
    throw core::InputError("", 0, "replicate", "expected 0 .. " + std::to_string(kWindMaxReplicate));
  }
  if (r.flight.physics_hz != 0.0 && !KeyRange(KeyFile::kScenario, "rigid_body.physics_hz").Contains(r.flight.physics_hz)) {
    throw core::InputError("", 0, "physics_hz", "expected " + KeyRange(KeyFile::kScenario, "rigid_body.physics_hz").ToString() + " or 0");
  }
}

// One setting applied: to the scenario, the gains, or (checked on a copy now) the job's airframe.
void Apply(const Setting& s, sim::Scenario& scenario, sim::Job& job, bool rigid) {
  if (sim::IsAirframePath(s.path)) {
    if (!rigid) throw std::invalid_argument("sets an airframe key; a kinematic run flies none (dynamics='rigid-body')");
    if (!s.name.empty()) throw std::invalid_argument("expected a number, got '" + s.name + "'");
    job.overrides.push_back({s.path, s.number});
    return;
  }
  if (const int gene = sim::GainsPathGene(s.path); gene >= 0) {
    if (!s.name.empty()) throw std::invalid_argument("expected a number, got '" + s.name + "'");
    std::vector<double> genes = job.gains.ToGenes();
    genes[gene] = s.number;
    if (!(s.number >= core::Gains::LowerBound(gene) && s.number <= core::Gains::UpperBound(gene))) {
      throw std::invalid_argument("expected [" + core::FormatNumber(core::Gains::LowerBound(gene)) + ", " +
                                  core::FormatNumber(core::Gains::UpperBound(gene)) + "], got " + core::FormatNumber(s.number));
    }
    job.gains = core::Gains::FromGenes(genes);
    return;
  }
  const std::string_view path = std::string_view(s.path).starts_with(kScenarioPrefix)
                                    ? std::string_view(s.path).substr(kScenarioPrefix.size())
                                    : std::string_view(s.path);
  if (!s.name.empty()) {
    sim::SetScenarioChoice(scenario, path, s.name);
  } else {
    sim::SetScenarioValue(scenario, path, s.number);
  }
}

// Applies `settings` to a run (ReadRun's rules), naming kSettingsSource and the path.
void ApplySettings(std::span<const Setting> settings, sim::Scenario& scenario, sim::Job& job, bool rigid) {
  for (const Setting& s : settings) {
    try {
      Apply(s, scenario, job, rigid);
    } catch (const std::invalid_argument& e) {
      throw core::InputError(kSettingsSource, 0, s.path, e.what());
    }
  }
}

// The airframe settings of a rigid-body run on a copy of its airframe, and the airframe so
// changed checked, before any run (sim::RunJob applies them again to its own copy).
void CheckAirframeSettings(const sim::Job& job, const sim::RunContext& context) {
  if (job.dynamics != sim::Dynamics::kRigidBody) return;
  sim::Airframe airframe = context.airframe(static_cast<std::size_t>(job.airframe));
  for (const sim::Override& o : job.overrides) {
    try {
      sim::ApplyAirframeOverride(o, airframe);
    } catch (const std::invalid_argument& e) {
      throw core::InputError(kSettingsSource, 0, o.path, e.what());
    }
  }
  if (const core::Verdict v = sim::AirframeVerdict(airframe)) {
    throw core::InputError(kSettingsSource, 0, v->keys.empty() ? "" : "airframe." + v->keys.front(), v->message);
  }
}

}  // namespace

ResolvedRun ReadRun(const SimulateRequest& request, std::span<const Setting> settings, sim::RunContext& context) {
  CheckRequest(request);
  ResolvedRun run{config::ReadScenario(request.scenario), {}};
  if (!request.gains.empty()) run.job.gains = config::ReadGains(request.gains);  // else all zero (an environment's)
  run.job.record = {.trajectory = true, .tracks = true};
  run.job.replicate = request.replicate;
  ApplyOverrides({.uavs = request.uavs, .steps = request.steps, .physics_hz = 0.0, .boundary_target = "", .field_mode = ""},
                 run.scenario);
  const bool rigid = sim::ParseDynamics(request.flight.dynamics) == sim::Dynamics::kRigidBody;
  ApplySettings(settings, run.scenario, run.job, rigid);
  FlightResolver(request.flight).Resolve(run.scenario, run.job, context);
  CheckAirframeSettings(run.job, context);
  return run;
}

PreparedBatch PrepareBatch(std::span<const RunSpec> specs) {
  PreparedBatch batch;
  std::vector<sim::Scenario> scenarios;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    try {
      ResolvedRun run = ReadRun(specs[i].request, specs[i].settings, batch.context);
      run.job.record = {.trajectory = specs[i].record_trajectory, .tracks = false};
      scenarios.push_back(std::move(run.scenario));
      batch.jobs.push_back(std::move(run.job));
    } catch (const core::InputError& e) {
      if (specs.size() == 1) throw;
      throw core::InputError(e.file(), e.line(), e.key(), "run " + std::to_string(i) + ": " + e.message());
    }
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    batch.jobs[i].scenario = batch.context.AddScenario(std::move(scenarios[i]));
    batch.fire_history_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    batch.fire_digest.push_back(fire::FireDigest(batch.context.history(batch.jobs[i].scenario)));
  }
  return batch;
}

std::vector<EvaluationRun> ReadEvaluation(const EvaluateRequest& o, std::span<const Setting> settings,
                                          sim::RunContext& context) {
  if (o.scenarios.empty() == o.experiment.empty()) {
    throw core::InputError("", 0, "--scenarios", "give either --scenarios or --experiment");
  }
  const core::Gains gains = config::ReadGains(o.gains);
  FlightResolver flight(o.flight);
  std::vector<std::pair<sim::Scenario, std::string>> scenarios;
  if (!o.experiment.empty()) {
    const config::ExperimentConfig e = config::ReadExperiment(o.experiment);
    for (const auto& [names, set] : {std::pair{&e.train_scenarios, "train"}, std::pair{&e.test_scenarios, "test"},
                                     std::pair{&e.transfer_scenarios, "transfer"}}) {
      for (const std::string& n : *names) scenarios.emplace_back(config::ReadExperimentScenario(n, e), set);
    }
  } else {
    for (const std::string& n : o.scenarios) scenarios.emplace_back(config::ReadScenario(n), "");
  }
  const bool rigid = sim::ParseDynamics(o.flight.dynamics) == sim::Dynamics::kRigidBody;
  std::vector<EvaluationRun> out;
  for (auto& [scenario, set] : scenarios) {
    ApplyOverrides({.uavs = o.uavs, .steps = o.steps, .physics_hz = 0.0, .boundary_target = o.boundary_target, .field_mode = ""},
                   scenario);
    EvaluationRun r{{std::move(scenario), {}}, set};
    r.run.job.gains = gains;
    ApplySettings(settings, r.run.scenario, r.run.job, rigid);
    flight.Resolve(r.run.scenario, r.run.job, context);
    CheckAirframeSettings(r.run.job, context);
    out.push_back(std::move(r));
  }
  return out;
}

PreparedBatch PrepareEvaluation(const EvaluateRequest& request, std::span<const Setting> settings,
                                std::vector<std::string>& sets) {
  PreparedBatch batch;
  std::vector<EvaluationRun> runs = ReadEvaluation(request, settings, batch.context);
  for (EvaluationRun& r : runs) {
    const auto start = std::chrono::steady_clock::now();
    r.run.job.scenario = batch.context.AddScenario(std::move(r.run.scenario));
    batch.fire_history_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    batch.fire_digest.push_back(fire::FireDigest(batch.context.history(r.run.job.scenario)));
    batch.jobs.push_back(std::move(r.run.job));
    sets.push_back(r.set);
  }
  return batch;
}

std::vector<sim::RunResult> RunPreparedBatch(const PreparedBatch& batch, unsigned threads,
                                             const std::function<void(std::size_t, std::size_t)>& progress,
                                             const std::atomic<bool>* stop) {
  const std::unique_ptr<exec::Executor> executor = MakeExecutor(threads, [](const std::string&) {});
  exec::ProgressFunction report;
  if (progress) report = [&](std::size_t done, std::size_t total, std::size_t) { progress(done, total); };
  return sim::RunBatch(batch.context, batch.jobs, *executor, report, stop);
}

}  // namespace firetrack::workflow
