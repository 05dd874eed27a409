#include "sim/evaluation.hpp"

#include "core/error.hpp"
#include "dynamics/kinematic_fleet.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

void ScenarioSet::Add(Scenario scenario) {
  histories_.push_back(std::make_unique<const fire::FireHistory>(scenario.fire, scenario.aoi,
                                                                 scenario.steps, scenario.dt_s));
  scenarios_.push_back(std::move(scenario));
}

RunMetrics EvaluateScenario(const Scenario& scenario, const fire::FireHistory& history,
                            const core::Gains& gains) {
  dynamics::KinematicFleet fleet;
  return RunSimulation(scenario, gains, history, fleet).metrics;
}

MeanObjectives EvaluateMean(const ScenarioSet& set, const core::Gains& gains) {
  MeanObjectives mean;
  if (set.size() == 0) return mean;
  for (std::size_t i = 0; i < set.size(); ++i) {
    try {
      const RunMetrics m = EvaluateScenario(set.scenario(i), set.history(i), gains);
      mean.coverage += m.coverage_final;
      mean.energy_remaining += m.energy_remaining;
    } catch (const core::RunError&) {
      ++mean.failed_runs;  // contributes FC = RE = 0
    }
  }
  mean.coverage /= static_cast<double>(set.size());
  mean.energy_remaining /= static_cast<double>(set.size());
  return mean;
}

}  // namespace firetrack::sim
