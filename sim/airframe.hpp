#pragma once
// An airframe file's content (models/airframes/*.yaml): the vehicle's physics, the gains of
// its low-level controller, its rotor power and battery models, and how `firetrack
// calibrate` fits it to the paper's energy constants. Keys, units and ranges:
// AirframeSchema() (docs/configuration.md, "Airframe files").

#include <string>
#include <string_view>
#include <vector>

#include "control/cascade_params.hpp"
#include "core/airframe_params.hpp"
#include "core/param_table_fwd.hpp"
#include "energy/battery_params.hpp"
#include "energy/rotor_power_params.hpp"

namespace firetrack::sim {

/// The calibration of docs/design.md section 9: three steady still-air flights and their targets.
struct CalibrationSettings {
  double hover_target_w = 138.24;  // paper Table I hover energy per 1 s step [W], (0, 1e5]
  double climb_target_w = 164.16;  // paper Table I altitude energy per 1 s step [W], (0, 1e5]
  double level_target_w = 109.44;  // paper Table I linear energy per 1 s step [W], (0, 1e5]
  double climb_rate_mps = 2.093628006204048;  // the calibration climb rate [m/s], (0, 10], <= max ascent; calibrated
  double level_speed_mps = 5.0;    // level-flight speed of the calibration [m/s], (0, 30]
  // Airframe key paths the fit changes, distinct, real-valued, as many as targets or fewer
  // (CalibrationParameterProblem). By default DESIGN's three: mass, rotor radius and climb
  // rate (docs/model.md, "Calibration").
  std::vector<std::string> free = {"body.mass_kg", "rotors.radius_m", "calibration.climb_rate_mps"};
};

struct Airframe {
  std::string name = "paper-quad";  // label used in outputs, non-empty
  std::string source = "";          // file it was read from (for messages; not a key)
  core::AirframeParams physics;
  control::CascadeParams controller;
  energy::RotorPowerParams power;
  energy::BatteryParams battery;
  CalibrationSettings calibration;
};

/// The airframe file's calibration keys (sim/airframe.cpp).
const core::ParamTable<CalibrationSettings>& CalibrationParamTable();

/// The airframe schema: every key of an airframe file (name, description and the sections
/// body, rotors, environment, controller, power, battery, calibration, each from its
/// struct's table), its derivation (the take-off mass of a dry mass and a pack,
/// sim::ResolvePackMass) and the checks between keys: the pack-mass coupling's
/// (sim::PackMassVerdict), the airframe's own (core::AirframeParamsVerdict), the
/// controller's against it (control::CascadeParamsVerdict), the battery's
/// (energy::BatteryParamsVerdict), the calibration climb rate at most the controller's
/// ascent limit, and calibration.free.
const core::ParamTable<Airframe>& AirframeSchema();

/// The first key out of range or broken check between keys of `airframe`; none if valid.
core::Verdict AirframeVerdict(const Airframe& airframe);

/// Why `name` cannot be listed in calibration.free ("" if it can): it must be the path of a
/// real-valued airframe key ("body.mass_kg"). An old short name ("mass_kg") is named with
/// its new path: "'mass_kg' is now 'body.mass_kg'".
std::string CalibrationParameterProblem(std::string_view name);

}  // namespace firetrack::sim
