#include "workflow/commands.hpp"

#include <filesystem>

#include "config/config_reader.hpp"
#include "config/experiment_config.hpp"
#include "core/error.hpp"
#include "output/evaluation_output.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"
#include "workflow/flight.hpp"
#include "workflow/parallel.hpp"

namespace firetrack::workflow {

namespace {

constexpr const char* kBoundaryTarget = "control.boundary_target";

/// The scenarios the options name, with --uavs, --steps and --boundary-target applied, and
/// the set each belongs to ("train", "test" or "").
std::vector<std::pair<sim::Scenario, std::string>> ReadScenarios(const EvaluateRequest& o) {
  std::vector<std::pair<sim::Scenario, std::string>> out;
  if (!o.experiment.empty()) {
    const config::ExperimentConfig e = config::ReadExperiment(o.experiment);
    for (const auto& [names, set] : {std::pair{&e.train_scenarios, "train"}, std::pair{&e.test_scenarios, "test"}}) {
      for (const std::string& n : *names) out.emplace_back(config::ReadExperimentScenario(n, e), set);
    }
  } else {
    for (const std::string& n : o.scenarios) out.emplace_back(config::ReadScenario(n), "");
  }
  for (auto& [s, set] : out) ApplyOverrides({.uavs = o.uavs, .steps = o.steps, .physics_hz = 0.0, .boundary_target = o.boundary_target, .field_mode = ""}, s);
  return out;
}

}  // namespace

Written Evaluate(const EvaluateRequest& o, const ProgressSink& say) {
  if (o.scenarios.empty() == o.experiment.empty()) {
    throw core::InputError("", 0, "--scenarios", "give either --scenarios or --experiment");
  }
  // Read and check every input before anything is written.
  const core::Gains gains = config::ReadGains(o.gains);
  FlightResolver flight(o.flight);
  sim::RunContext context;
  sim::Batch batch;
  std::vector<output::EvaluationRow> rows;
  for (auto& [scenario, set] : ReadScenarios(o)) {
    sim::Job job;
    job.gains = gains;
    flight.Resolve(scenario, job, context);
    rows.push_back({nullptr, sim::ScenarioChoice(scenario, kBoundaryTarget), set, o.gains});
    job.scenario = context.AddScenario(std::move(scenario));
    batch.push_back(job);
  }
  output::PathPlan paths;
  paths.Input(o.gains, "--gains");
  paths.Input(o.experiment, "--experiment");
  for (const std::string& n : o.scenarios) paths.Input(n, "--scenarios");
  paths.Input(o.flight.airframe, "--airframe");
  paths.OutputDirectory(o.out, "--out", output::written::kEvaluate);
  paths.Check();
  output::StagedOutput staged(o.out);  // --out checked (and writable) before any run
  const std::filesystem::path& out = staged.out();

  Line(say) << "evaluate: " << batch.size() << " runs";
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(o.threads, say);
  exec::Executor& executor = *executor_owner;
  const std::vector<sim::RunResult> results = sim::RunBatch(
      context, batch, executor, BatchProgress(say, "evaluate", [&](std::size_t i) {
        return context.scenario(batch[i].scenario).name + ", " + sim::DynamicsName(batch[i].dynamics);
      }));
  for (std::size_t i = 0; i < results.size(); ++i) rows[i].result = &results[i];
  output::WriteEvaluationCsv(staged.dir() / "evaluation.csv", rows);
  Written written{staged.Commit()};
  for (const sim::RunResult& r : results) {
    Line line(say);
    line << "  " << r.metrics.scenario << ": ";
    if (!r.failure.empty()) {
      line << "failed: " << r.failure;
    } else {
      line << "coverage_final " << r.metrics.coverage_final << ", energy_remaining " << r.metrics.energy_remaining;
    }
  }
  Line(say) << "  wrote " << (out / "evaluation.csv").string();
  return written;
}

}  // namespace firetrack::workflow
