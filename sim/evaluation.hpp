#pragma once
// Evaluating one gains set over several scenarios (paper Algorithm 2): each scenario's fire
// history is built once and shared read-only by every evaluation, on any thread.

#include <memory>
#include <vector>

#include "core/gains.hpp"
#include "fire/fire_history.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

/// Scenarios with their fire histories. Immutable once built; safe to share across threads.
class ScenarioSet {
 public:
  /// Builds the fire history of `scenario` and adds both.
  void Add(Scenario scenario);

  std::size_t size() const { return scenarios_.size(); }
  const Scenario& scenario(std::size_t i) const { return scenarios_[i]; }
  const fire::FireHistory& history(std::size_t i) const { return *histories_[i]; }

 private:
  std::vector<Scenario> scenarios_;
  std::vector<std::unique_ptr<const fire::FireHistory>> histories_;
};

/// One kinematic, idealised-energy run. Throws core::RunError like Fly.
RunMetrics EvaluateScenario(const Scenario& scenario, const fire::FireHistory& history,
                            const core::Gains& gains);

/// FC and RE averaged over a set (Algorithm 2, lines 12-16).
struct MeanObjectives {
  double coverage = 0.0;          // mean coverage_final
  double energy_remaining = 0.0;  // mean energy_remaining
  int failed_runs = 0;            // runs that stopped with a RunError: counted as FC = RE = 0
};

/// Scenarios run in parallel on the calling TBB arena; the result does not depend on it.
MeanObjectives EvaluateMean(const ScenarioSet& set, const core::Gains& gains);

}  // namespace firetrack::sim
