#include "app/flight_options.hpp"

#include "core/error.hpp"
#include "io/config_reader.hpp"

namespace firetrack::app {

void AddFlightOptions(CLI::App& cmd, FlightOptions& o) {
  cmd.add_option("--dynamics", o.dynamics,
                 "Fleet dynamics: kinematic (the paper's instant velocity) or rigid-body (Bullet)")
      ->check(CLI::IsMember({"kinematic", "rigid-body"}))
      ->capture_default_str();
  cmd.add_option("--airframe", o.airframe,
                 "Rigid body: airframe name (paper-quad) or YAML file (default: the scenario's)");
  cmd.add_option("--physics-hz", o.physics_hz, "Rigid body: physics rate [Hz] (default: the scenario's)")
      ->check(CLI::Range(50.0, 10000.0));
  cmd.add_option("--energy", o.energy,
                 "Energy model: idealised (the paper's per-step constants) or physical (rotor power into a "
                 "battery; rigid body only). Default: physical for rigid-body runs, else idealised")
      ->check(CLI::IsMember({"idealised", "physical"}));
}

const sim::Airframe& AirframeCache::Get(const std::string& name_or_path) {
  for (const auto& [name, airframe] : airframes_) {
    if (name == name_or_path) return airframe;
  }
  return airframes_.emplace_back(name_or_path, io::ReadAirframe(name_or_path)).second;
}

sim::FlightModel ResolveFlight(const FlightOptions& o, sim::Scenario& scenario, AirframeCache& cache) {
  if (o.physics_hz > 0.0) scenario.rigid_body.physics_hz = o.physics_hz;
  sim::FlightModel model;
  if (o.dynamics != "rigid-body") {
    if (o.energy == "physical") {
      throw core::InputError("", 0, "--energy",
                             "physical energy needs --dynamics rigid-body (it integrates rotor power)");
    }
    return model;
  }
  model.dynamics = sim::Dynamics::kRigidBody;
  model.airframe = &cache.Get(o.airframe.empty() ? scenario.rigid_body.airframe : o.airframe);
  model.energy = o.energy == "idealised" ? sim::EnergyModel::kIdealised : sim::EnergyModel::kPhysical;
  return model;
}

}  // namespace firetrack::app
