#pragma once
// Parameters of the physical rotor power model (DESIGN section 9). The defaults are
// typical values for 15-inch two-blade propellers on brushless motors. The calibration
// fits the airframe (mass, rotor radius) and the calibration climb rate so that hover,
// climb and level flight cost 138.24 / 164.16 / 109.44 W; these five values stay as they
// are unless a user measures better ones.

namespace firetrack::energy {

struct RotorPowerParams {
  double induced_power_factor = 0.15;       // k in (1 + k) T v_i [-], [0, 1]: tip loss, uneven inflow; Leishman's hover kappa 1.15
  double profile_drag_coefficient = 0.012;  // delta, mean blade drag coefficient [-], [0, 0.1]: 0.01 on helicopters, more at Re ~1e5
  double solidity = 0.1;                    // s, blade area / disc area [-], (0, 1]: 2 blades x 30 mm chord at R = 0.19 m
  double electrical_efficiency = 0.8;       // eta = shaft / battery power [-], (0, 1]: ~0.85 motor x ~0.95 ESC near hover
  double avionics_power_w = 5.0;            // constant draw [W], [0, 1000]: flight controller, GNSS, telemetry radio, sensors
};

}  // namespace firetrack::energy
