#include "control/motor_mixer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace firetrack::control {

MotorMixer::MotorMixer(const core::AirframeParams& airframe) {
  core::ValidateAirframeParams(airframe, "MotorMixer");
  // The forward map, column by rotor: thrust, r x (0, 0, f) and the yaw reaction.
  const double yaw_arm_m = airframe.torque_coefficient / airframe.thrust_coefficient;
  for (int i = 0; i < 4; ++i) {
    const core::Vec3 r_BR = airframe.RotorPosition_B(i);
    allocation_(0, i) = 1.0;
    allocation_(1, i) = r_BR.y();
    allocation_(2, i) = -r_BR.x();
    allocation_(3, i) = -core::AirframeParams::SpinDirection(i) * yaw_arm_m;
  }
  // Non-singular for any positive arm and k_m (the rows are orthogonal).
  const Eigen::Matrix4d inverse = allocation_.inverse();
  per_tau_x_ = inverse.col(1);
  per_tau_y_ = inverse.col(2);
  per_tau_z_ = inverse.col(3);
  w_min_rad_s_ = airframe.rotor_speed_min_rad_s;
  w_max_rad_s_ = airframe.rotor_speed_max_rad_s;
  f_min_n_ = airframe.RotorThrust_n(w_min_rad_s_);
  f_max_n_ = airframe.RotorThrust_n(w_max_rad_s_);
  inv_k_f_ = 1.0 / airframe.thrust_coefficient;
}

inline double MotorMixer::MaxScale(const core::Vec4& f, const core::Vec4& d) const {
  // The common case, the whole delta fits, in one predictable branch: with f inside, this
  // is exactly the loop's condition for leaving s at 1 (the same subtractions and
  // comparisons), whereas the loop's branch on the sign of each d_i (roll and pitch torques
  // are noise around zero in steady flight) is mispredicted about every other time.
  bool fits = true;
  for (int i = 0; i < 4; ++i) fits = fits & (d[i] <= f_max_n_ - f[i]) & (d[i] >= f_min_n_ - f[i]);
  return fits ? 1.0 : CutScale(f, d);
}

double MotorMixer::CutScale(const core::Vec4& f, const core::Vec4& d) const {
  double s = 1.0;
  for (int i = 0; i < 4; ++i) {
    // Room left towards the limit that d_i pushes against; room >= 0 since f is inside.
    // Divides only for a rotor whose delta does not fit (in the common case, none).
    if (d[i] > 0.0) {
      const double room = f_max_n_ - f[i];
      if (s * d[i] > room) s = room / d[i];
    } else if (d[i] < 0.0) {
      const double room = f_min_n_ - f[i];
      if (s * d[i] < room) s = room / d[i];
    }
  }
  return std::max(s, 0.0);
}

Allocation MotorMixer::Allocate(double thrust_n, const core::Vec3& tau_B_n_m) const {
  Allocation out;
  // Collective first: every rotor carries a quarter, within its thrust range.
  const double f_each = std::clamp(0.25 * thrust_n, f_min_n_, f_max_n_);
  out.collective_clamped = f_each != 0.25 * thrust_n;
  core::Vec4 f = core::Vec4::Constant(f_each);
  // Roll and pitch next, scaled to fit around the collective.
  const core::Vec4 d_rp = per_tau_x_ * tau_B_n_m.x() + per_tau_y_ * tau_B_n_m.y();
  out.roll_pitch_scale = MaxScale(f, d_rp);
  f += out.roll_pitch_scale * d_rp;
  // Yaw last, within what roll and pitch left.
  const core::Vec4 d_yaw = per_tau_z_ * tau_B_n_m.z();
  out.yaw_scale = MaxScale(f, d_yaw);
  f += out.yaw_scale * d_yaw;
  // Speeds (four square roots at once); the clamp only removes rounding beyond the limits.
  out.w_rad_s = (f.cwiseMax(0.0) * inv_k_f_).cwiseSqrt().cwiseMax(w_min_rad_s_).cwiseMin(w_max_rad_s_);
  out.thrust_n = f.cwiseMax(f_min_n_).cwiseMin(f_max_n_);
  return out;
}

}  // namespace firetrack::control
