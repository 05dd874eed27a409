// Jerk-limited setpoint shaping (docs/design.md section 19): the S-curve kernel against closed-form
// facts (limits, minimum time, the exact polynomials, x/y synchronisation), and the cascade
// with and without it against the small plant of quadrotor_test_plant.hpp.

#include "control/velocity_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/cascade_controller.hpp"
#include "core/rng.hpp"
#include "tests/control/quadrotor_test_plant.hpp"

namespace firetrack::control {
namespace {

using core::Vec3;
using core::Vec4;

constexpr double kCycleS = 0.01;  // the shipped velocity loop: 100 Hz
constexpr double kPi = std::numbers::pi;
const SmoothingLimits kLimits{};  // PX4's defaults: a_hor 3, j 4, a_up 4, a_down 3

// Rounding allowances: the profile's numbers are O(10), a double carries ~16 digits, and a
// secant over one 10 ms cycle divides an acceleration's rounding by 0.01.
constexpr double kAccelSlack = 1e-12;   // [m/s^2]
constexpr double kJerkSlack = 1e-9;     // [m/s^3]
// Arrived: the velocity within 1e-9 m/s of the target. A velocity within rounding (1e-15)
// of a target it approaches at zero acceleration is sqrt(2 x 1e-15 / j) = 2e-8 s from it,
// so a profile whose end falls on a cycle may have those 2e-8 s (and 1e-7 m/s^2) left.
constexpr double kArrivedMps = 1e-9;
constexpr double kArrivedMps2 = 1e-6;
bool Arrived(double v, double a, double target) {
  return std::abs(v - target) <= kArrivedMps && std::abs(a) <= kArrivedMps2;
}

// The S-curve's closed-form duration from rest for a change dv > 0 with limits a, j.
double ClosedFormTime(double dv, double a, double j) {
  return dv >= a * a / j ? dv / a + a / j : 2.0 * std::sqrt(dv / j);
}

// The S-curve's closed-form velocity at time t from rest towards dv > 0 (trapezoid or
// triangle of acceleration).
double ClosedFormVelocity(double dv, double a, double j, double t) {
  const double T = ClosedFormTime(dv, a, j);
  const double t1 = dv >= a * a / j ? a / j : 0.5 * T;  // ramp-up time
  const double a_peak = j * t1;
  if (t <= 0.0) return 0.0;
  if (t >= T) return dv;
  if (t <= t1) return 0.5 * j * t * t;
  if (t <= T - t1) return 0.5 * j * t1 * t1 + a_peak * (t - t1);
  return dv - 0.5 * j * (T - t) * (T - t);
}

// Flies the smoother towards `target` from (v0, a0) for `seconds`, checking the limits on
// every cycle; returns the time of arrival (the end of the first cycle after which every
// axis has Arrived), or -1.
double FlyChecked(VelocitySmoothing& s, const Vec3& target, double seconds, const std::string& what) {
  double arrival = -1.0;
  const int cycles = static_cast<int>(std::lround(seconds / kCycleS));
  for (int k = 1; k <= cycles; ++k) {
    const Vec3 a_before = s.acceleration_W();
    s.Advance(target, kCycleS);
    const Vec3& a = s.acceleration_W();
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(a[i]), kLimits.accel_hor_mps2 + kAccelSlack) << what << " axis " << i << " cycle " << k;
    }
    EXPECT_LE(a.z(), kLimits.accel_up_mps2 + kAccelSlack) << what << " cycle " << k;
    EXPECT_GE(a.z(), -kLimits.accel_down_mps2 - kAccelSlack) << what << " cycle " << k;
    // Piecewise-linear acceleration: its secant over a cycle is bounded by the jerk limit.
    const Vec3 jerk = (a - a_before) / kCycleS;
    EXPECT_LE(jerk.cwiseAbs().maxCoeff(), kLimits.jerk_mps3 + kJerkSlack) << what << " cycle " << k;
    bool arrived = true;
    for (int i = 0; i < 3; ++i) arrived = arrived && Arrived(s.velocity_W()[i], a[i], target[i]);
    if (arrival < 0.0 && arrived) arrival = k * kCycleS;
  }
  return arrival;
}

// ---------------------------------------------------------------------------------------
// The kernel.

