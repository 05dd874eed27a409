#pragma once
// The low-level controller of one quadrotor (docs/design.md section 8), PX4 style: velocity
// setpoint -> velocity PI(D) -> thrust vector (tilt and collective limited) -> attitude
// setpoint (yaw held) -> quaternion attitude P -> body-rate PID -> torque -> X-quad
// allocation -> rotor speed commands. Sees only core types.
//
// Conventions: q_WB maps body (FLU) vectors into the world (ENU); w_WB_B is in body axes;
// v_WB in world axes. Either sign of q_WB is accepted (Bullet's quaternions flip).
//
// The chain, per Update:
// - velocity PI(D), world axes: a = K_p e + I - K_d dv/dt (D on the measurement), e = v_sp - v;
// - thrust vector F = m (a + g z_W), vertical priority: F_z clamped to the collective limits,
//   then F_xy shrunk (direction kept) to |F_xy| <= F_z tan(tilt_max) and |F| <= T_max;
// - anti-windup: dI = K_i (e - (scale / K_p)(a - a_limited)) h (PX4's tracking form), an axis
//   held while its P+D part alone exceeds the limits (see CascadeParams), |I| clamped;
// - attitude setpoint: z_B along F, x_B = y_heading x z_B (yaw held at its Reset value);
// - attitude P: q_e = q^-1 (x) q_sp, negated if q_e.w < 0; w_sp = 2 K_att q_e.vec, clamped;
// - rate PID: alpha = K_p (w_sp - w) + I - K_d dw/dt; tau = J alpha + w x J w; the rate
//   integrator holds while the mixer saturated at the previous Update;
// - MotorMixer: thrust-priority allocation, rotor speeds in [w_min, w_max].
//
// Loop rates (CascadeParams::velocity_loop_hz, attitude_loop_hz): the velocity loop (up to
// and including the attitude setpoint and the collective) and the attitude P run on the
// first Update after Reset and then every max(1, round(1 / (rate h))) Updates of step h,
// holding their outputs in between; the velocity loop's integrator and D term use the time
// since its last run. The rate PID and the mixer run on every Update. Without the keys (or
// at rates at or above 1 / h) every loop runs every Update: the single-rate cascade, bit
// for bit.
//
// Setpoint shaping (CascadeParams::setpoint_shaping, docs/design.md section 19): with `jerk-limited`
// each velocity-loop run first advances a VelocitySmoothing towards the (vertically clamped)
// raw setpoint over the time since the loop's last run; the loop then tracks the shaped
// velocity and adds the shaped acceleration: a = K_p e + I - K_d dv/dt + a_ff. Reset starts
// the shaped profile at the state's velocity with zero acceleration. A profile that runs
// ahead of the vehicle, in the direction of its acceleration, by more than the velocity
// error whose P term alone meets the thrust limits (g tan(tilt_max) / K_p horizontally,
// (T_max / m - g) / K_p,z up, (g - T_min / m) / K_p,z down) is held at that lead with zero
// acceleration: the vehicle cannot follow it, and it waits. With `none` the raw setpoint
// goes straight in, bit for bit as without the key.

#include "control/cascade_params.hpp"
#include "control/motor_mixer.hpp"
#include "control/velocity_smoothing.hpp"
#include "core/airframe_params.hpp"
#include "core/rigid_body_state.hpp"
#include "core/types.hpp"

namespace firetrack::control {

class CascadeController {
 public:
  /// Throws std::invalid_argument naming the valid range if a gain or limit is non-finite
  /// or out of range, or if the airframe is invalid or cannot hover within the thrust
  /// limits. Starts as if Reset with a level, resting state at yaw 0.
  CascadeController(const CascadeParams& params, const core::AirframeParams& airframe);

  /// Clears the integrators and derivative memories, holds the yaw of `state` and starts
  /// the setpoint shaping at its velocity with zero acceleration.
  void Reset(const core::RigidBodyState& state);

  /// Rotor speed commands [rad/s], order FR, RL, FL, RR, within the airframe's speed
  /// limits, flying `state` towards the world-frame velocity setpoint v_sp_W [m/s] (its z
  /// clamped to [-max_descent, +max_ascent]); h_s > 0 is the time since the last Update
  /// (or Reset) [s]. Inputs must be finite; the output then is. The outer loops run only on
  /// the Updates their rates select (see above).
  core::Vec4 Update(const core::RigidBodyState& state, const core::Vec3& v_sp_W, double h_s);

  /// Physics steps of h_s per run of a loop at rate_hz: max(1, round(1 / (rate_hz h_s)));
  /// 1 for rate_hz = 0 (not given: every step).
  static int StepsPerUpdate(double rate_hz, double h_s);

