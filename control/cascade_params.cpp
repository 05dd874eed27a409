#include "control/cascade_params.hpp"

#include <numbers>

#include "core/param_table.hpp"

namespace firetrack::control {
namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // [rad/deg]
}  // namespace

const core::ParamTable<CascadeParams>& CascadeParamTable() {
  static const core::ParamTable<CascadeParams> table = [] {
    using core::Closed, core::OpenClosed, core::ClosedOpen;
    using P = CascadeParams;
    core::ParamTable<P> t("controller");
    t.Real("velocity_xy_p", &P::velocity_xy_p, "1/s", Closed(0.01, 50),
           "horizontal velocity P: acceleration command per velocity error");
    t.Real("velocity_xy_i", &P::velocity_xy_i, "1/s^2", Closed(0, 50), "horizontal velocity I");
    t.Real("velocity_xy_d", &P::velocity_xy_d, "-", Closed(0, 5),
           "horizontal velocity D (on the measured acceleration)");
    t.Real("velocity_z_p", &P::velocity_z_p, "1/s", Closed(0.01, 50), "vertical velocity P");
    t.Real("velocity_z_i", &P::velocity_z_i, "1/s^2", Closed(0, 50), "vertical velocity I");
    t.Real("velocity_z_d", &P::velocity_z_d, "-", Closed(0, 5), "vertical velocity D");
    t.Real("velocity_integrator_max_mps2", &P::velocity_integrator_max_mps2, "m/s^2", Closed(0, 20),
           "magnitude clamp of the velocity integrators");
    t.Real("anti_windup_scale", &P::anti_windup_scale, "-", Closed(0, 10),
           "back-calculation (tracking anti-windup): dI = K_i (e - scale / K_p x the acceleration the limits cut) h");
    t.Choice("velocity_integrator_hold", &P::velocity_integrator_hold, {"false", "true"},
             "hold an axis' velocity integrator while its P (+D) part alone exceeds the limits; `false` is "
             "PX4's plain back-calculation");
    t.Real("max_tilt_deg", &P::max_tilt_rad, "deg", Closed(1, 80),
           "largest tilt of the thrust vector from vertical")
        .Scaled(kRadPerDeg);
    t.Real("thrust_min_fraction", &P::thrust_min_fraction, "-", ClosedOpen(0, 1),
           "lowest collective thrust, a fraction of 4 k_f w_max^2; it must be below the weight")
        .Note("below the max");
    t.Real("thrust_max_fraction", &P::thrust_max_fraction, "-", Closed(0.01, 1),
           "highest collective thrust; the rest is kept for attitude control; it must exceed the weight");
    t.Real("max_descent_rate_mps", &P::max_descent_rate_mps, "m/s", Closed(0.1, 100),
           "sink-rate limit of the velocity setpoint (about 0.75 v_h: out of the vortex ring state)");
    t.Real("max_ascent_rate_mps", &P::max_ascent_rate_mps, "m/s", Closed(0.1, 100),
           "climb-rate limit of the velocity setpoint");
    t.Real("attitude_roll_pitch_p", &P::attitude_roll_pitch_p, "1/s", Closed(0.01, 50),
           "attitude P for roll and pitch (PX4's MC_ROLL_P)");
    t.Real("attitude_yaw_p", &P::attitude_yaw_p, "1/s", Closed(0, 50),
           "attitude P for yaw (PX4's MC_YAW_P); the yaw is held at its launch value");
    t.Real("rate_roll_pitch_max_deg_s", &P::rate_roll_pitch_max_rad_s, "deg/s", Closed(1, 1000),
           "roll and pitch rate limit (PX4's MC_ROLLRATE_MAX)")
        .Scaled(kRadPerDeg);
    t.Real("rate_yaw_max_deg_s", &P::rate_yaw_max_rad_s, "deg/s", Closed(1, 1000),
           "yaw rate limit (PX4's MC_YAWRATE_MAX)")
        .Scaled(kRadPerDeg);
    t.Vector("rate_p", &P::rate_p, "1/s", Closed(0.001, 200),
             "body-rate P per axis (roll, pitch, yaw): angular acceleration per rate error");
    t.Vector("rate_i", &P::rate_i, "1/s^2", Closed(0, 1000), "body-rate I per axis");
    t.Vector("rate_d", &P::rate_d, "-", Closed(0, 2), "body-rate D per axis (on the measured angular acceleration)");
    t.Real("rate_integrator_max_rad_s2", &P::rate_integrator_max_rad_s2, "rad/s^2", Closed(0, 1000),
           "per-axis clamp of the rate integrators");
    t.Real("velocity_loop_hz", &P::velocity_loop_hz, "Hz", Closed(1, 10000),
           "velocity loop rate (with the thrust vector and attitude setpoint): it runs every round(physics_hz / "
           "this) physics steps (at least every step) and holds its output in between; absent: every physics step, "
           "the single-rate cascade (docs/model.md, \"Loop rates\")")
        .Optional();
    t.Real("attitude_loop_hz", &P::attitude_loop_hz, "Hz", Closed(1, 10000),
           "attitude loop rate: every round(physics_hz / this) physics steps, held in between; absent: every "
           "physics step. The rate loop and the mixer always run every physics step")
        .Optional();
    t.Choice("setpoint_shaping", &P::setpoint_shaping, {"none", "jerk-limited"},
             "how the velocity loop takes its setpoint: `none` passes it through raw (PX4's OFFBOARD); "
             "`jerk-limited` tracks a jerk-limited S-curve towards it, x and y time-synchronised, and feeds its "
             "acceleration forward (PX4's auto modes; docs/model.md, \"Setpoint shaping\")");
    t.Real("max_accel_hor_mps2", &P::max_accel_hor_mps2, "m/s^2", Closed(0.1, 20),
           "jerk-limited shaping: acceleration limit of each horizontal axis (PX4's MPC_ACC_HOR)");
    t.Real("max_jerk_mps3", &P::max_jerk_mps3, "m/s^3", Closed(0.1, 100),
           "jerk-limited shaping: jerk limit of every axis, vertical included (PX4's MPC_JERK_AUTO)");
    t.Real("max_accel_up_mps2", &P::max_accel_up_mps2, "m/s^2", Closed(0.1, 20),
           "jerk-limited shaping: upward acceleration limit (PX4's MPC_ACC_UP_MAX)");
    t.Real("max_accel_down_mps2", &P::max_accel_down_mps2, "m/s^2", Closed(0.1, 20),
           "jerk-limited shaping: downward acceleration limit (PX4's MPC_ACC_DOWN_MAX)");
    t.Renamed("controller.tilt_max_deg", "max_tilt_deg");
    t.AddCheck([](const P& p) -> core::Verdict {
      if (p.thrust_min_fraction < p.thrust_max_fraction) return std::nullopt;
      return core::ParamVerdict{{"controller.thrust_min_fraction", "controller.thrust_max_fraction"},
                                "need controller.thrust_min_fraction < controller.thrust_max_fraction, got " +
                                    core::FormatNumber(p.thrust_min_fraction) + " and " +
                                    core::FormatNumber(p.thrust_max_fraction)};
    });
    return t;
  }();
  return table;
}

