#pragma once
// Gains and limits of the low-level cascade (DESIGN section 8): velocity PI(D) -> thrust
// vector -> attitude P -> body-rate PID -> X-quad allocation. Physical units throughout
// (accelerations per error, not PX4's normalised thrust), so the same gains fit any
// airframe whose inertia and rotor limits are known. Defaults are tuned for the default
// core::AirframeParams (at 1.9 kg before the calibration, unchanged for the calibrated
// 1.81 kg; motor lag 0.03 s) against tests/control/; ranges are checked by
// CascadeController's constructor.

#include <numbers>

#include "core/types.hpp"

namespace firetrack::control {

struct CascadeParams {
  // Velocity loop, world frame: acceleration command [m/s^2] per velocity error.
  double velocity_xy_p = 3.5;   // horizontal P [1/s], (0, 50]; settles a 0 -> 5 m/s step to 2 % in 1.0 s (PX4's 1.8: ~9 s); 4+ overshoots
  double velocity_xy_i = 0.8;   // horizontal I [1/s^2], [0, 50]; removes the drag and wind offset (1.2 re-trims faster, overshoots more)
  double velocity_xy_d = 0.0;   // horizontal D on the measured acceleration [-], [0, 5]; not needed: the tilt lag is short
  double velocity_z_p = 6.0;    // vertical P [1/s], (0, 50]; thrust acts within the motor lag: a 2 m/s climb settles in 0.5 s
  double velocity_z_i = 1.5;    // vertical I [1/s^2], [0, 50]; trims weight and vertical drag; 2 stretches that settling to 1.7 s
  double velocity_z_d = 0.0;    // vertical D on the measured acceleration [-], [0, 5]; not needed, thrust acts directly
  double velocity_integrator_max_mps2 = 5.0;  // |velocity integrator| clamp [m/s^2], [0, 20]; carries drag to ~19 m/s airspeed or a 50 % weight error
  double anti_windup_scale = 2.0;        // back-calculation: dI = K_i (e - scale / K_p x cut acceleration) h [-], [0, 10]; PX4's 2
  bool velocity_integrator_hold = true;  // hold an axis' integrator while its P+D part alone saturates;
                                                    // false is PX4: a 5 -> -5 m/s reversal then settles in 9 s, not 1.8 s

  // Thrust vector limits.
  double max_tilt_rad = 35.0 * std::numbers::pi / 180.0;  // max tilt of the thrust from +z_W [rad], (0, 80 deg]; DESIGN's 35 deg
  double thrust_min_fraction = 0.1;  // min collective, fraction of 4 k_f w_max^2 [-], [0, max); keeps the rotors loaded
  double thrust_max_fraction = 0.9;  // max collective, fraction of 4 k_f w_max^2 [-], (min, 1]; leaves 10 % for attitude
  double max_descent_rate_mps = 3.0;  // setpoint v_z clamps below at -this [m/s], (0, 100]; avoids the vortex ring state
  double max_ascent_rate_mps = 5.0;   // setpoint v_z clamps above at this [m/s], (0, 100]; the potential field asks <= 2

  // Attitude loop: body-rate setpoint [rad/s] per attitude error (2 x quaternion vector part).
  double attitude_roll_pitch_p = 6.5;  // roll and pitch P [1/s], (0, 50]; PX4's MC_ROLL_P / MC_PITCH_P
  double attitude_yaw_p = 2.8;         // yaw P [1/s], [0, 50]; PX4's MC_YAW_P (yaw authority is weak)
  double rate_roll_pitch_max_rad_s = 220.0 * std::numbers::pi / 180.0;  // |roll, pitch rate setpoint| [rad/s], (0, 20]; PX4's 220 deg/s
  double rate_yaw_max_rad_s = 200.0 * std::numbers::pi / 180.0;         // |yaw rate setpoint| [rad/s], (0, 20]; PX4's 200 deg/s

  // Body-rate loop, body axes (x roll, y pitch, z yaw): angular acceleration per rate error.
  core::Vec3 rate_p{25.0, 25.0, 10.0};  // P [1/s], (0, 200]; damping 0.58 with the 0.03 s motor lag, stable to 2x inertia or lag
  core::Vec3 rate_i{10.0, 10.0, 5.0};   // I [1/s^2], [0, 1000]; trims a constant disturbance torque in ~2.5 s, costs no margin
  core::Vec3 rate_d{0.0, 0.0, 0.0};     // D on the measured angular acceleration [-], [0, 2]; on measurement it only slows the loop
  double rate_integrator_max_rad_s2 = 20.0;  // per-axis rate integrator clamp [rad/s^2], [0, 1000]; ~15 % of roll authority
};

}  // namespace firetrack::control
