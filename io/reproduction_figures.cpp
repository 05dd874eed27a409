#include "io/reproduction_report.hpp"
#include "io/replay.hpp"
#include "io/simulation_output.hpp"
#include "sim/batch.hpp"

namespace firetrack::io {

void RenderReproductionFigures(const std::filesystem::path& dir, const sim::RunContext& context,
                               const sim::ReproductionSettings& settings, const sim::ReproductionPlan& plan,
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
    const std::string stem = FigureStem(context.scenario(key.scenario).name, key.uav_count);
    if (key.dynamics == sim::Dynamics::kKinematic) {
      const sim::Scenario scenario = sim::JobScenario(context, plan.batch[j]);
      RenderRunFigure(dir / (stem + ".png"), dir / (stem + ".svg"), scenario, context.history(key.scenario), r);
      if (!r.trajectory.empty()) {
        WriteReplay(dir / ("replay-" + stem + ".html"), {scenario, context.history(key.scenario), r.metrics, r.trajectory});
      }
    } else if (key.uav_count == settings.uav_count) {
      RenderEnergyFigure(dir / ("energy-" + stem + ".png"), dir / ("energy-" + stem + ".svg"), r.metrics,
                         r.fleet_energy);
    }
  }
}

}  // namespace firetrack::io
