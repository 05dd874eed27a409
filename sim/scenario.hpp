#pragma once
// Everything one simulation run needs except the gains: the scenario file's content.

#include <cstdint>
#include <string>

#include "control/potential_field_params.hpp"
#include "core/types.hpp"
#include "energy/idealised_energy_params.hpp"
#include "fire/fire_params.hpp"

namespace firetrack::sim {

/// Fleet-level settings (Table I and paper section V).
struct FleetParams {
  int uav_count = 15;                   // n, [1, 200]
  double start_altitude_m = 100.0;      // deployment altitude = initial coverage radius [m]
  core::Vec2 launch_center_m{1000.0, 1000.0};  // centre of the circle packing [m]
  bool launch_at_ignition = true;       // true: launch_center_m := fire ignition centre
  double collision_distance_m = 0.5;    // kinematic runs: centres closer than this collide [m]
};

/// Settings of rigid-body runs (DESIGN section 7); kinematic runs ignore them.
struct RigidBodySettings {
  std::string airframe = "paper-quad";  // airframe name (models/airframes/) or YAML file
  double physics_hz = 400.0;            // fixed physics rate [Hz], [50, 10000]
  double wind_on_uav_scale = 1.0;       // the UAVs feel the fire's wind times this, [0, 10]
  double power_sample_hz = 200.0;       // physical energy: rotor power evaluated at this rate [Hz], [1, 10000]
};

struct Scenario {
  std::string name = "default";
  std::string source = "";              // file it was read from (for messages)
  int steps = 6000;                     // high-level steps per run, [1, 1e6]
  double dt_s = 1.0;                    // high-level step [s], (0, 60]
  core::Aoi aoi;
  fire::FireParams fire;
  FleetParams fleet;
  control::PotentialFieldParams control;
  energy::IdealisedEnergyParams energy;
  RigidBodySettings rigid_body;
};

}  // namespace firetrack::sim
