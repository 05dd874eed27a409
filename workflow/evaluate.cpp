#include "workflow/commands.hpp"

#include <filesystem>

#include "output/evaluation_output.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"
#include "workflow/parallel.hpp"
#include "workflow/runs.hpp"

namespace firetrack::workflow {

namespace {

constexpr const char* kBoundaryTarget = "control.boundary_target";

}  // namespace

Written Evaluate(const EvaluateRequest& o, const ProgressSink& say) {
  // Read and check every input before anything is written.
  sim::RunContext context;
  sim::Batch batch;
  std::vector<output::EvaluationRow> rows;
  for (EvaluationRun& r : ReadEvaluation(o, {}, context)) {
    rows.push_back({nullptr, sim::ScenarioChoice(r.run.scenario, kBoundaryTarget), r.set, o.gains});
    r.run.job.scenario = context.AddScenario(std::move(r.run.scenario));
    batch.push_back(std::move(r.run.job));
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
