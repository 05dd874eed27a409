#pragma once
// The options simulate and evaluate share for choosing the dynamics and the energy model:
// --dynamics, --airframe, --physics-hz and --energy, and the airframes they resolve to.

#include <deque>
#include <string>

#include <CLI/CLI.hpp>

#include "sim/airframe.hpp"
#include "sim/flight_model.hpp"
#include "sim/scenario.hpp"

namespace firetrack::app {

struct FlightOptions {
  std::string dynamics = "kinematic";  // "kinematic" | "rigid-body"
  std::string airframe;                // empty: each scenario's rigid_body.airframe
  double physics_hz = 0.0;             // 0: each scenario's rigid_body.physics_hz
  std::string energy;                  // "idealised" | "physical"; empty: physical for rigid body, else idealised
};

/// Registers --dynamics, --airframe, --physics-hz and --energy on `cmd`.
void AddFlightOptions(CLI::App& cmd, FlightOptions& options);

/// Airframes read for a command's scenarios, each once; pointers into it stay valid.
class AirframeCache {
 public:
  /// The airframe named by `name_or_path`, read on first use (core::InputError if bad).
  const sim::Airframe& Get(const std::string& name_or_path);

 private:
  std::deque<std::pair<std::string, sim::Airframe>> airframes_;
};

/// Applies --physics-hz to `scenario` and returns the flight model the options choose for
/// it; rigid body reads the airframe (--airframe, else the scenario's) into `cache`.
/// Call before writing anything: a bad airframe, or --energy physical without rigid-body
/// dynamics, is an InputError.
sim::FlightModel ResolveFlight(const FlightOptions& options, sim::Scenario& scenario, AirframeCache& cache);

}  // namespace firetrack::app
