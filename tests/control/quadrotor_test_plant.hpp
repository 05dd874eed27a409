#pragma once
// A small Newton-Euler quadrotor for closed-loop tests of the low-level controller, built
// only from core::AirframeParams and the physics docs/design.md section 7 asks of the Bullet fleet:
// gravity 9.81 along -z_W, first-order motor lag, rotor thrust k_f w^2 along +z_B at the
// rotor hubs, yaw reaction -spin_i k_m w_i^2 about z_B, body drag
// F = -0.5 rho |v_air| diag(S_side, S_side, S_top) v_air in world axes (v_air = v - wind),
// semi-implicit Euler for the velocities and an exact quaternion step for the attitude.

#include <cmath>

#include "core/airframe_params.hpp"
#include "core/rigid_body_state.hpp"
#include "core/types.hpp"

namespace firetrack::test {

/// Collective thrust and body torque [T, tau_x, tau_y, tau_z] (N, N m in B) of rotor speeds
/// w (order FR, RL, FL, RR), straight from the airframe's geometry: thrust k_f w^2 along
/// +z_B at each hub, and the yaw reaction -spin_i k_m w_i^2 about z_B.
inline core::Vec4 RotorWrench(const core::AirframeParams& a, const core::Vec4& w_rad_s) {
  double thrust_n = 0.0;
  core::Vec3 tau_B = core::Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    const double w2 = w_rad_s[i] * w_rad_s[i];
    const double f = a.thrust_coefficient * w2;
    thrust_n += f;
    tau_B += a.RotorPosition_B(i).cross(core::Vec3(0.0, 0.0, f));
    tau_B.z() += -core::AirframeParams::SpinDirection(i) * a.torque_coefficient * w2;
  }
  return core::Vec4(thrust_n, tau_B.x(), tau_B.y(), tau_B.z());
}

class QuadrotorTestPlant {
 public:
  QuadrotorTestPlant(const core::AirframeParams& airframe, const core::RigidBodyState& initial)
      : airframe_(airframe), state_(initial) {}

  /// Wind: air velocity over the ground, world frame [m/s].
  void set_wind_W(const core::Vec3& wind_W) { wind_W_ = wind_W; }
  /// When on, state() hands out -q_WB on every other step (as Bullet may: same rotation).
  void set_flip_quaternion_sign(bool on) { flip_sign_ = on; }

  /// The state a controller sees after the last step.
  core::RigidBodyState state() const {
    core::RigidBodyState s = state_;
    if (flip_sign_ && steps_ % 2 == 1) s.q_WB.coeffs() = -s.q_WB.coeffs();
    return s;
  }

  /// Advances by h_s under rotor speed commands w_cmd (order FR, RL, FL, RR) [rad/s].
  void Step(const core::Vec4& w_cmd_rad_s, double h_s) {
    const core::AirframeParams& a = airframe_;
    // Motor lag, exact for a command held over the step.
    const double blend = a.motor_time_constant_s > 0.0 ? 1.0 - std::exp(-h_s / a.motor_time_constant_s) : 1.0;
    state_.w_rotor_rad_s += blend * (w_cmd_rad_s - state_.w_rotor_rad_s);
    // Rotor forces and torques in B.
    const core::Vec4 wrench = RotorWrench(a, state_.w_rotor_rad_s);
    const double thrust_n = wrench[0];
    const core::Vec3 tau_B = wrench.tail<3>();
    // Translational: thrust, drag against the air, gravity.
    const core::Mat3 R_WB = state_.q_WB.toRotationMatrix();
    const core::Vec3 v_air = state_.v_WB - wind_W_;
    const core::Vec3 drag_area(a.drag_area_side_m2, a.drag_area_side_m2, a.drag_area_top_m2);
    const core::Vec3 drag_W = -0.5 * a.air_density_kg_m3 * v_air.norm() * drag_area.cwiseProduct(v_air);
    const core::Vec3 F_W = R_WB.col(2) * thrust_n + drag_W - core::Vec3(0.0, 0.0, a.mass_kg * core::kGravity);
    state_.v_WB += F_W / a.mass_kg * h_s;
    state_.p_WB += state_.v_WB * h_s;
    // Rotational: Euler's equations in B.
    const core::Vec3& J = a.inertia_kg_m2;
    const core::Vec3 w = state_.w_WB_B;
    state_.w_WB_B += (tau_B - w.cross(J.cwiseProduct(w))).cwiseQuotient(J) * h_s;
    // q <- q (x) exp(w h / 2), the body rate held over the step.
    const double angle = state_.w_WB_B.norm() * h_s;
    if (angle > 0.0) {
      const core::Quat dq(Eigen::AngleAxisd(angle, state_.w_WB_B.normalized()));
      state_.q_WB = (state_.q_WB * dq).normalized();
    }
    ++steps_;
  }

 private:
  core::AirframeParams airframe_;
  core::RigidBodyState state_;
  core::Vec3 wind_W_ = core::Vec3::Zero();
  bool flip_sign_ = false;
  long steps_ = 0;
};

}  // namespace firetrack::test
