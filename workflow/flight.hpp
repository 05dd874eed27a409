#pragma once
// What a FlightRequest (--dynamics, --airframe, --physics-hz, --energy, --field-mode) makes
// of each scenario's job, for simulate and evaluate.

#include <string>
#include <utility>
#include <vector>

#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/scenario.hpp"
#include "workflow/requests.hpp"

namespace firetrack::workflow {

/// Turns the options into each scenario's flight: reads every airframe once (into the run
/// context) and hands out its index.
class FlightResolver {
 public:
  /// Throws core::InputError for --energy physical without --dynamics rigid-body.
  explicit FlightResolver(const FlightRequest& options);

  /// Applies --physics-hz and --field-mode to `scenario`, checks the scenario so changed (core::InputError
  /// naming the scenario file and the key), and sets `job`'s dynamics, energy model and (rigid
  /// body) airframe: --airframe, else the scenario's, read on first use into `context`
  /// (core::InputError if bad). Call before anything is written.
  void Resolve(sim::Scenario& scenario, sim::Job& job, sim::RunContext& context);

 private:
  FlightRequest options_;
  sim::Dynamics dynamics_;
  sim::EnergyModel energy_;
  std::vector<std::pair<std::string, int>> airframes_;  // name or path -> index in the context
};

}  // namespace firetrack::workflow
