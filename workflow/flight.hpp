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

/// The command-line options that replace a scenario's keys (0 or empty: keep the file's):
/// --uavs, --steps, --physics-hz, --boundary-target and --field-mode.
struct ScenarioOverrides {
  int uavs = 0;                 // fleet.uav_count
  int steps = 0;                // steps
  double physics_hz = 0.0;      // rigid_body.physics_hz
  std::string boundary_target;  // control.boundary_target
  std::string field_mode;       // control.field_mode
};

/// Applies `overrides` to `scenario`, in one place and through the keys' parameter paths
/// (sim/parameter_paths.hpp), as a study's row would set them. Does not check the result:
/// FlightResolver::Resolve (or the caller) does, naming the scenario file.
void ApplyOverrides(const ScenarioOverrides& overrides, sim::Scenario& scenario);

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
