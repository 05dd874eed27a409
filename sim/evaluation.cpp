#include "sim/evaluation.hpp"

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

void ScenarioSet::Add(Scenario scenario) {
  histories_.push_back(std::make_unique<const fire::FireHistory>(scenario.fire, scenario.aoi,
                                                                 scenario.steps, scenario.dt_s));
  scenarios_.push_back(std::move(scenario));
}

RunMetrics EvaluateScenario(const Scenario& scenario, const fire::FireHistory& history,
                            const core::Gains& gains) {
  return Fly(scenario, gains, history, FlightModel{}).metrics;
}

MeanObjectives EvaluateMean(const ScenarioSet& set, const core::Gains& gains) {
  MeanObjectives mean;
  if (set.size() == 0) return mean;
  // Scenarios in parallel (inside the caller's TBB arena, so a 1-thread evaluator stays on
  // one thread); results by index and summed in scenario order, so the bits do not depend
  // on the thread count. A run that stops with a RunError contributes FC = RE = 0.
  struct Outcome {
    double coverage = 0.0;
    double energy_remaining = 0.0;
    bool failed = false;
  };
  std::vector<Outcome> outcomes(set.size());
  tbb::parallel_for(std::size_t{0}, set.size(), [&](std::size_t i) {
    try {
      const RunMetrics m = EvaluateScenario(set.scenario(i), set.history(i), gains);
      outcomes[i] = {m.coverage_final, m.energy_remaining, false};
    } catch (const core::RunError&) {
      outcomes[i].failed = true;
    }
  });
  for (const Outcome& o : outcomes) {
    mean.coverage += o.coverage;
    mean.energy_remaining += o.energy_remaining;
    mean.failed_runs += o.failed ? 1 : 0;
  }
  mean.coverage /= static_cast<double>(set.size());
  mean.energy_remaining /= static_cast<double>(set.size());
  return mean;
}

}  // namespace firetrack::sim
