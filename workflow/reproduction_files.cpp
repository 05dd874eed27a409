#include "workflow/reproduction_files.hpp"

#include "plot/run_figures.hpp"
#include "replay/replay.hpp"
#include "report/reproduction_report.hpp"
#include "sim/batch.hpp"

namespace firetrack::workflow {

void RenderReproductionFigures(const std::filesystem::path& dir, const sim::RunContext& context,
                               const sim::ReproductionOptions& settings, const sim::ReproductionPlan& plan,
                               const std::vector<sim::RunResult>& results) {
  for (std::size_t j = 0; j < plan.batch.size(); ++j) {
    const sim::PlanKey& key = plan.keys[j];
    const sim::RunResult& r = results[j];
    // The figures show replicate 0 of the paper field's runs (the smooth rigid-body runs are
    // in the report's chatter table).
    if (!r.failure.empty() || key.gains != sim::PlanGains::kBalanced || key.target != control::BoundaryTarget::kNearest ||
        key.replicate != 0 || key.field_mode != control::FieldMode::kPaper) {
      continue;
    }
    const std::string stem = report::FigureStem(context.scenario(key.scenario).name, key.uav_count);
    if (key.dynamics == sim::Dynamics::kKinematic) {
      const sim::Scenario scenario = sim::JobScenario(context, plan.batch[j]);
      plot::RenderRunFigure(dir / (stem + ".png"), dir / (stem + ".svg"), scenario, context.history(key.scenario), r);
      if (!r.trajectory.empty()) {
        replay::WriteReplay(dir / ("replay-" + stem + ".html"), {scenario, context.history(key.scenario), r.metrics, r.trajectory});
      }
    } else if (key.uav_count == settings.uav_count) {
      plot::RenderEnergyFigure(dir / ("energy-" + stem + ".png"), dir / ("energy-" + stem + ".svg"), r.metrics,
                         r.fleet_energy);
    }
  }
}

}  // namespace firetrack::workflow
