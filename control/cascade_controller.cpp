#include "control/cascade_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::control {

namespace {

constexpr double kMinNorm = 1e-9;  // below this a vector has no direction

// Returns p if it, the airframe and the two together are valid (their tables and checks);
// throws std::invalid_argument naming the key, its range and the value otherwise.
const CascadeParams& Validated(const CascadeParams& p, const core::AirframeParams& a) {
  constexpr const char* kWho = "CascadeController";
  core::ValidateAirframeParams(a, kWho);
  CascadeParamTable().Validate(p, kWho);
  core::RequireValid(kWho, CascadeParamsVerdict(p, a));
  return p;
}

SmoothingLimits LimitsOf(const CascadeParams& p) {
  return SmoothingLimits{p.max_accel_hor_mps2, p.max_jerk_mps3, p.max_accel_up_mps2, p.max_accel_down_mps2};
}

}  // namespace

CascadeController::CascadeController(const CascadeParams& params,
                                     const core::AirframeParams& airframe)
    : params_(Validated(params, airframe)),
      mixer_(airframe),
      smoothing_(LimitsOf(params_)),
      shaping_(params_.setpoint_shaping == SetpointShaping::kJerkLimited) {
  mass_kg_ = airframe.mass_kg;
  inv_mass_kg_ = 1.0 / airframe.mass_kg;
  inertia_kg_m2_ = airframe.inertia_kg_m2;
  vel_p_ = core::Vec3(params.velocity_xy_p, params.velocity_xy_p, params.velocity_z_p);
  vel_i_ = core::Vec3(params.velocity_xy_i, params.velocity_xy_i, params.velocity_z_i);
  vel_d_ = core::Vec3(params.velocity_xy_d, params.velocity_xy_d, params.velocity_z_d);
  vel_aw_ = params.anti_windup_scale * vel_p_.cwiseInverse();
  vel_int_max_sq_ = params.velocity_integrator_max_mps2 * params.velocity_integrator_max_mps2;
  thrust_min_n_ = params.thrust_min_fraction * mixer_.full_thrust_n();
  thrust_max_n_ = params.thrust_max_fraction * mixer_.full_thrust_n();
  const double tan_tilt = std::tan(params.max_tilt_rad);
  tan_max_tilt_sq_ = tan_tilt * tan_tilt;
  att_p_ = core::Vec3(params.attitude_roll_pitch_p, params.attitude_roll_pitch_p, params.attitude_yaw_p);
  // Setpoint shaping's largest lead: the velocity error whose P term alone asks the
  // acceleration the limits allow (tilt at hover thrust; the collective ceiling and floor).
  const double a_xy_max = core::kGravity * tan_tilt;
  shaping_lead_ = core::Vec3(a_xy_max / vel_p_.x(), a_xy_max / vel_p_.y(), 0.0);
  shaping_lead_up_z_ = (thrust_max_n_ * inv_mass_kg_ - core::kGravity) / vel_p_.z();
  shaping_lead_down_z_ = (core::kGravity - thrust_min_n_ * inv_mass_kg_) / vel_p_.z();
  rate_max_ = core::Vec3(params.rate_roll_pitch_max_rad_s, params.rate_roll_pitch_max_rad_s,
                         params.rate_yaw_max_rad_s);
  Reset(core::RigidBodyState{});
}

void CascadeController::Reset(const core::RigidBodyState& state) {
  // The held heading is x_B projected on the xy plane (y_B turned by -90 deg if x_B is vertical).
  const double q_norm_sq = state.q_WB.squaredNorm();
  const core::Mat3 R_WB = q_norm_sq > kMinNorm ? state.q_WB.normalized().toRotationMatrix()
                                               : core::Mat3::Identity();
  core::Vec2 heading(R_WB(0, 0), R_WB(1, 0));
  if (heading.squaredNorm() < kMinNorm) heading = core::Vec2(R_WB(1, 1), -R_WB(0, 1));
  heading_W_ = heading.normalized();
  y_heading_W_ = core::Vec3(-heading_W_.y(), heading_W_.x(), 0.0);
  vel_int_.setZero();
  rate_int_.setZero();
  v_prev_WB_ = state.v_WB;
  w_prev_WB_B_ = state.w_WB_B;
  smoothing_.Reset(state.v_WB);  // shaping starts where the vehicle is, without acceleration
  v_loop_sp_W_ = state.v_WB;
  a_ff_W_.setZero();
  // Hover-like diagnostics until the first Update.
  thrust_sp_W_ = core::Vec3(0.0, 0.0, mass_kg_ * core::kGravity);
  accel_sp_W_.setZero();
  q_sp_WB_ = core::Quat(Eigen::AngleAxisd(std::atan2(heading_W_.y(), heading_W_.x()),
                                          core::Vec3::UnitZ()));
  w_sp_B_.setZero();
  tau_sp_B_.setZero();
  thrust_n_ = thrust_sp_W_.z();
  allocation_ = Allocation{};
  // Every loop runs on the first Update.
  velocity_countdown_ = 0;
  attitude_countdown_ = 0;
  velocity_elapsed_s_ = 0.0;
  velocity_updates_ = 0;
  attitude_updates_ = 0;
}