TEST(VelocitySmoothingTest, TheProfileNeverExceedsItsAccelerationAndJerkLimits) {
  struct Case {
    const char* what;
    Vec3 v0, a0, target;
  };
  const std::vector<Case> cases{
      {"0 -> 5 along x", Vec3::Zero(), Vec3::Zero(), Vec3(5.0, 0.0, 0.0)},
      {"+5 -> -5 reversal", Vec3(5.0, 0.0, 0.0), Vec3::Zero(), Vec3(-5.0, 0.0, 0.0)},
      {"-5 -> +5 reversal, diagonal", Vec3(-3.0, -4.0, 0.0), Vec3::Zero(), Vec3(3.0, 4.0, 0.0)},
      {"small step (triangle)", Vec3::Zero(), Vec3::Zero(), Vec3(0.5, -1.0, 0.2)},
      {"climb and sink", Vec3(0.0, 0.0, -3.0), Vec3::Zero(), Vec3(1.0, 2.0, 5.0)},
      {"start accelerating away from the target", Vec3(1.0, 0.0, 0.0), Vec3(2.5, -2.0, 3.5), Vec3(-3.0, 2.0, -3.0)},
      {"start accelerating towards the target", Vec3(0.0, 0.0, 0.0), Vec3(2.9, 2.9, -2.9), Vec3(0.2, 5.0, -0.1)},
  };
  for (const Case& c : cases) {
    VelocitySmoothing s(kLimits);
    s.Reset(c.v0, c.a0);
    const double arrival = FlyChecked(s, c.target, 15.0, c.what);
    EXPECT_GT(arrival, 0.0) << c.what << ": never arrived";
  }
  // A target that jumps every 0.3 s, as the potential field's relay does.
  VelocitySmoothing s(kLimits);
  s.Reset(Vec3::Zero());
  core::Rng rng(21);
  for (int jump = 0; jump < 200; ++jump) {
    const Vec3 target(rng.Uniform(-5, 5), rng.Uniform(-5, 5), rng.Uniform(-3, 5));
    FlyChecked(s, target, 0.3, "jump " + std::to_string(jump));
  }
}

TEST(VelocitySmoothingTest, AStepFromRestArrivesInTheSCurvesClosedFormTime) {
  // a^2 / j = 2.25 m/s with PX4's horizontal defaults: above it a trapezoid of acceleration,
  // below it a triangle; 2.25 itself is both. The same along z with a_up (4) and a_down (3).
  for (const double dv : {0.3, 1.0, 2.25, 3.0, 5.0, 10.0}) {
    for (const double sign : {1.0, -1.0}) {
      SCOPED_TRACE(sign * dv);
      const double a_hor = kLimits.accel_hor_mps2, j = kLimits.jerk_mps3;
      const double a_z = sign > 0.0 ? kLimits.accel_up_mps2 : kLimits.accel_down_mps2;
      // The kernel's own duration: the closed form to rounding.
      const JerkProfile p = VelocitySmoothing::MinimumTimeProfile(0.0, 0.0, sign * dv, j, a_hor, a_hor);
      EXPECT_NEAR(p.total_s(), ClosedFormTime(dv, a_hor, j), 1e-12);
      // Flown at 100 Hz: the arrival is the first cycle ending at (or, by rounding, within
      // 2e-8 s before) or after T.
      VelocitySmoothing s(kLimits);
      s.Reset(Vec3::Zero());
      const double arrival_x = FlyChecked(s, Vec3(sign * dv, 0.0, 0.0), 12.0, "x");
      EXPECT_NEAR(arrival_x, ClosedFormTime(dv, a_hor, j), kCycleS);
      s.Reset(Vec3::Zero());
      const double arrival_z = FlyChecked(s, Vec3(0.0, 0.0, sign * std::min(dv, 5.0)), 12.0, "z");
      EXPECT_NEAR(arrival_z, ClosedFormTime(std::min(dv, 5.0), a_z, j), kCycleS);
    }
  }
}

TEST(VelocitySmoothingTest, TheCycleUpdateIsTheExactPolynomialOfTheSCurve) {
  // Sampled at every cycle, the shaped velocity is the closed-form S-curve itself (not an
  // Euler approximation of it): the error is rounding, far below the j h^2 / 2 = 2e-4 m/s
  // an Euler step would leave in a cycle of constant jerk.
  for (const double dv : {1.0, 5.0}) {
    VelocitySmoothing s(kLimits);
    s.Reset(Vec3::Zero());
    double worst = 0.0;
    for (int k = 1; k <= 300; ++k) {
      s.Advance(Vec3(dv, 0.0, 0.0), kCycleS);
      worst = std::max(worst, std::abs(s.velocity_W().x() -
                                       ClosedFormVelocity(dv, kLimits.accel_hor_mps2, kLimits.jerk_mps3, k * kCycleS)));
    }
    EXPECT_LT(worst, 1e-12) << dv;
  }
}