core::Verdict CascadeParamsVerdict(const CascadeParams& c, const core::AirframeParams& a) {
  // The collective range [min, max] x 4 k_f w_max^2 must hold the weight strictly inside.
  const double weight = a.mass_kg * core::kGravity;
  const double full = 4.0 * a.RotorThrust_n(a.rotor_speed_max_rad_s);
  const double ceiling = c.thrust_max_fraction * full;
  if (!(ceiling > weight)) {
    return core::ParamVerdict{
        {a.MassKey(), "rotors.thrust_coefficient", "rotors.speed_max_rad_s", "controller.thrust_max_fraction"},
        "the airframe cannot hover: controller.thrust_max_fraction x 4 x rotors.thrust_coefficient x "
        "rotors.speed_max_rad_s^2 = " +
            core::FormatNumber(ceiling) + " N must exceed the weight " + a.MassText() + " x g = " +
            core::FormatNumber(weight) + " N"};
  }
  const double floor = c.thrust_min_fraction * full;
  if (!(floor < weight)) {
    return core::ParamVerdict{
        {a.MassKey(), "rotors.thrust_coefficient", "rotors.speed_max_rad_s", "controller.thrust_min_fraction"},
        "the controller cannot descend: controller.thrust_min_fraction x 4 x rotors.thrust_coefficient x "
        "rotors.speed_max_rad_s^2 = " +
            core::FormatNumber(floor) + " N must be below the weight " + a.MassText() + " x g = " +
            core::FormatNumber(weight) + " N"};
  }
  return std::nullopt;
}

}  // namespace firetrack::control
