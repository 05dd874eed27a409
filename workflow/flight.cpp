#include "workflow/flight.hpp"

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::workflow {

void ApplyOverrides(const ScenarioOverrides& o, sim::Scenario& scenario) {
  if (o.uavs > 0) sim::SetScenarioValue(scenario, "fleet.uav_count", o.uavs);
  if (o.steps > 0) sim::SetScenarioValue(scenario, "steps", o.steps);
  if (o.physics_hz > 0.0) sim::SetScenarioValue(scenario, "rigid_body.physics_hz", o.physics_hz);
  if (!o.boundary_target.empty()) sim::SetScenarioChoice(scenario, "control.boundary_target", o.boundary_target);
  if (!o.field_mode.empty()) sim::SetScenarioChoice(scenario, "control.field_mode", o.field_mode);
}

FlightResolver::FlightResolver(const FlightRequest& o)
    : options_(o), dynamics_(sim::ParseDynamics(o.dynamics).value_or(sim::Dynamics::kKinematic)) {
  const bool rigid = dynamics_ == sim::Dynamics::kRigidBody;
  energy_ = sim::ParseEnergyModel(o.energy).value_or(rigid ? sim::EnergyModel::kPhysical : sim::EnergyModel::kIdealised);
  if (!rigid && energy_ == sim::EnergyModel::kPhysical) {
    throw core::InputError("", 0, "--energy", "physical energy needs --dynamics rigid-body (it integrates rotor power)");
  }
  // An option that would change nothing is refused, not ignored (the --airframe of a
  // kinematic run is still read and checked: docs/configuration.md).
  if (!rigid && o.physics_hz > 0.0) {
    throw core::InputError("", 0, "--physics-hz", "sets the rigid-body physics rate; a kinematic run has none (add --dynamics rigid-body)");
  }
  if (!rigid && !o.airframe.empty()) static_cast<void>(config::ReadAirframe(o.airframe));  // read and checked, not flown
}

void FlightResolver::Resolve(sim::Scenario& scenario, sim::Job& job, sim::RunContext& context) {
  ApplyOverrides({.uavs = 0, .steps = 0, .physics_hz = options_.physics_hz, .boundary_target = "", .field_mode = options_.field_mode}, scenario);
  // The scenario as the options changed it (--uavs, --steps, --physics-hz, ...) must still
  // hold together: checked here, before any run.
  if (const core::Verdict verdict = sim::ScenarioVerdict(scenario)) {
    throw core::InputError(scenario.source, 0, verdict->keys.empty() ? "" : verdict->keys.front(),
                           "with the command-line options: " + verdict->message);
  }
  job.dynamics = dynamics_;
  job.energy = energy_;
  if (dynamics_ != sim::Dynamics::kRigidBody) return;
  const std::string& name = options_.airframe.empty() ? scenario.rigid_body.airframe : options_.airframe;
  for (const auto& [known, index] : airframes_) {
    if (known == name) {
      job.airframe = index;
      return;
    }
  }
  job.airframe = static_cast<int>(context.AddAirframe(config::ReadAirframe(name)));
  airframes_.emplace_back(name, job.airframe);
}

}  // namespace firetrack::workflow