TEST(VelocitySmoothingTest, XAndYArriveTogetherAlongAStraightLine) {
  // Target (5, 1) from rest: x needs 5/3 + 3/4 = 2.417 s, y alone 2 sqrt(1/4) = 1 s. y's
  // limits shrink by 1/5 so that the two profiles are the same shape: the direction stays
  // at atan(1/5) to the root search's precision (1e-12 of the duration), allowed 1e-9 rad.
  VelocitySmoothing s(kLimits);
  s.Reset(Vec3::Zero());
  const Vec3 target(5.0, 1.0, 0.0);
  const double heading = std::atan2(1.0, 5.0);
  double arrival_x = -1.0, arrival_y = -1.0, worst_angle = 0.0;
  for (int k = 1; k <= 400; ++k) {
    s.Advance(target, kCycleS);
    const Vec3& v = s.velocity_W();
    const Vec3& a = s.acceleration_W();
    if (arrival_x < 0.0 && Arrived(v.x(), a.x(), target.x())) arrival_x = k * kCycleS;
    if (arrival_y < 0.0 && Arrived(v.y(), a.y(), target.y())) arrival_y = k * kCycleS;
    worst_angle = std::max(worst_angle, std::abs(std::atan2(v.y(), v.x()) - heading));
  }
  EXPECT_NEAR(arrival_x, ClosedFormTime(5.0, 3.0, 4.0), kCycleS);
  EXPECT_NEAR(arrival_y, arrival_x, kCycleS);
  EXPECT_LT(worst_angle, 1e-9);
  EXPECT_EQ(s.sync_scale().y(), 1.0);  // arrived: nothing left to stretch

  // From a state out of proportion (moving (-2, 3), accelerating) the path cannot be
  // straight, but the two axes still arrive within a cycle of each other.
  s.Reset(Vec3(-2.0, 3.0, 0.0), Vec3(1.0, -0.5, 0.0));
  arrival_x = arrival_y = -1.0;
  for (int k = 1; k <= 800; ++k) {
    s.Advance(target, kCycleS);
    const Vec3& v = s.velocity_W();
    const Vec3& a = s.acceleration_W();
    if (arrival_x < 0.0 && Arrived(v.x(), a.x(), target.x())) arrival_x = k * kCycleS;
    if (arrival_y < 0.0 && Arrived(v.y(), a.y(), target.y())) arrival_y = k * kCycleS;
  }
  ASSERT_GT(arrival_x, 0.0);
  EXPECT_NEAR(arrival_y, arrival_x, kCycleS);
}

TEST(VelocitySmoothingTest, TheVerticalAxisIsShapedOnItsOwn) {
  // A horizontal change does not stretch z: a 2 m/s climb takes its own closed-form time
  // (triangle: 2 sqrt(2 / 4) = 1.41 s) while x needs 4.08 s.
  VelocitySmoothing s(kLimits);
  s.Reset(Vec3::Zero());
  double arrival_z = -1.0;
  for (int k = 1; k <= 500 && arrival_z < 0.0; ++k) {
    s.Advance(Vec3(10.0, 0.0, 2.0), kCycleS);
    if (Arrived(s.velocity_W().z(), s.acceleration_W().z(), 2.0)) arrival_z = k * kCycleS;
  }
  EXPECT_NEAR(arrival_z, ClosedFormTime(2.0, kLimits.accel_up_mps2, kLimits.jerk_mps3), kCycleS);
}

