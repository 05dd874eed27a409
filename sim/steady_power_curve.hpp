#pragma once
// The steady-flight power of an airframe against horizontal airspeed (docs/design.md section 19):
// the reference of a run's unsteady power. One UAV flown by FlySteady (as calibrate flies its
// regimes: settle 40 s, average 10 s, still air, 500 m up) in level flight along +x at each
// airspeed of a uniform grid 0, h, 2h, ..., top, at the run's physics rate; between grid
// points the power is interpolated linearly. The grid step h = 0.5 m/s holds the linear
// interpolation within 0.15 W of extra FlySteady flights at mid-grid on paper-quad at 400 Hz
// (0.096 W measured, 0 to 13 m/s; a step of 1 m/s leaves 0.38 W;
// tests/sim/steady_power_curve_test.cpp). 27 flights to 13 m/s cost about 0.7 s of one core,
// once per run context and key (sim::RunContext::SteadyPower).

#include <vector>

#include "sim/airframe.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

/// Grid step of the airspeeds flown [m/s].
inline constexpr double kSteadyPowerGridStepMps = 0.5;
/// Airspeed margin above the field's saturation plus the wind on the UAVs [m/s]: a step's
/// mean ground speed overshoots max_speed_mps by well under this (measured on train-1).
inline constexpr double kSteadyPowerMarginMps = 3.0;

class SteadyPowerCurve {
 public:
  /// A curve through (speeds_mps[i], powers_w[i]): speeds start at 0, strictly increase;
  /// powers finite. Throws std::invalid_argument otherwise.
  SteadyPowerCurve(std::vector<double> speeds_mps, std::vector<double> powers_w);

  /// Flies `airframe` at kSteadyPowerGridStepMps steps from 0 up to the first grid point at
  /// or above top_mps, at physics_hz. The grid ends early, before the first airspeed from
  /// 2 h on that the airframe cannot hold (a crash, or a mean speed 0.01 m/s off). Throws
  /// like FlySteady when it cannot fly 0 or h.
  static SteadyPowerCurve Fly(const Airframe& airframe, double physics_hz, double top_mps);

  /// Steady-flight power at horizontal airspeed v_mps >= 0 [W]: linear between the grid
  /// points; beyond the last, the last segment extended.
  double Power_w(double v_mps) const;

  const std::vector<double>& speeds_mps() const { return speeds_mps_; }
  const std::vector<double>& powers_w() const { return powers_w_; }

 private:
  std::vector<double> speeds_mps_;  // airspeeds flown, from 0, increasing [m/s]
  std::vector<double> powers_w_;    // mean electrical power at each [W]
};

/// The highest airspeed a run of `scenario` needs on its curve [m/s]: the field's
/// max_speed_mps plus the wind the UAVs feel plus kSteadyPowerMarginMps.
double SteadyPowerTop_mps(const Scenario& scenario);

}  // namespace firetrack::sim
