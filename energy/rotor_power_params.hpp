#pragma once
// Parameters of the physical rotor power model (docs/design.md section 9): the airframe file's power
// section. The defaults are typical values for 15-inch two-blade propellers on brushless
// motors (docs/model.md, "Rotor power"); the calibration fits the airframe, not these.
// Keys, units and ranges: RotorPowerParamTable() (docs/configuration.md), which
// RotorPowerModel's constructor checks.

#include "core/param_table_fwd.hpp"

namespace firetrack::energy {

struct RotorPowerParams {
  double induced_power_factor = 0.15;       // k in (1 + k) T v_i [-], [0, 1]: tip loss, uneven inflow; Leishman's hover kappa 1.15
  double profile_drag_coefficient = 0.012;  // delta, mean blade drag coefficient [-], [0, 0.1]: 0.01 on helicopters, more at Re ~1e5
  double solidity = 0.1;                    // s, blade area / disc area [-], (0, 1]: 2 blades x 30 mm chord at the first estimate R = 0.19 m
  double electrical_efficiency = 0.8;       // eta = shaft / battery power [-], (0, 1]: ~0.85 motor x ~0.95 ESC near hover
  double avionics_power_w = 5.0;            // constant draw [W], [0, 1000]: flight controller, GNSS, telemetry radio, sensors
};

/// The airframe file's power keys (energy/rotor_power_params.cpp).
const core::ParamTable<RotorPowerParams>& RotorPowerParamTable();

}  // namespace firetrack::energy
