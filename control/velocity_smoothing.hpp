#pragma once
// Jerk-limited velocity setpoint shaping (docs/design.md section 19), after PX4's VelocitySmoothing
// (src/lib/motion_planning): the velocity of each world axis follows an S-curve towards the
// target velocity, three phases of constant jerk (+j, 0, -j in the direction of the
// change), reaching the target in minimum time and ending at zero acceleration. The
// profile is recomputed on every Advance from the current shaped acceleration and velocity,
// so a target that moves is followed smoothly. x and y are time-synchronised: the axis that
// would arrive first has its jerk and acceleration limits scaled down by one factor until
// it arrives together with the other, so that from rest (or from any state where the two
// axes' velocities and accelerations are in proportion) the horizontal path stays straight.
// z is shaped on its own, with its own upward and downward acceleration limits.
//
// Integration is exact: within a cycle the jerk is piecewise constant, and the velocity and
// acceleration are advanced by their polynomials over each phase, so the shaped
// acceleration never leaves [-a_down, a_up] (per horizontal axis [-a_hor, a_hor]) and the
// jerk never exceeds j, except by rounding, provided the state was inside them to begin
// with. A pure kernel: no I/O.

#include "core/types.hpp"

namespace firetrack::control {

/// The limits of the shaped profile, all > 0 and finite.
struct SmoothingLimits {
  double accel_hor_mps2 = 3.0;   // |acceleration| of each horizontal axis [m/s^2] (PX4 MPC_ACC_HOR)
  double jerk_mps3 = 4.0;        // |jerk| of every axis [m/s^3] (PX4 MPC_JERK_AUTO)
  double accel_up_mps2 = 4.0;    // largest upward acceleration [m/s^2] (PX4 MPC_ACC_UP_MAX)
  double accel_down_mps2 = 3.0;  // largest downward acceleration, a magnitude [m/s^2] (PX4 MPC_ACC_DOWN_MAX)
};

/// One axis' three-phase profile from (a0, v0) to (0, v_target): jerk jerk1 for t1, zero
/// jerk at a_peak for t2, jerk jerk3 for t3.
struct JerkProfile {
  double jerk1_mps3 = 0.0;   // phase 1 jerk, +-j or 0 [m/s^3]
  double t1_s = 0.0;         // phase 1 duration [s]
  double a_peak_mps2 = 0.0;  // the acceleration at the end of phase 1, held through phase 2 [m/s^2]
  double t2_s = 0.0;         // phase 2 duration [s]
  double jerk3_mps3 = 0.0;   // phase 3 jerk, +-j or 0 [m/s^3]
  double t3_s = 0.0;         // phase 3 duration [s]
  double v_target_mps = 0.0; // the velocity at the end [m/s]

  double total_s() const { return t1_s + t2_s + t3_s; }
};

class VelocitySmoothing {
 public:
  /// Throws std::invalid_argument naming the limit unless every limit is finite and > 0.
  explicit VelocitySmoothing(const SmoothingLimits& limits);

  /// Starts the profile at velocity v_W [m/s] and acceleration a_W [m/s^2] (world axes).
  void Reset(const core::Vec3& v_W, const core::Vec3& a_W = core::Vec3::Zero());

  /// Recomputes the profiles towards v_target_W [m/s] from the current state and advances
  /// them by dt_s > 0 [s]. Inputs must be finite.
  void Advance(const core::Vec3& v_target_W, double dt_s);

  /// Keeps the profile from running away from a vehicle that cannot follow it: on each
  /// axis where the shaped velocity leads the measured v_W [m/s] by more than max_lead
  /// [m/s] (> 0) in the direction of the shaped acceleration, the shaped velocity is set to
  /// v_W + that lead and its acceleration to zero. Returns true if any axis was held.
  bool HoldLead(const core::Vec3& v_W, const core::Vec3& max_lead);

  const core::Vec3& velocity_W() const { return v_W_; }      // shaped velocity, world axes [m/s]
  const core::Vec3& acceleration_W() const { return a_W_; }  // shaped acceleration, world axes [m/s^2]
  const SmoothingLimits& limits() const { return limits_; }
  /// The horizontal scale of the last Advance per axis (x, y): 1 for the axis that set the
  /// time, the factor (0, 1] applied to the other's jerk and acceleration limits.
  const core::Vec2& sync_scale() const { return sync_scale_; }

  // ---- The one-axis kernel (exposed for tests).

  /// The minimum-time profile from acceleration a0 and velocity v0 to rest in acceleration
  /// at v_target, with |jerk| <= jerk_max, acceleration <= accel_pos and >= -accel_neg
  /// (all > 0). An initial acceleration outside those limits is first brought back.
  static JerkProfile MinimumTimeProfile(double a0, double v0, double v_target, double jerk_max, double accel_pos,
                                        double accel_neg);

  /// Advances (a, v) by dt_s along `profile` (exact polynomials per phase); at or past the
  /// profile's end the state is exactly (0, v_target).
  static void AdvanceAlong(const JerkProfile& profile, double dt_s, double* a, double* v);

  /// The profile of MinimumTimeProfile with all three limits scaled by one factor in
  /// (0, 1], the largest whose profile lasts total_s, found by regula falsi to 1e-12 of
  /// total_s (the profile lasts that long or up to that much longer); `scale` receives the
  /// factor. scale_guess in (0, 1) is tried first (the last cycle's factor). The unscaled
  /// profile if it already lasts total_s or more, or if there is nothing to do.
  static JerkProfile StretchedProfile(double a0, double v0, double v_target, double jerk_max, double accel_pos,
                                      double accel_neg, double total_s, double* scale, double scale_guess = 0.0);

 private:
  SmoothingLimits limits_;
  core::Vec3 v_W_ = core::Vec3::Zero();
  core::Vec3 a_W_ = core::Vec3::Zero();
  core::Vec2 sync_scale_ = core::Vec2::Ones();
};

}  // namespace firetrack::control