  // Diagnostics of the last Update (cheap).
  const core::Vec3& thrust_sp_W() const { return thrust_sp_W_; }    // limited thrust vector, world axes [N]
  const core::Vec3& accel_sp_W() const { return accel_sp_W_; }      // acceleration it gives (minus gravity) [m/s^2]
  const core::Quat& q_sp_WB() const { return q_sp_WB_; }            // attitude setpoint, maps B_sp into W
  const core::Vec3& w_sp_B() const { return w_sp_B_; }              // body-rate setpoint, body axes [rad/s]
  const core::Vec3& tau_sp_B() const { return tau_sp_B_; }          // torque request to the mixer, body axes [N m]
  const Allocation& allocation() const { return allocation_; }      // the mixer's last answer
  bool mixer_saturated() const { return allocation_.saturated(); }  // rotors could not deliver the request
  const core::Vec3& velocity_integral() const { return vel_int_; }  // velocity integrator, world axes [m/s^2]
  const core::Vec3& rate_integral() const { return rate_int_; }     // rate integrator, body axes [rad/s^2]
  const core::Vec2& heading_W() const { return heading_W_; }        // held yaw: unit x_B direction in the xy plane
  double collective_sp_n() const { return thrust_n_; }              // |thrust vector| the mixer is given [N]
  long velocity_updates() const { return velocity_updates_; }       // velocity-loop runs since Reset
  long attitude_updates() const { return attitude_updates_; }       // attitude-loop runs since Reset
  const core::Vec3& velocity_loop_sp_W() const { return v_loop_sp_W_; }  // setpoint the velocity loop tracked: shaped, or raw after the z clamp [m/s]
  const core::Vec3& accel_ff_W() const { return a_ff_W_; }          // shaped acceleration fed forward; zero without shaping [m/s^2]
  const VelocitySmoothing& smoothing() const { return smoothing_; }  // the shaping state (advanced only with jerk-limited)

  const CascadeParams& params() const { return params_; }
  const MotorMixer& mixer() const { return mixer_; }

 private:
  // The three loops of one Update. UpdateVelocity's h_s is the time since its last run.
  void UpdateVelocity(const core::RigidBodyState& state, const core::Vec3& v_sp_W, double h_s);
  void UpdateAttitude(const core::RigidBodyState& state);
  core::Vec4 UpdateRate(const core::RigidBodyState& state, double h_s);

  CascadeParams params_;
  MotorMixer mixer_;
  VelocitySmoothing smoothing_;  // the jerk-limited setpoint profile (used with jerk-limited shaping)
  bool shaping_ = false;         // setpoint_shaping == kJerkLimited
  // Constants precomputed from params and airframe.
  double mass_kg_;
  double inv_mass_kg_;           // 1 / mass [1/kg]
  core::Vec3 inertia_kg_m2_;     // principal moments about x_B, y_B, z_B [kg m^2]
  core::Vec3 vel_p_, vel_i_, vel_d_;  // per world axis (xy, xy, z) [1/s], [1/s^2], [-]
  core::Vec3 vel_aw_;            // back-calculation gain per world axis: scale / K_p [s]
  double vel_int_max_sq_;        // squared velocity-integrator clamp [m^2/s^4]
  double thrust_min_n_;          // collective limits [N]
  double thrust_max_n_;
  double tan_max_tilt_sq_;       // tan^2(tilt_max) [-]
  core::Vec3 att_p_;             // attitude P per body axis [1/s]
  core::Vec3 rate_max_;          // body-rate setpoint limits per body axis [rad/s]
  core::Vec3 shaping_lead_;      // largest lead of the shaped velocity over the measured one per world axis (z: set per run) [m/s]
  double shaping_lead_up_z_;     // ... upwards: (T_max / m - g) / K_p,z [m/s]
  double shaping_lead_down_z_;   // ... downwards: (g - T_min / m) / K_p,z [m/s]
  // State.
  core::Vec2 heading_W_ = core::Vec2::UnitX();  // held yaw direction (cos psi, sin psi)
  core::Vec3 y_heading_W_ = core::Vec3::UnitY();  // (-sin psi, cos psi, 0): y axis of the held heading
  core::Vec3 vel_int_ = core::Vec3::Zero();
  core::Vec3 rate_int_ = core::Vec3::Zero();
  core::Vec3 v_prev_WB_ = core::Vec3::Zero();   // last measured velocity (for D) [m/s]
  core::Vec3 w_prev_WB_B_ = core::Vec3::Zero(); // last measured body rate (for D) [rad/s]
  double thrust_n_ = 0.0;        // collective of the last velocity-loop run, held for the mixer [N]
  // Loop scheduling.
  double loop_h_s_ = 0.0;        // the step the periods below were computed for [s]
  int velocity_every_ = 1;       // physics steps per velocity-loop run
  int attitude_every_ = 1;       // physics steps per attitude-loop run
  int velocity_countdown_ = 0;   // Updates until the next velocity-loop run (<= 0 at the first after Reset)
  int attitude_countdown_ = 0;
  double velocity_elapsed_s_ = 0.0;  // time since the last velocity-loop run [s]
  long velocity_updates_ = 0;
  long attitude_updates_ = 0;
  // Diagnostics.
  core::Vec3 v_loop_sp_W_ = core::Vec3::Zero();
  core::Vec3 a_ff_W_ = core::Vec3::Zero();
  core::Vec3 thrust_sp_W_ = core::Vec3::Zero();
  core::Vec3 accel_sp_W_ = core::Vec3::Zero();
  core::Quat q_sp_WB_ = core::Quat::Identity();
  core::Vec3 w_sp_B_ = core::Vec3::Zero();
  core::Vec3 tau_sp_B_ = core::Vec3::Zero();
  Allocation allocation_;
};

}  // namespace firetrack::control
