#pragma once
// The options simulate and evaluate share for choosing the dynamics and the energy model:
// --dynamics, --airframe, --physics-hz and --energy, and what they make of a scenario's job.

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/scenario.hpp"

namespace firetrack::app {

struct FlightOptions {
  std::string dynamics = "kinematic";  // "kinematic" | "rigid-body"
  std::string airframe;                // empty: each scenario's rigid_body.airframe
  double physics_hz = 0.0;             // 0: each scenario's rigid_body.physics_hz
  std::string energy;                  // "idealised" | "physical"; empty: physical for rigid body, else idealised
  std::string field_mode;              // "paper" | "smooth"; empty: each scenario's control.field_mode
};

/// Registers --dynamics, --airframe, --physics-hz, --energy and --field-mode on `cmd`.
void AddFlightOptions(CLI::App& cmd, FlightOptions& options);

/// Turns the options into each scenario's flight: reads every airframe once (into the run
/// context) and hands out its index.
class FlightResolver {
 public:
  /// Throws core::InputError for --energy physical without --dynamics rigid-body.
  explicit FlightResolver(const FlightOptions& options);

  /// Applies --physics-hz and --field-mode to `scenario`, checks the scenario so changed (core::InputError
  /// naming the scenario file and the key), and sets `job`'s dynamics, energy model and (rigid
  /// body) airframe: --airframe, else the scenario's, read on first use into `context`
  /// (core::InputError if bad). Call before anything is written.
  void Resolve(sim::Scenario& scenario, sim::Job& job, sim::RunContext& context);

 private:
  FlightOptions options_;
  sim::Dynamics dynamics_;
  sim::EnergyModel energy_;
  std::vector<std::pair<std::string, int>> airframes_;  // name or path -> index in the context
};

}  // namespace firetrack::app