int CascadeController::StepsPerUpdate(double rate_hz, double h_s) {
  if (!(rate_hz > 0.0)) return 1;  // not given: every physics step
  return static_cast<int>(std::max(1L, std::lround(1.0 / (rate_hz * h_s))));
}

core::Vec4 CascadeController::Update(const core::RigidBodyState& state, const core::Vec3& v_sp_W,
                                     double h_s) {
  if (!(h_s > 0.0)) throw std::invalid_argument("CascadeController::Update: h_s must be > 0");
  if (h_s != loop_h_s_) {  // the loop periods in physics steps of this h
    loop_h_s_ = h_s;
    velocity_every_ = StepsPerUpdate(params_.velocity_loop_hz, h_s);
    attitude_every_ = StepsPerUpdate(params_.attitude_loop_hz, h_s);
    velocity_countdown_ = std::min(velocity_countdown_, velocity_every_);  // a shorter h: no longer wait
    attitude_countdown_ = std::min(attitude_countdown_, attitude_every_);
  }
  // Each outer loop runs where its period has elapsed (the first step after Reset too) and
  // holds its output in between; the rate loop and the mixer run every step.
  velocity_elapsed_s_ += h_s;
  if (--velocity_countdown_ <= 0) {
    UpdateVelocity(state, v_sp_W, velocity_elapsed_s_);
    velocity_elapsed_s_ = 0.0;
    velocity_countdown_ = velocity_every_;
    ++velocity_updates_;
  }
  if (--attitude_countdown_ <= 0) {
    UpdateAttitude(state);
    attitude_countdown_ = attitude_every_;
    ++attitude_updates_;
  }
  return UpdateRate(state, h_s);
}

