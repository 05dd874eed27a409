#pragma once
// Steady still-air flights of one UAV in Bullet (docs/design.md sections 2 and 9): the runs
// `firetrack calibrate` measures. One UAV of an airframe, flown by its own controller at a
// constant velocity setpoint, high above the ground (nothing to touch during a climb),
// with sim::PhysicalEnergy watching every physics step. After `settle_s` the mean
// electrical power is averaged over `window_s`, per physics step (the power of each step
// times its length, summed, over the window).
//
// Settle and window: the UAV is launched moving at its setpoint, level, rotors at hover
// speed; what is left to settle is the trim of the velocity integrators (the slow pole of
// the PI loop with drag, about 4 s) and, in level flight, the tilt. Measured on the shipped
// airframe: after 20 s the level-flight mean still drifts by 1.3e-5 relative per 10 s and
// the flown speed is 1.6e-4 m/s short; after 40 s the drift is 1.2e-7 relative and the
// speed error 1.3e-6 m/s (hover settles exactly at once), so settle 40 s, average 10 s:
// 20000 physics steps at 400 Hz, about 20 ms of one core per flight
// (tests/sim/steady_flight_test.cpp checks the drift stays below 1e-6).

#include <string>
#include <vector>

#include "core/types.hpp"
#include "sim/airframe.hpp"

namespace firetrack::sim {

struct SteadyFlightSettings {
  double physics_hz = 400.0;        // physics rate [Hz], [50, 10000] (DESIGN's default)
  double settle_s = 40.0;           // flown at the setpoint before the average starts [s], >= 0, whole seconds
  double window_s = 10.0;           // length of the average [s], >= 1, whole seconds
  double start_altitude_m = 500.0;  // launch height [m], > 0; nothing to touch, descents of 3 m/s last 160 s
};

/// What one steady flight measured, averaged over the window.
struct SteadyFlightResult {
  core::Vec3 v_sp_W = core::Vec3::Zero();     // the velocity setpoint, world frame [m/s]
  double mean_power_w = 0.0;                  // mean electrical power over the window [W]
  double first_half_power_w = 0.0;            // mean over the window's first half [W] (steadiness check)
  double second_half_power_w = 0.0;           // mean over its second half [W]
  core::Vec3 mean_v_WB = core::Vec3::Zero();  // mean velocity, world frame [m/s]
  double mean_tilt_rad = 0.0;                 // mean angle of z_B from +z_W [rad]
  double mean_rotor_speed_rad_s = 0.0;        // mean of the four rotor speeds [rad/s]
  long physics_steps = 0;                     // physics steps flown, settle included
  bool crashed = false;                       // true if the UAV crashed (then the means are not steady flight)
};

/// Flies one UAV of `airframe` at the constant setpoint v_sp_W in still air. Throws
/// std::invalid_argument on bad settings or airframe parameters, core::RunError if the
/// UAV crashes.
SteadyFlightResult FlySteady(const Airframe& airframe, const core::Vec3& v_sp_W,
                             const SteadyFlightSettings& settings);

/// The three calibration regimes of docs/design.md section 9, in this order.
enum class CalibrationRegime { kHover = 0, kClimb = 1, kLevel = 2 };
inline constexpr int kCalibrationRegimes = 3;

/// "hover", "climb", "level".
const char* RegimeName(CalibrationRegime regime);
/// The setpoint of a regime: 0; (0, 0, calibration.climb_rate_mps); (level_speed_mps, 0, 0).
core::Vec3 RegimeSetpoint_W(const Airframe& airframe, CalibrationRegime regime);
/// The regime's target power from airframe.calibration [W].
double RegimeTarget_w(const Airframe& airframe, CalibrationRegime regime);

/// Flies the three calibration regimes of `airframe`: hover, climb, level (FlySteady each).
std::vector<SteadyFlightResult> FlyCalibrationRegimes(const Airframe& airframe,
                                                      const SteadyFlightSettings& settings);

/// The analytic steady-flight power of the three regimes (energy::SteadyPower_w) [W].
std::vector<double> ModelCalibrationPowers_w(const Airframe& airframe);

}  // namespace firetrack::sim
