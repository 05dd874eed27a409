#include "control/velocity_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace firetrack::control {

namespace {

constexpr double kRelativeTimeTolerance = 1e-12;  // a stretched profile lasts at most this much longer than asked [-]
constexpr double kMinBracket = 1e-15;  // the root search stops at a bracket this narrow, relative [-]
constexpr int kMaxBracketDoublings = 60;  // limits scaled by 2^-60 outlast any useful profile
constexpr int kMaxRootSteps = 100;     // regula falsi steps (a handful are the rule)

double Sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

void RequirePositive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("VelocitySmoothing: ") + name + " must be finite and > 0, got " +
                                std::to_string(value));
  }
}

}  // namespace

VelocitySmoothing::VelocitySmoothing(const SmoothingLimits& limits) : limits_(limits) {
  RequirePositive("accel_hor_mps2", limits.accel_hor_mps2);
  RequirePositive("jerk_mps3", limits.jerk_mps3);
  RequirePositive("accel_up_mps2", limits.accel_up_mps2);
  RequirePositive("accel_down_mps2", limits.accel_down_mps2);
}

void VelocitySmoothing::Reset(const core::Vec3& v_W, const core::Vec3& a_W) {
  v_W_ = v_W;
  a_W_ = a_W;
  sync_scale_.setOnes();
}

JerkProfile VelocitySmoothing::MinimumTimeProfile(double a0, double v0, double v_target, double jerk_max,
                                                  double accel_pos, double accel_neg) {
  JerkProfile p;
  p.v_target_mps = v_target;
  // The velocity reached by bringing the acceleration to zero at once, at full jerk: the
  // side of the target it lies on decides the direction d of the change.
  const double v_stop = v0 + a0 * std::abs(a0) / (2.0 * jerk_max);
  const double d = Sign(v_target - v_stop);
  if (d == 0.0) {  // braking the acceleration now lands on the target: phase 3 only
    p.a_peak_mps2 = a0;
    p.jerk3_mps3 = -Sign(a0) * jerk_max;
    p.t3_s = std::abs(a0) / jerk_max;
    return p;
  }
  // Without a plateau, the peak acceleration a_p (in direction d) satisfies
  // v_target - v0 = (a_p^2 - a0^2) / (2 d j) + a_p^2 / (2 d j), i.e.
  // a_p^2 = j |v_target - v_stop| + a0^2 if a0 points along d, else j |v_target - v_stop|.
  const double cap = d > 0.0 ? accel_pos : accel_neg;
  const double peak_sq = jerk_max * std::abs(v_target - v_stop) + (d * a0 > 0.0 ? a0 * a0 : 0.0);
  const double peak_free = std::sqrt(peak_sq);
  const bool capped = peak_free > cap;
  const double a_peak = d * (capped ? cap : peak_free);
  p.a_peak_mps2 = a_peak;
  // Phase 1: from a0 to a_peak at full jerk (downwards if a0 starts beyond the cap).
  p.jerk1_mps3 = Sign(a_peak - a0) * jerk_max;
  p.t1_s = std::abs(a_peak - a0) / jerk_max;
  // Phase 3: from a_peak back to zero.
  p.jerk3_mps3 = -d * jerk_max;
  p.t3_s = std::abs(a_peak) / jerk_max;
  // Phase 2: the velocity phases 1 and 3 leave over, at the capped peak (none uncapped).
  if (capped) {
    const double dv13 = 0.5 * (a0 + a_peak) * p.t1_s + 0.5 * a_peak * p.t3_s;
    p.t2_s = std::max(0.0, (v_target - v0 - dv13) / a_peak);
  }
  return p;
}

void VelocitySmoothing::AdvanceAlong(const JerkProfile& p, double dt_s, double* a, double* v) {
  if (dt_s >= p.total_s()) {  // the profile ends inside this cycle: at rest in acceleration
    *a = 0.0;
    *v = p.v_target_mps;
    return;
  }
  double t = dt_s;
  // Phase 1: constant jerk; a phase run to its end lands exactly on its end acceleration.
  const double t1 = std::min(t, p.t1_s);
  *v += *a * t1 + 0.5 * p.jerk1_mps3 * t1 * t1;
  *a = t1 == p.t1_s ? p.a_peak_mps2 : *a + p.jerk1_mps3 * t1;
  t -= t1;
  if (t <= 0.0) return;
  // Phase 2: constant acceleration.
  const double t2 = std::min(t, p.t2_s);
  *v += *a * t2;
  t -= t2;
  if (t <= 0.0) return;
  // Phase 3: constant jerk back towards zero (t < t3 here: the end was handled above).
  const double t3 = std::min(t, p.t3_s);
  *v += *a * t3 + 0.5 * p.jerk3_mps3 * t3 * t3;
  *a += p.jerk3_mps3 * t3;
}