TEST(VelocitySmoothingTest, AProfileTheVehicleCannotFollowIsHeldAtTheLeadWithoutAcceleration) {
  VelocitySmoothing s(kLimits);
  s.Reset(Vec3(3.0, -3.0, 2.0), Vec3(2.0, -2.0, 1.0));
  const Vec3 lead(1.0, 1.0, 0.5);
  // x leads a vehicle at 1.5 by 1.5 along its acceleration: held at 1.5 + 1. y is ahead of
  // a vehicle at -2.5 by only 0.5 (within the lead); z is behind a vehicle at 4 (it cannot
  // lead towards a vehicle in front of it).
  EXPECT_TRUE(s.HoldLead(Vec3(1.5, -2.5, 4.0), lead));
  EXPECT_EQ(s.velocity_W(), Vec3(2.5, -3.0, 2.0));
  EXPECT_EQ(s.acceleration_W(), Vec3(0.0, -2.0, 1.0));
  // At rest in acceleration nothing leads, however far the vehicle is.
  s.Reset(Vec3(5.0, 0.0, 0.0));
  EXPECT_FALSE(s.HoldLead(Vec3(-5.0, 0.0, 0.0), lead));
  EXPECT_EQ(s.velocity_W(), Vec3(5.0, 0.0, 0.0));
}

