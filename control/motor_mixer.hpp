#pragma once
// X-quad control allocation (docs/design.md section 8): collective thrust and body torque ->
// rotor thrusts -> rotor speed commands, with thrust priority under saturation.

#include "core/airframe_params.hpp"
#include "core/types.hpp"

namespace firetrack::control {

/// One allocation: what the rotors are asked for and how much of the request survived.
struct Allocation {
  core::Vec4 w_rad_s = core::Vec4::Zero();   // rotor speed commands, order FR, RL, FL, RR, in [w_min, w_max] [rad/s]
  core::Vec4 thrust_n = core::Vec4::Zero();  // rotor thrusts asked for (k_f w^2 up to rounding), same order [N]
  double roll_pitch_scale = 1.0;  // factor in [0, 1] applied to the roll/pitch torque request
  double yaw_scale = 1.0;         // factor in [0, 1] applied to the yaw torque request
  bool collective_clamped = false;  // the collective request lay outside [4 f_min, 4 f_max]

  /// Whether any part of the request was cut: the rotors do not deliver [T, tau].
  bool saturated() const { return collective_clamped || roll_pitch_scale < 1.0 || yaw_scale < 1.0; }
};

/// Allocation for the quad-X layout of core::AirframeParams. Immutable; cheap to copy.
///
/// Rotor i at r_i = (x_i, y_i, 0) in B with thrust f_i along +z_B produces
///   T = sum f_i,  tau_B = sum r_i x (0, 0, f_i) - spin_i (k_m / k_f) f_i z_B,
/// i.e. tau_x = sum y_i f_i, tau_y = -sum x_i f_i, tau_z = -sum spin_i (k_m / k_f) f_i.
class MotorMixer {
 public:
  /// Throws std::invalid_argument, naming the key, its range and the value, unless the
  /// airframe is valid (core::ValidateAirframeParams: every key in range, w_min < w_max, ...).
  explicit MotorMixer(const core::AirframeParams& airframe);

  /// Rotor commands for collective thrust `thrust_n` (along +z_B) and body torque `tau_B_n_m`.
  /// Saturation keeps thrust priority: the collective is clamped to [4 f_min, 4 f_max]
  /// first; the roll/pitch deltas are then scaled by the largest factor in [0, 1] that keeps
  /// every f_i in [f_min, f_max]; the yaw deltas likewise within what is left. Inputs must
  /// be finite.
  Allocation Allocate(double thrust_n, const core::Vec3& tau_B_n_m) const;

  /// The forward map: [T, tau_x, tau_y, tau_z] (N, N m in B) of rotor thrusts `thrust_n`.
  core::Vec4 Wrench(const core::Vec4& thrust_n) const { return allocation_ * thrust_n; }

  /// Full collective thrust 4 k_f w_max^2 [N].
  double full_thrust_n() const { return 4.0 * f_max_n_; }

 private:
  // Largest s in [0, 1] with f + s d inside [f_min, f_max] for every rotor (f inside already).
  double MaxScale(const core::Vec4& f, const core::Vec4& d) const;
  // MaxScale where some rotor's delta does not fit whole (s < 1, or a NaN delta).
  double CutScale(const core::Vec4& f, const core::Vec4& d) const;

  Eigen::Matrix4d allocation_;  // rows T, tau_x, tau_y, tau_z; columns rotors FR, RL, FL, RR
  core::Vec4 per_tau_x_;        // rotor thrust per unit roll torque (column 1 of the inverse) [1/m]
  core::Vec4 per_tau_y_;        // rotor thrust per unit pitch torque [1/m]
  core::Vec4 per_tau_z_;        // rotor thrust per unit yaw torque [1/m]
  double f_min_n_;              // rotor thrust at w_min [N]
  double f_max_n_;              // rotor thrust at w_max [N]
  double w_min_rad_s_;          // idle rotor speed [rad/s]
  double w_max_rad_s_;          // full rotor speed [rad/s]
  double inv_k_f_;              // 1 / k_f [rad^2 / (N s^2)]
};

}  // namespace firetrack::control
