#pragma once
// An airframe file's content (models/airframes/*.yaml): the vehicle's physics, the gains of
// its low-level controller, its rotor power and battery models, and how `firetrack
// calibrate` fits it to the paper's energy constants.

#include <string>
#include <vector>

#include "control/cascade_params.hpp"
#include "core/airframe_params.hpp"
#include "energy/battery_params.hpp"
#include "energy/rotor_power_params.hpp"

namespace firetrack::sim {

/// The calibration of DESIGN section 9: three steady still-air flights and their targets.
struct CalibrationSettings {
  double hover_target_w = 138.24;  // paper Table I hover energy per 1 s step [W]
  double climb_target_w = 164.16;  // paper Table I altitude energy per 1 s step [W]
  double level_target_w = 109.44;  // paper Table I linear energy per 1 s step [W]
  double climb_rate_mps = 2.093628006204048;   // the calibration climb rate [m/s], (0, 10]; fitted (climb 164.16 W)
  double level_speed_mps = 5.0;    // level-flight speed of the calibration [m/s], (0, 30]
  // Parameters the fit changes, as many as targets or fewer: any of "mass_kg",
  // "rotor_radius_m", "drag_area_side_m2", "climb_rate_mps". By default DESIGN's three: mass,
  // rotor radius and climb rate (solvable with the 0.018 m^2 side drag area; not with the
  // first estimate of 0.04 m^2, see docs/model.md, "Calibration").
  std::vector<std::string> free = {"mass_kg", "rotor_radius_m", "climb_rate_mps"};
};

struct Airframe {
  std::string name = "paper-quad";  // label used in outputs
  std::string source = "";          // file it was read from (for messages)
  core::AirframeParams physics;
  control::CascadeParams controller;
  energy::RotorPowerParams power;
  energy::BatteryParams battery;
  CalibrationSettings calibration;
};

}  // namespace firetrack::sim