void CascadeController::UpdateVelocity(const core::RigidBodyState& state, const core::Vec3& v_sp_W,
                                       double h_s) {
  const double inv_h = 1.0 / h_s;
  const core::Vec3 g_W(0.0, 0.0, core::kGravity);

  // Velocity PI(D): acceleration command from the (vertically clamped) velocity error.
  core::Vec3 v_sp = v_sp_W;
  v_sp.z() = std::clamp(v_sp.z(), -params_.max_descent_rate_mps, params_.max_ascent_rate_mps);
  if (shaping_) {  // track the jerk-limited profile towards the raw setpoint instead
    smoothing_.Advance(v_sp, h_s);
    // A profile further ahead of the vehicle than the error at which the P term alone meets
    // the thrust limits is one the vehicle cannot follow: held there, it waits for the
    // vehicle instead of running on and winding up the way back.
    shaping_lead_.z() = smoothing_.acceleration_W().z() > 0.0 ? shaping_lead_up_z_ : shaping_lead_down_z_;
    smoothing_.HoldLead(state.v_WB, shaping_lead_);
    v_sp = smoothing_.velocity_W();
    a_ff_W_ = smoothing_.acceleration_W();
  }
  v_loop_sp_W_ = v_sp;
  const core::Vec3 e_v = v_sp - state.v_WB;
  const core::Vec3 dv_dt = (state.v_WB - v_prev_WB_) * inv_h;  // D on measurement: no setpoint kick
  v_prev_WB_ = state.v_WB;
  // The shaped acceleration joins the P(+D) part: neither is the integrator's doing.
  const core::Vec3 a_pd = shaping_ ? core::Vec3(vel_p_.cwiseProduct(e_v) - vel_d_.cwiseProduct(dv_dt) + a_ff_W_)
                                   : core::Vec3(vel_p_.cwiseProduct(e_v) - vel_d_.cwiseProduct(dv_dt));
  const core::Vec3 a_unsat = a_pd + vel_int_;

  // Thrust vector, vertical priority: clamp the vertical part to the collective limits, then
  // shrink the horizontal part to the tilt limit and to what the collective limit leaves.
  core::Vec3 F_W = mass_kg_ * (a_unsat + g_W);
  F_W.z() = std::clamp(F_W.z(), thrust_min_n_, thrust_max_n_);
  const double xy_sq = F_W.x() * F_W.x() + F_W.y() * F_W.y();
  const double xy_max_sq = std::min(tan_max_tilt_sq_ * F_W.z() * F_W.z(),
                                    thrust_max_n_ * thrust_max_n_ - F_W.z() * F_W.z());
  if (xy_sq > xy_max_sq) {
    const double shrink = std::sqrt(std::max(xy_max_sq, 0.0) / xy_sq);
    F_W.x() *= shrink;
    F_W.y() *= shrink;
  }
  thrust_sp_W_ = F_W;
  accel_sp_W_ = F_W * inv_mass_kg_ - g_W;

  // Tracking anti-windup (PX4): the integrator sees the error minus (scale / K_p) times the
  // acceleration the limits cut. Optionally an axis (vertical; horizontal pair) holds while
  // its P(+D) part alone exceeds the limits: the integrator is not the cause then, and the
  // back-calculation would drive it against the error. Then a magnitude clamp.
  core::Vec3 dI = vel_i_.cwiseProduct(e_v - vel_aw_.cwiseProduct(a_unsat - accel_sp_W_)) * h_s;
  if (params_.velocity_integrator_hold) {
    const core::Vec3 F_pd = mass_kg_ * (a_pd + g_W);
    if (F_pd.x() * F_pd.x() + F_pd.y() * F_pd.y() > xy_max_sq) dI.x() = dI.y() = 0.0;
    if (F_pd.z() < thrust_min_n_ || F_pd.z() > thrust_max_n_) dI.z() = 0.0;
  }
  vel_int_ += dI;
  const double int_sq = vel_int_.squaredNorm();
  if (int_sq > vel_int_max_sq_) vel_int_ *= std::sqrt(vel_int_max_sq_ / int_sq);

  // Attitude setpoint: z_B along the thrust, x_B = y_heading x z_B (so x_B projects onto
  // the held heading). Both are normalised from F directly, so the two square roots run
  // side by side. |F| >= F_z >= thrust_min, and |y_heading x F| >= F_z since y_heading is
  // horizontal: the guards only catch a zero collective limit.
  const core::Vec3 x_dir = y_heading_W_.cross(F_W);
  const double thrust_n = F_W.norm();
  const double x_norm = x_dir.norm();
  core::Mat3 R_sp;
  R_sp.col(2) = thrust_n > kMinNorm ? core::Vec3(F_W * (1.0 / thrust_n)) : core::Vec3::UnitZ();
  R_sp.col(0) = x_norm > kMinNorm ? core::Vec3(x_dir * (1.0 / x_norm))
                                  : core::Vec3(heading_W_.x(), heading_W_.y(), 0.0);
  R_sp.col(1) = R_sp.col(2).cross(R_sp.col(0));
  q_sp_WB_ = core::Quat(R_sp);
  thrust_n_ = thrust_n;
}

void CascadeController::UpdateAttitude(const core::RigidBodyState& state) {
  // Quaternion attitude P on the shorter of the two equivalent error rotations.
  core::Quat q_e = state.q_WB.conjugate() * q_sp_WB_;
  if (q_e.w() < 0.0) q_e.coeffs() = -q_e.coeffs();
  w_sp_B_ = (2.0 * att_p_.cwiseProduct(q_e.vec())).cwiseMax(-rate_max_).cwiseMin(rate_max_);
}

core::Vec4 CascadeController::UpdateRate(const core::RigidBodyState& state, double h_s) {
  // Body-rate PID: angular acceleration, then torque with the gyroscopic term.
  const double inv_h = 1.0 / h_s;
  const core::Vec3& w_B = state.w_WB_B;
  const core::Vec3 e_w = w_sp_B_ - w_B;
  const core::Vec3 dw_dt = (w_B - w_prev_WB_B_) * inv_h;
  w_prev_WB_B_ = w_B;
  const CascadeParams& rp = params_;
  const core::Vec3 alpha_B = rp.rate_p.cwiseProduct(e_w) + rate_int_ - rp.rate_d.cwiseProduct(dw_dt);
  if (!allocation_.saturated()) {  // freeze while the mixer clipped the last command
    const double lim = rp.rate_integrator_max_rad_s2;
    rate_int_ = (rate_int_ + rp.rate_i.cwiseProduct(e_w) * h_s).cwiseMax(-lim).cwiseMin(lim);
  }
  const core::Vec3 Jw = inertia_kg_m2_.cwiseProduct(w_B);
  tau_sp_B_ = inertia_kg_m2_.cwiseProduct(alpha_B) + w_B.cross(Jw);

  // Allocation with thrust priority.
  allocation_ = mixer_.Allocate(thrust_n_, tau_sp_B_);
  return allocation_.w_rad_s;
}

}  // namespace firetrack::control