JerkProfile VelocitySmoothing::StretchedProfile(double a0, double v0, double v_target, double jerk_max,
                                                double accel_pos, double accel_neg, double total_s, double* scale,
                                                double scale_guess) {
  // Limits scaled by k = 1 / u. The duration is nearly linear in u (exactly, from rest,
  // while the plateau exists; as sqrt(u) without it), so regula falsi in u with the
  // Illinois correction converges in a few evaluations.
  const auto profile = [&](double u) {
    const double k = 1.0 / u;
    return MinimumTimeProfile(a0, v0, v_target, k * jerk_max, k * accel_pos, k * accel_neg);
  };
  *scale = 1.0;
  const JerkProfile full = profile(1.0);
  if (full.total_s() >= total_s || full.total_s() <= 0.0) return full;
  const double tol_s = kRelativeTimeTolerance * total_s;
  // Bracket: duration(u_lo) < total_s <= duration(u_hi), starting from the guess.
  double u_lo = 1.0, f_lo = full.total_s() - total_s;
  double u_hi = scale_guess > 0.0 && scale_guess < 1.0 ? 1.0 / scale_guess : 2.0;
  JerkProfile at_hi = profile(u_hi);
  double f_hi = at_hi.total_s() - total_s;
  for (int i = 0; f_hi < 0.0 && i < kMaxBracketDoublings; ++i) {
    u_lo = u_hi;
    f_lo = f_hi;
    u_hi *= 2.0;
    at_hi = profile(u_hi);
    f_hi = at_hi.total_s() - total_s;
  }
  // Shrink the bracket until the upper end lasts at most tol_s longer than asked.
  double w_lo = f_lo, w_hi = f_hi;  // the ends' weights (Illinois halves a stale one)
  int stale = 0;                    // +1: the upper end moved last, -1: the lower
  for (int i = 0; i < kMaxRootSteps && f_hi > tol_s && u_hi - u_lo > kMinBracket * u_hi; ++i) {
    double u = u_hi - w_hi * (u_hi - u_lo) / (w_hi - w_lo);
    if (!(u > u_lo && u < u_hi)) u = 0.5 * (u_lo + u_hi);
    const JerkProfile at_u = profile(u);
    const double f = at_u.total_s() - total_s;
    if (f >= 0.0) {
      u_hi = u;
      f_hi = w_hi = f;
      at_hi = at_u;
      if (stale == 1) w_lo *= 0.5;
      stale = 1;
    } else {
      u_lo = u;
      f_lo = w_lo = f;
      if (stale == -1) w_hi *= 0.5;
      stale = -1;
    }
  }
  *scale = 1.0 / u_hi;
  return at_hi;
}

void VelocitySmoothing::Advance(const core::Vec3& v_target_W, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("VelocitySmoothing::Advance: dt_s must be > 0");
  const SmoothingLimits& l = limits_;
  // Horizontal: each axis' minimum time; the earlier one is stretched to the later.
  JerkProfile x = MinimumTimeProfile(a_W_.x(), v_W_.x(), v_target_W.x(), l.jerk_mps3, l.accel_hor_mps2,
                                     l.accel_hor_mps2);
  JerkProfile y = MinimumTimeProfile(a_W_.y(), v_W_.y(), v_target_W.y(), l.jerk_mps3, l.accel_hor_mps2,
                                     l.accel_hor_mps2);
  // The last cycle's scale is the first guess: unchanged while the target is.
  core::Vec2 scale = core::Vec2::Ones();
  if (x.total_s() < y.total_s()) {
    x = StretchedProfile(a_W_.x(), v_W_.x(), v_target_W.x(), l.jerk_mps3, l.accel_hor_mps2, l.accel_hor_mps2,
                         y.total_s(), &scale.x(), sync_scale_.x());
  } else if (y.total_s() < x.total_s()) {
    y = StretchedProfile(a_W_.y(), v_W_.y(), v_target_W.y(), l.jerk_mps3, l.accel_hor_mps2, l.accel_hor_mps2,
                         x.total_s(), &scale.y(), sync_scale_.y());
  }
  sync_scale_ = scale;
  // Vertical: on its own, up and down limits apart.
  const JerkProfile z =
      MinimumTimeProfile(a_W_.z(), v_W_.z(), v_target_W.z(), l.jerk_mps3, l.accel_up_mps2, l.accel_down_mps2);
  AdvanceAlong(x, dt_s, &a_W_.x(), &v_W_.x());
  AdvanceAlong(y, dt_s, &a_W_.y(), &v_W_.y());
  AdvanceAlong(z, dt_s, &a_W_.z(), &v_W_.z());
}

bool VelocitySmoothing::HoldLead(const core::Vec3& v_W, const core::Vec3& max_lead) {
  bool held = false;
  for (int i = 0; i < 3; ++i) {
    const double d = Sign(a_W_[i]);
    if (d == 0.0 || d * (v_W_[i] - v_W[i]) <= max_lead[i]) continue;  // following, or at rest in acceleration
    v_W_[i] = v_W[i] + d * max_lead[i];
    a_W_[i] = 0.0;
    held = true;
  }
  return held;
}

}  // namespace firetrack::control
