#include "workflow/commands.hpp"

#include <cstdio>
#include <filesystem>

#include "config/config_reader.hpp"
#include "config/gains_writer.hpp"
#include "output/atomic_file.hpp"
#include "output/evaluation_output.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "report/reproduction_report.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/reproduction.hpp"
#include "workflow/evolution.hpp"
#include "workflow/parallel.hpp"
#include "workflow/reproduction_files.hpp"

namespace firetrack::workflow {

namespace {

/// Every input of the experiment, read and checked before anything is written.
struct ReproductionInputs {
  config::ExperimentConfig experiment;
  std::vector<sim::Scenario> scenarios;  // training, then testing, then the transfer fires
  std::vector<sim::Airframe> airframes;  // rigid body: each scenario's, else empty
  core::Gains hand_tuned;
};

ReproductionInputs ReadInputs(const ReproduceRequest& o) {
  ReproductionInputs in;
  in.experiment = config::ReadExperiment(o.experiment);
  const config::ExperimentConfig& e = in.experiment;
  for (const auto* names : {&e.train_scenarios, &e.test_scenarios, &e.transfer_scenarios}) {
    for (const std::string& n : *names) in.scenarios.push_back(config::ReadExperimentScenario(n, e));
  }
  if (!o.kinematic_only) {
    for (const sim::Scenario& s : in.scenarios) in.airframes.push_back(config::ReadAirframe(s.rigid_body.airframe));
  }
  in.hand_tuned = config::ReadGains("hand-tuned");
  return in;
}

/// evaluation.csv (kinematic runs) or evaluation-rigid-body.csv (rigid-body runs).
void WriteRuns(const std::filesystem::path& path, const sim::RunContext& context, const sim::ReproductionPlan& plan,
               const std::vector<sim::RunResult>& results, const sim::ReproductionOptions& settings, bool rigid) {
  const std::size_t transfer_from = context.scenario_count() - settings.transfer_count;
  std::vector<output::EvaluationRow> rows;
  for (std::size_t j = 0; j < plan.keys.size(); ++j) {
    const sim::PlanKey& k = plan.keys[j];
    if ((k.dynamics == sim::Dynamics::kRigidBody) != rigid) continue;
    rows.push_back({&results[j], sim::ScenarioChoice(sim::JobScenario(context, plan.batch[j]), "control.boundary_target"),
                    k.scenario < settings.train_count ? "train" : k.scenario < transfer_from ? "test" : "transfer",
                    k.gains == sim::PlanGains::kBalanced ? "balanced" : "hand-tuned"});
  }
  if (!rows.empty()) output::WriteEvaluationCsv(path, rows);
}

report::EvolutionFacts Facts(const EvolutionSummary& evo) {
  const optimizer::Individual& b = evo.front.at(static_cast<std::size_t>(evo.balanced));
  return {evo.front.size(), b.coverage, b.energy_remaining,
          evo.front.empty() ? 0.0 : evo.front.front().energy_remaining - evo.front.back().energy_remaining,
          evo.evaluations};
}

}  // namespace

Written Reproduce(const ReproduceRequest& o, const ProgressSink& say) {
  const auto start = Clock::now();
  ReproductionInputs in = ReadInputs(o);
  const config::ExperimentConfig& e = in.experiment;
  output::PathPlan paths;
  paths.Input(o.experiment, "--experiment");
  paths.OutputDirectory(o.out, "--out", output::written::kReproduce, output::written::kReproduceSubdirectories);
  paths.Check();
  output::StagedOutput staged(o.out);  // --out checked (and writable) before any run; filled at the end
  const std::filesystem::path& out = staged.dir();
  output::EnsureDirectory(out / "evolve");
  output::EnsureDirectory(out / "figures");
  report::ReproductionTimes times;

  // 1. Evolve on the training scenarios.
  const EvolutionSummary evo = EvolveExperiment(e, o.threads, false, out / "evolve", "reproduce: evolve", say);
  times.training_fires_s = evo.fire_history_s;
  times.evolution_s = evo.evolution_s;
  const optimizer::Individual& balanced = evo.front.at(static_cast<std::size_t>(evo.balanced));
  output::WriteFileAtomic(out / "balanced.yaml", config::GainsYaml(balanced.gains, e.name + "-balanced",
                                                           "balanced solution of firetrack reproduce, experiment " +
                                                               e.name + ", seed " + std::to_string(e.optimizer.nsga2.seed)));

  // 2. Every other run in one batch: the plan's job table.
  const auto fire_start = Clock::now();
  sim::RunContext context;
  sim::ReproductionOptions settings{e.uav_count, e.ablation_uav_count, e.train_scenarios.size(), balanced.gains,
                                     in.hand_tuned, !o.kinematic_only, {}, !o.no_replay};
  settings.replicates = o.replicates;
  settings.rigid_replicates = o.rigid_body_replicates;
  settings.smooth_rigid_body = true;  // the main fleet's rigid-body runs in both field modes
  settings.transfer_count = e.transfer_scenarios.size();
  for (sim::Scenario& s : in.scenarios) context.AddScenario(std::move(s));
  for (sim::Airframe& a : in.airframes) settings.airframes.push_back(static_cast<int>(context.AddAirframe(std::move(a))));
  times.all_fires_s = SecondsSince(fire_start);
  const sim::ReproductionPlan plan = sim::PlanReproduction(context, settings);
  times.runs = plan.batch.size();
  for (const sim::Job& job : plan.batch) times.rigid_body_runs += job.dynamics == sim::Dynamics::kRigidBody ? 1 : 0;
  Line(say) << "reproduce: " << times.runs << " runs (" << times.rigid_body_runs << " rigid body) in one batch";
  const auto runs_start = Clock::now();
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(o.threads, say);
  exec::Executor& executor = *executor_owner;
  const std::vector<sim::RunResult> results =
      sim::RunBatch(context, plan.batch, executor, BatchProgress(say, "reproduce", [&](std::size_t j) {
        const sim::PlanKey& k = plan.keys[j];
        return context.scenario(k.scenario).name + ", " + std::to_string(k.uav_count) + " UAVs, " +
               sim::DynamicsName(k.dynamics);
      }, 5));
  times.runs_s = SecondsSince(runs_start);
  WriteRuns(out / "evaluation.csv", context, plan, results, settings, false);
  WriteRuns(out / "evaluation-rigid-body.csv", context, plan, results, settings, true);

  // 3. Figures, 4. the report.
  const auto figures_start = Clock::now();
  RenderReproductionFigures(out / "figures", context, settings, plan, results);
  times.figures_s = SecondsSince(figures_start);
  times.total_s = SecondsSince(start);
  const sim::ReproductionSummary summary = sim::SummariseReproduction(context, settings, plan, results);
  output::WriteFileAtomic(out / "report.md", report::ReproductionMarkdown(e, Facts(evo), summary, times));
  Written written{staged.Commit()};
  char line[512];
  std::snprintf(line, sizeof line,
                "reproduce: time: training fires %.1f s, evolution %.1f s, all fires %.1f s, %zu runs %.1f s, figures "
                "%.1f s, total %.1f s",
                times.training_fires_s, times.evolution_s, times.all_fires_s, times.runs, times.runs_s, times.figures_s,
                times.total_s);
  say(line);
  Line(say) << "reproduce: wrote " << (staged.out() / "report.md").string();
  return written;
}

}  // namespace firetrack::workflow
