#pragma once
// Everything one simulation run needs except the gains: the scenario file's content.
// Keys, units and ranges: ScenarioSchema() (docs/configuration.md, "Scenario files").

#include <cstdint>
#include <string>
#include <vector>

#include "control/potential_field_params.hpp"
#include "core/param_table_fwd.hpp"
#include "core/types.hpp"
#include "energy/idealised_energy_params.hpp"
#include "fire/fire_params.hpp"
#include "wind/wind_params.hpp"

namespace firetrack::sim {

/// Fleet-level settings (Table I and paper section V): the scenario file's fleet section.
struct FleetParams {
  int uav_count = 15;                   // n [-], [1, 200] (Table I: 15)
  double start_altitude_m = 100.0;      // deployment altitude = initial coverage radius [m], (0, 1e4], in the band
  core::Vec2 launch_center_m{1000.0, 1000.0};  // centre of the circle packing [m], inside the AOI
  bool launch_at_ignition = true;       // true: launch_center_m := fire ignition centre (until the file gives it)
  double collision_distance_m = 0.5;    // kinematic runs: centres closer than this collide [m], [0, 100]
};

/// Settings of rigid-body runs (docs/design.md section 7); kinematic runs ignore them.
struct RigidBodySettings {
  std::string airframe = "paper-quad";  // airframe name (models/airframes/) or YAML file, non-empty
  double physics_hz = 400.0;            // fixed physics rate [Hz], [50, 10000]
  double wind_on_uav_scale = 1.0;       // the UAVs feel the fire's wind times this [-], [0, 10]
  double power_sample_hz = 100.0;       // physical energy: rotor power evaluated at this rate [Hz], [1, 10000]
  double wind_sample_hz = 40.0;         // turbulence, gusts, shear: the wind on each UAV sampled at this rate [Hz], [1, 10000]
  wind::TurbulenceParams turbulence;    // Dryden turbulence (off by default)
  wind::ShearParams shear;              // the mean wind's change with height (none by default)
  std::vector<wind::GustParams> gusts;  // discrete 1-cosine gusts (none by default)
};

struct Scenario {
  std::string name = "default";         // scenario name used in outputs, non-empty
  std::string source = "";              // file it was read from (for messages; not a key)
  int steps = 6000;                     // high-level steps per run [-], [1, 1e6]
  double dt_s = 1.0;                    // high-level step [s], (0, 60]
  core::Aoi aoi;
  fire::FireParams fire;
  FleetParams fleet;
  control::PotentialFieldParams control;
  energy::IdealisedEnergyParams energy;
  RigidBodySettings rigid_body;
};

/// The scenario file's fleet keys (sim/scenario.cpp).
const core::ParamTable<FleetParams>& FleetParamTable();
/// The scenario file's rigid_body keys.
const core::ParamTable<RigidBodySettings>& RigidBodyParamTable();
/// The scenario file's top-level keys: name, seed (held in fire.seed), steps, dt_s.
const core::ParamTable<Scenario>& ScenarioParamTable();

/// The scenario schema: every key of a scenario file (the top-level keys and the sections
/// aoi, fire, fleet, control, energy, rigid_body, each from its struct's table) and the
/// checks between keys: the AOI a whole number of fire cells with the ignition centre
/// (and a given launch centre) inside it, intensities that can be drawn, the altitude
/// band with the start altitude in it.
const core::ParamTable<Scenario>& ScenarioSchema();

/// The first key out of range or broken check between keys of `scenario`; none if valid.
core::Verdict ScenarioVerdict(const Scenario& scenario);

}  // namespace firetrack::sim
