#pragma once
// Gains and limits of the low-level cascade (docs/design.md section 8): velocity PI(D) -> thrust
// vector -> attitude P -> body-rate PID -> X-quad allocation. Physical units throughout
// (accelerations per error, not PX4's normalised thrust), so the same gains fit any
// airframe whose inertia and rotor limits are known. Defaults: models/airframes/paper-quad.yaml;
// how they were tuned is in docs/model.md ("Low-level controller"). Keys, units and ranges:
// CascadeParamTable() (the airframe file's controller section; docs/configuration.md),
// which CascadeController's constructor checks.

#include <numbers>

#include "core/airframe_params.hpp"
#include "core/param_table_fwd.hpp"
#include "core/types.hpp"

namespace firetrack::control {

/// How the velocity loop treats its setpoint (docs/design.md section 19): `kNone` passes the raw
/// setpoint through, as PX4's OFFBOARD mode does; `kJerkLimited` shapes it as PX4's auto
/// modes do (control::VelocitySmoothing) and feeds the shaped acceleration forward.
enum class SetpointShaping { kNone = 0, kJerkLimited = 1 };

struct CascadeParams {
  // Velocity loop, world frame: acceleration command [m/s^2] per velocity error.
  double velocity_xy_p = 3.5;   // horizontal P [1/s], (0, 50]
  double velocity_xy_i = 0.8;   // horizontal I [1/s^2], [0, 50]
  double velocity_xy_d = 0.0;   // horizontal D on the measured acceleration [-], [0, 5]
  double velocity_z_p = 6.0;    // vertical P [1/s], (0, 50]
  double velocity_z_i = 1.5;    // vertical I [1/s^2], [0, 50]
  double velocity_z_d = 0.0;    // vertical D on the measured acceleration [-], [0, 5]
  double velocity_integrator_max_mps2 = 5.0;  // |velocity integrator| clamp [m/s^2], [0, 20]
  double anti_windup_scale = 2.0;        // back-calculation: dI = K_i (e - scale / K_p x cut acceleration) h [-], [0, 10]
  bool velocity_integrator_hold = true;  // hold an axis' integrator while its P+D part alone saturates (false: PX4)

  // Thrust vector limits.
  double max_tilt_rad = 35.0 * std::numbers::pi / 180.0;  // max tilt of the thrust from +z_W [rad], (0, 80] deg
  double thrust_min_fraction = 0.1;   // min collective, fraction of 4 k_f w_max^2 [-], [0, 1), below the max
  double thrust_max_fraction = 0.9;   // max collective, fraction of 4 k_f w_max^2 [-], (0, 1]; must carry the weight
  double max_descent_rate_mps = 3.0;  // setpoint v_z clamps below at -this [m/s], (0, 100]
  double max_ascent_rate_mps = 5.0;   // setpoint v_z clamps above at this [m/s], (0, 100]

  // Attitude loop: body-rate setpoint [rad/s] per attitude error (2 x quaternion vector part).
  double attitude_roll_pitch_p = 6.5;  // roll and pitch P [1/s], (0, 50]; PX4's MC_ROLL_P / MC_PITCH_P
  double attitude_yaw_p = 2.8;         // yaw P [1/s], [0, 50]; PX4's MC_YAW_P
  double rate_roll_pitch_max_rad_s = 220.0 * std::numbers::pi / 180.0;  // |roll, pitch rate setpoint| [rad/s], (0, 1000] deg/s
  double rate_yaw_max_rad_s = 200.0 * std::numbers::pi / 180.0;         // |yaw rate setpoint| [rad/s], (0, 1000] deg/s

  // Body-rate loop, body axes (x roll, y pitch, z yaw): angular acceleration per rate error.
  core::Vec3 rate_p{25.0, 25.0, 10.0};  // P [1/s], each (0, 200]
  core::Vec3 rate_i{10.0, 10.0, 5.0};   // I [1/s^2], each [0, 1000]
  core::Vec3 rate_d{0.0, 0.0, 0.0};     // D on the measured angular acceleration [-], each [0, 2]
  double rate_integrator_max_rad_s2 = 20.0;  // per-axis rate integrator clamp [rad/s^2], [0, 1000]

  // Loop rates (docs/design.md section 8): the velocity loop (with the thrust vector and attitude
  // setpoint) and the attitude loop run every max(1, round(1 / (rate x h))) physics steps of
  // h, the first after Reset included, and hold their outputs in between; the rate loop and
  // the mixer run every step. 0 (the key absent): every physics step, the single-rate
  // cascade; a rate at or above the physics rate gives the same bits.
  double velocity_loop_hz = 0.0;  // [Hz], [1, 10000] or 0; the shipped airframes give theirs
  double attitude_loop_hz = 0.0;  // [Hz], [1, 10000] or 0

  // Setpoint shaping (docs/design.md section 19; docs/model.md, "Setpoint shaping"): with
  // kJerkLimited the velocity loop tracks a jerk-limited S-curve towards the raw setpoint
  // (x and y time-synchronised, z apart) and adds its acceleration as a feed-forward. The
  // limits are PX4's auto-mode defaults; kNone (the key absent) ignores them.
  SetpointShaping setpoint_shaping = SetpointShaping::kNone;  // none | jerk-limited; none: old files keep their bits
  double max_accel_hor_mps2 = 3.0;    // per horizontal axis [m/s^2], [0.1, 20]; PX4's MPC_ACC_HOR default
  double max_jerk_mps3 = 4.0;         // every axis [m/s^3], [0.1, 100]; PX4's MPC_JERK_AUTO default (z too, as in PX4's auto modes)
  double max_accel_up_mps2 = 4.0;     // upward [m/s^2], [0.1, 20]; PX4's MPC_ACC_UP_MAX default
  double max_accel_down_mps2 = 3.0;   // downward [m/s^2], [0.1, 20]; PX4's MPC_ACC_DOWN_MAX default
};

/// The airframe file's controller keys (control/cascade_params.cpp).
const core::ParamTable<CascadeParams>& CascadeParamTable();

/// The controller's checks against the airframe it flies: a thrust ceiling above the weight
/// (it can hover) and a thrust floor below it (it can descend). The table itself checks
/// thrust_min_fraction < thrust_max_fraction.
core::Verdict CascadeParamsVerdict(const CascadeParams& params, const core::AirframeParams& airframe);

}  // namespace firetrack::control
