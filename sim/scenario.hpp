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
};

}  // namespace firetrack::sim
