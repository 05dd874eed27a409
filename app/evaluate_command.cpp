#include "app/evaluate_command.hpp"

#include <filesystem>
#include <iostream>

#include "app/cli_checks.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "app/parallel.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "config/config_reader.hpp"
#include "output/evaluation_output.hpp"
#include "config/experiment_config.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::app {

CLI::App* AddEvaluateCommand(CLI::App& app, EvaluateOptions& o) {
  CLI::App* cmd = app.add_subcommand("evaluate", "Fly one gains file on several scenarios");
  cmd->add_option("--gains", o.gains, "Gains name (hand-tuned, paper-balanced) or YAML file")->required()->check(NonEmpty());
  auto* scenarios = cmd->add_option("--scenarios", o.scenarios, "Scenario names or files, comma separated");
  auto* experiment =
      cmd->add_option("--experiment", o.experiment, "Experiment: its train and test scenarios")->check(NonEmpty());
  scenarios->excludes(experiment);
  cmd->add_option("--uavs", o.uavs, "Number of UAVs")->check(IntegerIn(1, 200));
  cmd->add_option("--steps", o.steps, "Number of steps")->check(IntegerIn(1, 1000000));
  cmd->add_option("--boundary-target", o.boundary_target, "Override the scenarios' boundary target")
      ->check(OneOf({"nearest", "centroid"}));
  cmd->add_option("--threads", o.threads, "Threads (default: one per core)")->check(ThreadCount());
  AddFlightOptions(*cmd, o.flight);
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->required();
  return cmd;
}

namespace {

constexpr const char* kBoundaryTarget = "control.boundary_target";

/// The scenarios the options name, with --uavs, --steps and --boundary-target applied, and
/// the set each belongs to ("train", "test" or "").
std::vector<std::pair<sim::Scenario, std::string>> ReadScenarios(const EvaluateOptions& o) {
  std::vector<std::pair<sim::Scenario, std::string>> out;
  if (!o.experiment.empty()) {
    const config::ExperimentConfig e = config::ReadExperiment(o.experiment);
    for (const auto& [names, set] : {std::pair{&e.train_scenarios, "train"}, std::pair{&e.test_scenarios, "test"}}) {
      for (const std::string& n : *names) out.emplace_back(config::ReadExperimentScenario(n, e, o.uavs, o.steps), set);
    }
  } else {
    for (const std::string& n : o.scenarios) {
      sim::Scenario s = config::ReadScenario(n);
      if (o.uavs > 0) s.fleet.uav_count = o.uavs;
      if (o.steps > 0) s.steps = o.steps;
      out.emplace_back(std::move(s), "");
    }
  }
  if (!o.boundary_target.empty()) {
    for (auto& [s, set] : out) sim::SetScenarioChoice(s, kBoundaryTarget, o.boundary_target);
  }
  return out;
}

}  // namespace

void RunEvaluate(const EvaluateOptions& options) {
  EvaluateOptions o = options;
  o.scenarios = SplitList(options.scenarios, "--scenarios");  // "a,,b" refused, not read as "a,b"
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

  std::cerr << "evaluate: " << batch.size() << " runs\n";
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(o.threads);
  exec::Executor& executor = *executor_owner;
  const std::vector<sim::RunResult> results = sim::RunBatch(
      context, batch, executor, BatchProgress("evaluate", [&](std::size_t i) {
        return context.scenario(batch[i].scenario).name + ", " + sim::DynamicsName(batch[i].dynamics);
      }));
  for (std::size_t i = 0; i < results.size(); ++i) rows[i].result = &results[i];
  output::WriteEvaluationCsv(staged.dir() / "evaluation.csv", rows);
  staged.Commit();
  for (const sim::RunResult& r : results) {
    std::cerr << "  " << r.metrics.scenario << ": ";
    if (!r.failure.empty()) {
      std::cerr << "failed: " << r.failure << "\n";
    } else {
      std::cerr << "coverage_final " << r.metrics.coverage_final << ", energy_remaining " << r.metrics.energy_remaining
                << "\n";
    }
  }
  std::cerr << "  wrote " << (out / "evaluation.csv").string() << "\n";
}

}  // namespace firetrack::app
