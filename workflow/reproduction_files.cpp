#include "workflow/reproduction_files.hpp"

#include "plot/run_figures.hpp"
#include "replay/replay.hpp"
#include "report/reproduction_report.hpp"
#include "sim/batch.hpp"

namespace firetrack::workflow {

namespace {

// compare-STEM.html per scenario: the main fleet's kinematic run beside its rigid-body runs
// in the paper field and (when flown) the smooth one, under one time cursor (the two
// comparisons report.md discusses: kinematic against rigid body, paper against smooth field).
void WriteComparisons(const std::filesystem::path& dir, const sim::RunContext& context,
                      const sim::ReproductionOptions& settings, const sim::ReproductionPlan& plan,
                      const std::vector<sim::RunResult>& results) {
  struct Entry {
    sim::Dynamics dynamics;
    sim::EnergyModel energy;
    control::FieldMode field_mode;
    const char* name;
  };
  const Entry entries[] = {{sim::Dynamics::kKinematic, sim::EnergyModel::kIdealised, control::FieldMode::kPaper, "kinematic"},
                           {sim::Dynamics::kRigidBody, sim::EnergyModel::kPhysical, control::FieldMode::kPaper, "rigid body, paper field"},
                           {sim::Dynamics::kRigidBody, sim::EnergyModel::kPhysical, control::FieldMode::kSmooth, "rigid body, smooth field"}};
  for (std::size_t scenario = 0; scenario < context.scenario_count(); ++scenario) {
    std::vector<sim::Scenario> scenarios;
    scenarios.reserve(std::size(entries));  // the sources refer to them
    std::vector<replay::ReplaySource> sources;
    for (const Entry& e : entries) {
      sim::PlanKey key{.scenario = scenario, .uav_count = settings.uav_count, .dynamics = e.dynamics, .energy = e.energy,
                       .field_mode = e.field_mode};
      std::size_t j = 0;
      try {
        j = plan.Index(key);
      } catch (const std::out_of_range&) {
        continue;  // not flown (no smooth-field runs)
      }
      const sim::RunResult& r = results[j];
      if (!r.failure.empty() || r.trajectory.empty()) continue;
      scenarios.push_back(sim::JobScenario(context, plan.batch[j]));
      replay::ReplaySource source{scenarios.back(), context.history(scenario), r.metrics, r.trajectory};
      source.name = e.name;
      source.gains = "balanced";
      sources.push_back(std::move(source));
    }
    if (sources.size() < 2) continue;
    const std::string stem = report::FigureStem(context.scenario(scenario).name, settings.uav_count);
    replay::WriteReplay(dir / ("compare-" + stem + ".html"), sources);
  }
}

}  // namespace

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
        replay::ReplaySource source{scenario, context.history(key.scenario), r.metrics, r.trajectory};
        source.gains = "balanced";
        replay::WriteReplay(dir / ("replay-" + stem + ".html"), source);
      }
    } else if (key.uav_count == settings.uav_count) {
      plot::RenderEnergyFigure(dir / ("energy-" + stem + ".png"), dir / ("energy-" + stem + ".svg"), r.metrics,
                         r.fleet_energy);
    }
  }
  if (settings.replays && settings.rigid_body) WriteComparisons(dir, context, settings, plan, results);
}

}  // namespace firetrack::workflow