TEST(VelocitySmoothingTest, ConstructorRejectsNonPositiveLimits) {
  SmoothingLimits l;
  l.jerk_mps3 = 0.0;
  EXPECT_THROW(VelocitySmoothing{l}, std::invalid_argument);
  l = {};
  l.accel_down_mps2 = std::nan("");
  EXPECT_THROW(VelocitySmoothing{l}, std::invalid_argument);
  VelocitySmoothing s(kLimits);
  EXPECT_THROW(s.Advance(Vec3::Zero(), 0.0), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------
// In the cascade, against the test plant at 400 Hz physics.

constexpr double kH = 1.0 / 400.0;  // physics step [s]
const core::AirframeParams kAirframe{};

bool SameBits(const Vec4& a, const Vec4& b) {
  for (int i = 0; i < 4; ++i) {
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  }
  return true;
}

core::RigidBodyState Hover() {
  core::RigidBodyState s;
  s.p_WB = Vec3(0.0, 0.0, 100.0);
  s.q_WB = core::Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  s.w_rotor_rad_s.setConstant(kAirframe.HoverRotorSpeed_rad_s());
  return s;
}

// A 5 m/s step, a turn with a climb, a reversal with a sink.
Vec3 Manoeuvre(int k) {
  if (k < 800) return Vec3(5.0, 0.0, 0.0);
  if (k < 1600) return Vec3(0.0, 5.0, 2.0);
  return Vec3(-3.0, -4.0, -1.0);
}

std::vector<Vec4> Commands(const CascadeParams& params, int steps) {
  CascadeController c(params, kAirframe);
  test::QuadrotorTestPlant plant(kAirframe, Hover());
  c.Reset(plant.state());
  std::vector<Vec4> w;
  for (int k = 0; k < steps; ++k) {
    w.push_back(c.Update(plant.state(), Manoeuvre(k), kH));
    plant.Step(w.back(), kH);
  }
  return w;
}

// Horizontal step response along x from the plant's state, as
// cascade_controller_test.cpp measures it.
struct StepResponse {
  double settle_s = 0.0;   // last time |v_xy - v_sp_xy| exceeded 2 % of |v_sp_xy|
  double overshoot = 0.0;  // max progress past the target along the step, / |step|
  double max_tilt_rad = 0.0;
};
StepResponse FlyStep(CascadeController& c, test::QuadrotorTestPlant& plant, double v_target, double seconds) {
  const double start = plant.state().v_WB.x();
  const double dir = v_target > start ? 1.0 : -1.0;
  StepResponse r;
  const int steps = static_cast<int>(std::lround(seconds / kH));
  for (int k = 1; k <= steps; ++k) {
    plant.Step(c.Update(plant.state(), Vec3(v_target, 0.0, 0.0), kH), kH);
    const core::RigidBodyState s = plant.state();
    const core::Vec2 e(s.v_WB.x() - v_target, s.v_WB.y());
    if (e.norm() > 0.02 * std::abs(v_target)) r.settle_s = k * kH;
    r.overshoot = std::max(r.overshoot, dir * e.x() / std::abs(v_target - start));
    r.max_tilt_rad = std::max(r.max_tilt_rad, std::acos(std::clamp(s.q_WB.toRotationMatrix()(2, 2), -1.0, 1.0)));
  }
  return r;
}

CascadeParams Shipped(SetpointShaping shaping) {
  CascadeParams p;
  p.velocity_loop_hz = 100.0;
  p.attitude_loop_hz = 200.0;
  p.setpoint_shaping = shaping;
  return p;
}

TEST(VelocitySmoothingCascadeTest, WithoutShapingTheLimitsChangeNoBit) {
  // `none` ignores the shaping limits: the commands of the manoeuvre are the same bits as
  // with the defaults, single-rate and at the shipped rates.
  for (const double hz : {0.0, 100.0}) {
    CascadeParams p;
    p.velocity_loop_hz = hz;
    CascadeParams q = p;
    q.max_accel_hor_mps2 = 7.0;
    q.max_jerk_mps3 = 50.0;
    q.max_accel_up_mps2 = 1.0;
    q.max_accel_down_mps2 = 9.0;
    const std::vector<Vec4> a = Commands(p, 2400), b = Commands(q, 2400);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_TRUE(SameBits(a[k], b[k])) << hz << " Hz, step " << k;
  }
  // The converse: jerk-limited does change them.
  CascadeParams shaped;
  shaped.setpoint_shaping = SetpointShaping::kJerkLimited;
  const std::vector<Vec4> a = Commands(CascadeParams{}, 400), b = Commands(shaped, 400);
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) differing += SameBits(a[k], b[k]) ? 0 : 1;
  EXPECT_GT(differing, 390);
}

TEST(VelocitySmoothingCascadeTest, TheVelocityLoopTracksTheShapedProfileAndFeedsItsAccelerationForward) {
  // Open loop, a fixed hovering state: after n velocity-loop runs of 10 ms the loop's
  // setpoint is the smoother's own state after n Advances, and the acceleration command is
  // K_p (v_shaped - v) + I + a_shaped (no limits bind at these sizes).
  const CascadeParams p = Shipped(SetpointShaping::kJerkLimited);
  CascadeController c(p, kAirframe);
  const core::RigidBodyState s = Hover();
  c.Reset(s);
  VelocitySmoothing reference(SmoothingLimits{p.max_accel_hor_mps2, p.max_jerk_mps3, p.max_accel_up_mps2,
                                              p.max_accel_down_mps2});
  reference.Reset(s.v_WB);
  const Vec3 target(5.0, -1.0, 1.0);
  double elapsed_s = 0.0;  // since the last run, summed as the controller sums it
  for (int k = 0; k < 40; ++k) {
    const long runs = c.velocity_updates();
    const Vec3 integral_before = c.velocity_integral();
    c.Update(s, target, kH);
    elapsed_s += kH;
    if (c.velocity_updates() == runs) continue;
    // The first run after Reset covers one physics step, the others four.
    reference.Advance(target, elapsed_s);
    elapsed_s = 0.0;
    EXPECT_EQ(c.velocity_loop_sp_W(), reference.velocity_W()) << k;
    EXPECT_EQ(c.accel_ff_W(), reference.acceleration_W()) << k;
    const Vec3 k_p(p.velocity_xy_p, p.velocity_xy_p, p.velocity_z_p);
    const Vec3 expected = k_p.cwiseProduct(reference.velocity_W() - s.v_WB) + integral_before + reference.acceleration_W();
    EXPECT_LT((c.accel_sp_W() - expected).norm(), 1e-12) << k;
  }
  // Without shaping the loop's setpoint is the raw one and nothing is fed forward.
  CascadeController raw(Shipped(SetpointShaping::kNone), kAirframe);
  raw.Reset(s);
  raw.Update(s, target, kH);
  EXPECT_EQ(raw.velocity_loop_sp_W(), target);
  EXPECT_EQ(raw.accel_ff_W(), Vec3::Zero());
}

TEST(VelocitySmoothingCascadeTest, ResetStartsTheProfileAtTheStatesVelocity) {
  // Launched at its setpoint (as the steady flights of the calibration are), the shaped
  // setpoint is the raw one from the first run on, bit for bit, with no feed-forward.
  core::RigidBodyState s = Hover();
  s.v_WB = Vec3(5.0, 0.0, 0.0);
  CascadeController c(Shipped(SetpointShaping::kJerkLimited), kAirframe);
  c.Reset(s);
  test::QuadrotorTestPlant plant(kAirframe, s);
  for (int k = 0; k < 400; ++k) {
    plant.Step(c.Update(plant.state(), Vec3(5.0, 0.0, 0.0), kH), kH);
    ASSERT_EQ(c.velocity_loop_sp_W(), Vec3(5.0, 0.0, 0.0)) << k;
    ASSERT_EQ(c.accel_ff_W(), Vec3::Zero()) << k;
  }
}

TEST(VelocitySmoothingCascadeTest, CommandsStayFiniteForWildSetpointsAndSteps) {
  // Setpoints from 0.01 to 1e6 m/s and steps from 1e-5 to 0.1 s, with Resets at wild
  // velocities: the shaped state and the rotor commands stay finite and in range.
  core::Rng rng(17);
  CascadeController c(Shipped(SetpointShaping::kJerkLimited), kAirframe);
  core::RigidBodyState s = Hover();
  for (int trial = 0; trial < 5000; ++trial) {
    if (trial % 50 == 0) {
      s.v_WB = Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)) * std::pow(10.0, rng.Uniform(-2, 3));
      c.Reset(s);
    }
    const Vec3 v_sp = std::pow(10.0, rng.Uniform(-2, 6)) * Vec3(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    const Vec4 w = c.Update(s, v_sp, std::pow(10.0, rng.Uniform(-5, -1)));
    ASSERT_TRUE(w.allFinite()) << "trial " << trial;
    EXPECT_GE(w.minCoeff(), kAirframe.rotor_speed_min_rad_s);
    EXPECT_LE(w.maxCoeff(), kAirframe.rotor_speed_max_rad_s);
    ASSERT_TRUE(c.velocity_loop_sp_W().allFinite()) << "trial " << trial;
    ASSERT_TRUE(c.accel_ff_W().allFinite()) << "trial " << trial;
  }
}

TEST(VelocitySmoothingCascadeTest, AShapedFiveMetrePerSecondStepTiltsLittleMoreThanTheShapingLimitAndBarelyOvershoots) {
  // A level acceleration a needs the tilt atan(a / g): 17.0 deg for a_hor = 3, where the raw
  // step tilts to the 35 deg limit. The flown acceleration lags the commanded one by the
  // attitude loop (1 / 6.5 = 0.15 s) and the motors (0.03 s), so the vehicle trails the
  // profile by up to ~0.2 m/s early on and its P term (3.5 / s) asks ~0.7 m/s^2 more than
  // the feed-forward: atan(3.7 / g) = 20.7 deg. Allowed: atan(a_hor / g) + 4 deg (21 deg).
  // The same lag carries the vehicle past the target at the end of the profile (which
  // itself never passes it): ~0.2 m/s of a 5 m/s step, allowed 5 % (DESIGN's target: 10 %).
  const CascadeParams shaped = Shipped(SetpointShaping::kJerkLimited);
  const double tilt_bound = std::atan(shaped.max_accel_hor_mps2 / core::kGravity) + 4.0 * kPi / 180.0;
  CascadeController c(shaped, kAirframe);
  test::QuadrotorTestPlant plant(kAirframe, Hover());
  c.Reset(plant.state());
  const StepResponse up = FlyStep(c, plant, 5.0, 10.0);
  EXPECT_LE(up.max_tilt_rad, tilt_bound);
  EXPECT_LE(up.overshoot, 0.05);
  // Within half a second of the profile's own 5/3 + 3/4 = 2.42 s.
  EXPECT_LE(up.settle_s, ClosedFormTime(5.0, 3.0, 4.0) + 0.5);
  const StepResponse back = FlyStep(c, plant, -5.0, 10.0);
  EXPECT_LE(back.max_tilt_rad, tilt_bound);
  EXPECT_LE(back.overshoot, 0.05);
  EXPECT_LE(back.settle_s, ClosedFormTime(10.0, 3.0, 4.0) + 0.5);
  RecordProperty("shaped_up_settle_s", std::to_string(up.settle_s));
  RecordProperty("shaped_up_tilt_deg", std::to_string(up.max_tilt_rad * 180.0 / kPi));
  RecordProperty("shaped_reversal_settle_s", std::to_string(back.settle_s));
  // The raw step, for contrast: it tilts well past the shaped bound.
  CascadeController raw(Shipped(SetpointShaping::kNone), kAirframe);
  test::QuadrotorTestPlant raw_plant(kAirframe, Hover());
  raw.Reset(raw_plant.state());
  EXPECT_GT(FlyStep(raw, raw_plant, 5.0, 10.0).max_tilt_rad, tilt_bound + 10.0 * kPi / 180.0);
}

}  // namespace
}  // namespace firetrack::control
