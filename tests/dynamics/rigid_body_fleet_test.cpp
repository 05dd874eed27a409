#include "dynamics/rigid_body_fleet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace firetrack::dynamics {
namespace {

constexpr double kHz = 400.0;        // physics rate of these tests [Hz]
constexpr double kH = 1.0 / kHz;     // physics step [s]
constexpr double kFastMotor_s = 1e-4;  // motor lag that settles within one step: exp(-h/tau) = e^-25

// Returns fixed rotor speed commands, one set per UAV (the last set for UAVs beyond),
// and counts its calls.
class ConstantController final : public core::FlightController {
 public:
  explicit ConstantController(std::vector<core::Vec4> commands) : commands_(std::move(commands)) {}
  explicit ConstantController(const core::Vec4& command) : commands_{command} {}

  void Reset(int, const core::RigidBodyState&) override { ++resets; }
  core::Vec4 Update(int uav, const core::RigidBodyState&, const core::Vec3&, double h_s) override {
    if (static_cast<std::size_t>(uav) >= updates.size()) updates.resize(uav + 1, 0);
    ++updates[uav];
    last_h_s = h_s;
    return commands_[std::min<std::size_t>(uav, commands_.size() - 1)];
  }

  int resets = 0;
  std::vector<long> updates;  // per UAV
  double last_h_s = 0.0;

 private:
  std::vector<core::Vec4> commands_;
};

core::AirframeParams NoDragAirframe() {
  core::AirframeParams a;
  a.drag_area_side_m2 = 0.0;
  a.drag_area_top_m2 = 0.0;
  return a;
}

RigidBodyFleetParams Params(const core::AirframeParams& a, const core::Vec3& wind_W = core::Vec3::Zero()) {
  RigidBodyFleetParams p;
  p.airframe = a;
  p.physics_hz = kHz;
  p.wind_W = wind_W;
  return p;
}

std::vector<core::UavState> UavsAt(const std::vector<core::Vec3>& positions) {
  std::vector<core::UavState> uavs(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) uavs[i].p_WB = positions[i];
  return uavs;
}

core::Vec4 Hover(const core::AirframeParams& a) { return core::Vec4::Constant(a.HoverRotorSpeed_rad_s()); }

TEST(RigidBodyFleetTest, FreeFallWithRotorsOffFollowsSemiImplicitEuler) {
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;  // thrust falls to e^-50 of the weight in the first step
  ConstantController off(core::Vec4::Zero());
  RigidBodyFleet fleet(Params(a), off);
  const double z0 = 100.0;
  std::vector<core::UavState> uavs = UavsAt({{10.0, 20.0, z0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 1.0, uavs);

  // Bullet's semi-implicit Euler: v_n = -g n h, z_n = z0 - g h^2 n (n + 1) / 2, which is
  // the analytic z0 - g t^2 / 2 shifted by -g h t / 2 (1.2 cm at t = 1 s).
  const double n = 400.0, t = n * kH;
  EXPECT_NEAR(uavs[0].p_WB.z(), z0 - core::kGravity * kH * kH * n * (n + 1.0) / 2.0, 1e-9);
  EXPECT_NEAR(uavs[0].p_WB.z(), z0 - core::kGravity * t * t / 2.0, core::kGravity * kH * t / 2.0 + 1e-9);
  EXPECT_NEAR(uavs[0].v_WB.z(), -core::kGravity * t, 1e-9);
  EXPECT_EQ(uavs[0].p_WB.x(), 10.0);
  EXPECT_EQ(uavs[0].p_WB.y(), 20.0);
  EXPECT_FALSE(uavs[0].crashed);
  EXPECT_EQ(fleet.physics_steps(), 400);
}

TEST(RigidBodyFleetTest, HoverSpeedsWithoutDragHoldTheBodyStillAndLevel) {
  const core::AirframeParams a = NoDragAirframe();
  ConstantController hover(Hover(a));
  RigidBodyFleet fleet(Params(a), hover);
  std::vector<core::UavState> uavs = UavsAt({{100.0, 200.0, 50.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  for (int k = 0; k < 10; ++k) fleet.Advance(v_sp, 1.0, uavs);

  EXPECT_LT(uavs[0].v_WB.norm(), 1e-9);
  EXPECT_LT((uavs[0].p_WB - core::Vec3(100.0, 200.0, 50.0)).norm(), 1e-9);
  EXPECT_LT(uavs[0].max_tilt_rad, 1e-12);
  EXPECT_LT(fleet.rigid_state(0).w_WB_B.norm(), 1e-12);
  EXPECT_EQ(hover.resets, 1);
  EXPECT_EQ(hover.updates[0], 4000);
  EXPECT_EQ(hover.last_h_s, kH);
}

TEST(RigidBodyFleetTest, MotorSpeedFollowsItsCommandWithTheExactFirstOrderLag) {
  const core::AirframeParams a;  // tau = 30 ms
  const core::Vec4 cmd(400.0, 300.0, 200.0, 100.0);
  ConstantController c(cmd);
  RigidBodyFleet fleet(Params(a), c);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const double w0 = a.HoverRotorSpeed_rad_s();
  EXPECT_EQ(fleet.rigid_state(0).w_rotor_rad_s, core::Vec4::Constant(w0));
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 0.1, uavs);  // 40 steps
  const double decay = std::exp(-0.1 / a.motor_time_constant_s);
  for (int r = 0; r < 4; ++r) {
    EXPECT_NEAR(fleet.rigid_state(0).w_rotor_rad_s[r], cmd[r] + (w0 - cmd[r]) * decay, 1e-9) << r;
  }
}

TEST(RigidBodyFleetTest, WindDragsAHoveringBodyDownwindTowardsTheWindSpeed) {
  const core::AirframeParams a;  // S_side = 0.018 m^2, rho = 1.225 kg/m^3, m = 1.82 kg (calibrated)
  const double wind = 5.0;
  ConstantController hover(Hover(a));
  RigidBodyFleet fleet(Params(a, core::Vec3(wind, 0.0, 0.0)), hover);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());

  // F = -0.5 rho |v_air| S_side v_air with v_air = -wind: the first semi-implicit step
  // gains exactly F(0) h / m.
  const double k = 0.5 * a.air_density_kg_m3 * a.drag_area_side_m2 / a.mass_kg;  // [1/m]
  fleet.Advance(v_sp, kH, uavs);
  EXPECT_NEAR(uavs[0].v_WB.x() / kH, k * wind * wind, 1e-3 * k * wind * wind);
  EXPECT_NEAR(uavs[0].v_WB.y(), 0.0, 1e-15);

  // dv/dt = k (wind - v)^2 gives wind - v = 1 / (1 / wind + k t); Euler with h = 2.5 ms
  // stays within 1e-3 m/s of it over a minute.
  double t = kH;
  for (int s = 0; s < 60; ++s) {
    fleet.Advance(v_sp, 1.0, uavs);
    t += 1.0;
    const double v_exact = wind - 1.0 / (1.0 / wind + k * t);
    ASSERT_NEAR(uavs[0].v_WB.x(), v_exact, 1e-3) << "t = " << t;
  }
  // 1 / (1 / 5 + 0.00605 x 61) = 1.76 m/s short: 3.24 m/s, two thirds of the wind.
  EXPECT_GT(uavs[0].v_WB.x(), 0.6 * wind);
  EXPECT_LT(uavs[0].v_WB.x(), wind);
  EXPECT_LT(std::abs(uavs[0].v_WB.z()), 1e-9);  // thrust still carries exactly the weight
  EXPECT_LT(uavs[0].max_tilt_rad, 1e-12);       // drag acts at the centre of mass
}

TEST(RigidBodyFleetTest, FasterCcwRotorsYawTheBodyClockwiseAtTauOverIzz) {
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;
  // FR, RL (CCW) faster, FL, RR (CW) slower, together still carrying the weight; roll and
  // pitch torques cancel pairwise.
  const double w_h = a.HoverRotorSpeed_rad_s();
  const double w_ccw = w_h * std::sqrt(1.1), w_cw = w_h * std::sqrt(0.9);
  ConstantController c(core::Vec4(w_ccw, w_ccw, w_cw, w_cw));
  RigidBodyFleet fleet(Params(a), c);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 1.0, uavs);

  // tau_z = -k_m (w_ccw^2 + w_ccw^2) + k_m (w_cw^2 + w_cw^2) < 0: the body turns clockwise.
  const double tau_z = a.torque_coefficient * 2.0 * (w_cw * w_cw - w_ccw * w_ccw);
  const double alpha = tau_z / a.inertia_kg_m2.z();
  ASSERT_LT(alpha, 0.0);
  const core::RigidBodyState& s = fleet.rigid_state(0);
  EXPECT_NEAR(s.w_WB_B.z(), alpha * 1.0, 1e-9 * std::abs(alpha));
  EXPECT_LT(s.w_WB_B.head<2>().norm(), 1e-12);
  // Yaw angle of semi-implicit Euler: alpha h^2 n (n + 1) / 2.
  const double yaw = 2.0 * std::atan2(s.q_WB.z(), s.q_WB.w());
  EXPECT_NEAR(yaw, alpha * kH * kH * 400.0 * 401.0 / 2.0, 1e-9);
  EXPECT_LT(uavs[0].max_tilt_rad, 1e-9);
}

TEST(RigidBodyFleetTest, AngularVelocityIsReportedInBodyAxes) {
  // Roll and yaw torques together make the body tumble, so that body and world axes differ.
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;
  const double w_h = a.HoverRotorSpeed_rad_s();
  ConstantController c(core::Vec4(w_h, 1.05 * w_h, 1.0 * w_h, 0.95 * w_h));
  RigidBodyFleet fleet(Params(a), c);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 0.3, uavs);
  const core::Quat q0 = fleet.rigid_state(0).q_WB;
  fleet.Advance(v_sp, kH, uavs);
  const core::RigidBodyState& s = fleet.rigid_state(0);

  // Bullet turns the attitude by the new world-axis rate: q1 = exp(w_W h / 2) q0, exactly
  // (its exponential map), so w_W follows from q1 q0^-1 and the body-axis rate is R1^T w_W.
  core::Quat dq = s.q_WB * q0.conjugate();
  if (dq.w() < 0.0) dq.coeffs() = -dq.coeffs();
  const double half_angle = std::atan2(dq.vec().norm(), dq.w());
  const core::Vec3 w_W = 2.0 * half_angle / kH * dq.vec().normalized();
  const core::Vec3 w_B = s.q_WB.conjugate() * w_W;
  EXPECT_LT((s.w_WB_B - w_B).norm(), 1e-9 * w_W.norm());
  EXPECT_GT((s.w_WB_B - w_W).norm(), 1e-3 * w_W.norm());  // the frames differ enough to tell
}

TEST(RigidBodyFleetTest, TwoUavsFlyingIntoEachOtherMakeOneContact) {
  const core::AirframeParams a = NoDragAirframe();  // collision radius 0.5 m
  ConstantController hover(Hover(a));
  RigidBodyFleet fleet(Params(a), hover);
  // 2.1 m apart closing at 2 m/s: the spheres meet at t = 0.55 s, in the sixth 0.1 s Advance.
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}, {2.1, 0.0, 100.0}, {50.0, 0.0, 100.0}});
  uavs[0].v_WB = core::Vec3(1.0, 0.0, 0.0);
  uavs[1].v_WB = core::Vec3(-1.0, 0.0, 0.0);
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(3, core::Vec3::Zero());
  for (int k = 1; k <= 30; ++k) {
    fleet.Advance(v_sp, 0.1, uavs);
    if (k == 6) {
      ASSERT_EQ(fleet.new_contacts().size(), 1u) << "Advance " << k;
      EXPECT_EQ(fleet.new_contacts()[0], UavPair(0, 1));
    } else {
      EXPECT_TRUE(fleet.new_contacts().empty()) << "Advance " << k;
    }
  }
  // Restitution 0 and no bounce from the penetration correction: the head-on collision of
  // equal masses leaves both at rest, touching.
  EXPECT_LT(uavs[0].v_WB.norm(), 1e-6);
  EXPECT_LT(uavs[1].v_WB.norm(), 1e-6);
  EXPECT_NEAR((uavs[1].p_WB - uavs[0].p_WB).norm(), 2.0 * a.collision_radius_m, 1e-4);
  EXPECT_FALSE(uavs[0].crashed);
  EXPECT_FALSE(uavs[1].crashed);
}

TEST(RigidBodyFleetTest, UavDroppedWithRotorsOffCrashesOnTheGroundAndStaysThere) {
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;
  ConstantController off(core::Vec4::Zero());
  RigidBodyFleet fleet(Params(a), off);
  // The sphere (radius 0.5 m) reaches the ground after falling 1.5 m: t = sqrt(3 / g) = 0.553 s.
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 2.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 0.5, uavs);
  EXPECT_FALSE(uavs[0].crashed);
  fleet.Advance(v_sp, 0.1, uavs);
  ASSERT_TRUE(uavs[0].crashed);
  EXPECT_EQ(uavs[0].crash_cause, core::CrashCause::kGround);
  EXPECT_NEAR(uavs[0].p_WB.z(), a.collision_radius_m, 0.02);  // within a step's fall (1.4 cm)
  EXPECT_EQ(uavs[0].v_WB, core::Vec3::Zero());

  const core::Vec3 p = uavs[0].p_WB;
  const long updates = off.updates[0];
  fleet.Advance(v_sp, 1.0, uavs);
  EXPECT_EQ(uavs[0].p_WB, p);
  EXPECT_EQ(uavs[0].v_WB, core::Vec3::Zero());
  EXPECT_EQ(fleet.rigid_state(0).w_rotor_rad_s, core::Vec4::Zero());
  EXPECT_EQ(off.updates[0], updates);  // a crashed UAV is not controlled
}

TEST(RigidBodyFleetTest, StrongRollTorqueTiltsPastNinetyDegreesAndCrashes) {
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;
  const double w_h = a.HoverRotorSpeed_rad_s();
  // Left rotors (RL, FL: y > 0) faster than right ones: roll about +x_B, yaw torques cancel.
  const double hi = 1.2 * w_h, lo = 0.8 * w_h;
  ConstantController c(core::Vec4(lo, hi, hi, lo));
  RigidBodyFleet fleet(Params(a), c);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 1.0, uavs);

  ASSERT_TRUE(uavs[0].crashed);
  EXPECT_EQ(uavs[0].crash_cause, core::CrashCause::kTilt);
  EXPECT_GT(uavs[0].max_tilt_rad, std::numbers::pi / 2.0);
  EXPECT_LT(uavs[0].max_tilt_rad, std::numbers::pi / 2.0 + 0.1);  // crashed in the step it passed 90
  EXPECT_EQ(uavs[0].v_WB, core::Vec3::Zero());
  EXPECT_GT(uavs[0].p_WB.z(), 90.0);
  const core::Vec3 p = uavs[0].p_WB;
  fleet.Advance(v_sp, 1.0, uavs);
  EXPECT_EQ(uavs[0].p_WB, p);
}

TEST(RigidBodyFleetTest, UavCrashedBeforeAdvanceDoesNotMove) {
  core::AirframeParams a = NoDragAirframe();
  a.motor_time_constant_s = kFastMotor_s;
  ConstantController off(core::Vec4::Zero());
  RigidBodyFleet fleet(Params(a), off);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}, {10.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(2, core::Vec3::Zero());
  fleet.Advance(v_sp, 0.5, uavs);
  // An empty battery, as sim would mark it.
  uavs[1].crashed = true;
  uavs[1].crash_cause = core::CrashCause::kEnergy;
  const core::Vec3 p1 = uavs[1].p_WB;
  const double z0 = uavs[0].p_WB.z();
  fleet.Advance(v_sp, 1.0, uavs);

  EXPECT_EQ(uavs[1].p_WB, p1);
  EXPECT_EQ(uavs[1].v_WB, core::Vec3::Zero());
  EXPECT_EQ(uavs[1].crash_cause, core::CrashCause::kEnergy);
  EXPECT_EQ(off.updates[1], 200);  // controlled only before its battery ran out
  EXPECT_LT(uavs[0].p_WB.z(), z0 - 5.0);  // the other one keeps falling
  EXPECT_FALSE(uavs[0].crashed);
}

// A controller that shapes its setpoints: it answers a fixed shaped setpoint per UAV.
class ShapingController final : public core::FlightController {
 public:
  explicit ShapingController(core::Vec4 command) : command_(std::move(command)) {}
  void Reset(int, const core::RigidBodyState&) override {}
  core::Vec4 Update(int, const core::RigidBodyState&, const core::Vec3&, double) override { return command_; }
  std::optional<core::Vec3> shaped_setpoint_W(int uav) const override { return core::Vec3(uav, 0.5, -0.25); }

 private:
  core::Vec4 command_;
};

// The setpoint a UAV tracks: the one it was given by a controller that does not shape it,
// the controller's shaped one otherwise; zero before the first Advance and for a UAV that
// was crashed when Advance was called (as sim gives it no setpoint either).
TEST(RigidBodyFleetTest, TheTrackedSetpointIsTheGivenOrTheControllersShapedOneAndZeroWhenCrashed) {
  const core::AirframeParams a = NoDragAirframe();
  ConstantController plain(Hover(a));
  ShapingController shaping(Hover(a));
  RigidBodyFleet given(Params(a), plain), shaped(Params(a), shaping);
  for (RigidBodyFleet* fleet : {&given, &shaped}) {
    std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}, {10.0, 0.0, 100.0}, {20.0, 0.0, 100.0}});
    uavs[2].crashed = true;  // launched crashed: no body
    fleet->Launch(uavs);
    EXPECT_EQ(fleet->tracked_setpoint_W(0), core::Vec3::Zero()) << "before the first Advance";
    const std::vector<core::Vec3> v_sp = {{1.0, 2.0, 0.5}, {-3.0, 0.0, 0.0}, {4.0, 4.0, 0.0}};
    fleet->Advance(v_sp, 0.1, uavs);
    const bool shapes = fleet == &shaped;
    EXPECT_EQ(fleet->tracked_setpoint_W(0), shapes ? core::Vec3(0.0, 0.5, -0.25) : v_sp[0]);
    EXPECT_EQ(fleet->tracked_setpoint_W(1), shapes ? core::Vec3(1.0, 0.5, -0.25) : v_sp[1]);
    EXPECT_EQ(fleet->tracked_setpoint_W(2), core::Vec3::Zero()) << "crashed before Advance";
    uavs[1].crashed = true;  // an empty battery, as sim would mark it
    uavs[1].crash_cause = core::CrashCause::kEnergy;
    fleet->Advance(v_sp, 0.1, uavs);
    EXPECT_EQ(fleet->tracked_setpoint_W(1), core::Vec3::Zero());
    EXPECT_THROW(fleet->tracked_setpoint_W(3), std::out_of_range);
    EXPECT_THROW(fleet->tracked_setpoint_W(-1), std::out_of_range);
  }
}

// A small fleet with wind, a collision and a crash, run for 5 s.
std::vector<core::UavState> RunBusyFleet(RigidBodyFleet& fleet) {
  std::vector<core::UavState> uavs =
      UavsAt({{0.0, 0.0, 100.0}, {2.3, 0.1, 100.2}, {20.0, 0.0, 100.0}, {40.0, 5.0, 1.5}});
  uavs[0].v_WB = core::Vec3(1.0, 0.0, 0.0);
  uavs[1].v_WB = core::Vec3(-1.0, 0.0, 0.1);
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(uavs.size(), core::Vec3::Zero());
  for (int k = 0; k < 5; ++k) fleet.Advance(v_sp, 1.0, uavs);
  return uavs;
}

TEST(RigidBodyFleetTest, SameInputsGiveBitIdenticalStatesAndARelaunchRepeatsThem) {
  const core::AirframeParams a;
  const double w_h = a.HoverRotorSpeed_rad_s();
  const std::vector<core::Vec4> commands{core::Vec4(w_h, 1.01 * w_h, w_h, 0.99 * w_h), core::Vec4::Constant(w_h),
                                         core::Vec4(w_h, w_h, 1.02 * w_h, w_h), core::Vec4::Zero()};
  ConstantController c1(commands), c2(commands);
  RigidBodyFleet f1(Params(a, core::Vec3(3.0, -1.0, 0.0)), c1);
  RigidBodyFleet f2(Params(a, core::Vec3(3.0, -1.0, 0.0)), c2);
  const std::vector<core::UavState> u1 = RunBusyFleet(f1);
  const std::vector<core::UavState> u2 = RunBusyFleet(f2);
  const std::vector<core::UavState> u3 = RunBusyFleet(f1);  // relaunched
  EXPECT_TRUE(u1[3].crashed);  // the low one hit the ground
  for (std::size_t i = 0; i < u1.size(); ++i) {
    for (const auto* u : {&u2, &u3}) {
      EXPECT_EQ(u1[i].p_WB, (*u)[i].p_WB) << i;
      EXPECT_EQ(u1[i].v_WB, (*u)[i].v_WB) << i;
      EXPECT_EQ(u1[i].q_WB.coeffs(), (*u)[i].q_WB.coeffs()) << i;
      EXPECT_EQ(u1[i].max_tilt_rad, (*u)[i].max_tilt_rad) << i;
      EXPECT_EQ(u1[i].crashed, (*u)[i].crashed) << i;
    }
    EXPECT_EQ(f1.rigid_state(static_cast<int>(i)).w_WB_B, f2.rigid_state(static_cast<int>(i)).w_WB_B) << i;
  }
}

// ---------------------------------------------------------------------------------------
// A wind source: sampled every round(physics_hz / wind_sample_hz) physics steps, held between

// Answers a new air velocity at each sample and records its calls.
class RecordingWind final : public core::WindSource {
 public:
  struct Call {
    int uav;
    double t_s, dt_s;
    core::Vec3 p_WB;    // the state it was handed
    core::Vec3 answer;  // what it answered
  };
  void Reset(int uav) override { resets.push_back(uav); }
  core::Vec3 Sample(int uav, const core::RigidBodyState& state, double t_s, double dt_s) override {
    const core::Vec3 answer(0.01 * static_cast<double>(calls.size()), -0.5 * uav, 0.001);
    calls.push_back({uav, t_s, dt_s, state.p_WB, answer});
    return answer;
  }
  std::vector<int> resets;
  std::vector<Call> calls;
};

// Records the wind and state each physics step hands the observer.
class WindObserver final : public core::PhysicsObserver {
 public:
  struct Step {
    int uav;
    core::Vec3 p_WB, wind_W;
  };
  void OnPhysicsStep(int uav, const core::RigidBodyState& state, const core::Vec3& wind_W, double) override {
    steps.push_back({uav, state.p_WB, wind_W});
  }
  std::vector<Step> steps;
};

TEST(RigidBodyFleetTest, AWindSourceIsSampledEveryRoundedPhysicsStepsAndItsAnswerHeld) {
  // physics 400 Hz: 50 Hz samples every 8 steps, 150 Hz every round(2.67) = 3, 400 Hz and
  // 10000 Hz every step, 1 Hz every 400.
  const std::pair<double, long> rates[] = {{50.0, 8}, {150.0, 3}, {400.0, 1}, {10000.0, 1}, {1.0, 400}};
  for (const auto& [hz, every] : rates) {
    ConstantController hover(Hover(core::AirframeParams{}));
    RigidBodyFleetParams p = Params(core::AirframeParams{}, core::Vec3(9.0, 9.0, 9.0));
    p.wind_sample_hz = hz;
    RigidBodyFleet fleet(p, hover);
    RecordingWind wind;
    WindObserver observer;
    fleet.set_wind_source(&wind);
    fleet.set_observer(&observer);
    std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}, {30.0, 0.0, 100.0}});
    fleet.Launch(uavs);
    EXPECT_EQ(wind.resets, (std::vector<int>{0, 1})) << hz;
    EXPECT_EQ(fleet.wind_W(1), p.wind_W) << "before the first step: params.wind_W";
    const std::vector<core::Vec3> v_sp(2, core::Vec3::Zero());
    fleet.Advance(v_sp, 0.5, uavs);  // 200 physics steps, then 200 more
    fleet.Advance(v_sp, 0.5, uavs);

    // Samples at physics steps 0, every, 2 every, ... < 400, UAV by UAV, at t = step h for dt
    // = every h, each handed the state at the start of its step.
    const long samples = (400 + every - 1) / every;
    ASSERT_EQ(wind.calls.size(), static_cast<std::size_t>(2 * samples)) << hz;
    for (long m = 0; m < samples; ++m) {
      for (int i = 0; i < 2; ++i) {
        const RecordingWind::Call& c = wind.calls[static_cast<std::size_t>(2 * m + i)];
        EXPECT_EQ(c.uav, i);
        EXPECT_DOUBLE_EQ(c.t_s, static_cast<double>(m * every) * kH) << hz << ", sample " << m;
        EXPECT_DOUBLE_EQ(c.dt_s, static_cast<double>(every) * kH) << hz;
      }
    }
    // Each physics step hands the observer the last sample's answer: the wind its drag sees.
    ASSERT_EQ(observer.steps.size(), 800u);
    for (long k = 0; k < 400; ++k) {
      for (int i = 0; i < 2; ++i) {
        const WindObserver::Step& s = observer.steps[static_cast<std::size_t>(2 * k + i)];
        const RecordingWind::Call& held = wind.calls[static_cast<std::size_t>(2 * (k / every) + i)];
        ASSERT_EQ(s.uav, i);
        ASSERT_EQ(s.wind_W, held.answer) << hz << ", step " << k << ", UAV " << i;
        if (k % every == 0) {
          ASSERT_EQ(s.p_WB, held.p_WB) << hz << ", step " << k;
        }
      }
    }
    // wind_W(i): the held value of the last physics step.
    EXPECT_EQ(fleet.wind_W(0), wind.calls[static_cast<std::size_t>(2 * (samples - 1))].answer) << hz;
    EXPECT_EQ(fleet.wind_W(1), wind.calls.back().answer) << hz;
    EXPECT_THROW(fleet.wind_W(2), std::out_of_range);
  }
}

// Answers the same air velocity always.
class SteadyWind final : public core::WindSource {
 public:
  explicit SteadyWind(const core::Vec3& wind_W) : wind_W_(wind_W) {}
  void Reset(int) override {}
  core::Vec3 Sample(int, const core::RigidBodyState&, double, double) override { return wind_W_; }

 private:
  core::Vec3 wind_W_;
};

TEST(RigidBodyFleetTest, ASourceAnsweringTheParamsWindFliesTheSameBitsAsNoSource) {
  const core::AirframeParams a;
  const double w_h = a.HoverRotorSpeed_rad_s();
  const std::vector<core::Vec4> commands{core::Vec4(w_h, 1.01 * w_h, w_h, 0.99 * w_h), core::Vec4::Constant(w_h),
                                         core::Vec4(w_h, w_h, 1.02 * w_h, w_h), core::Vec4::Zero()};
  const core::Vec3 wind_W(3.0, -1.0, 0.0);
  ConstantController c1(commands), c2(commands);
  RigidBodyFleet without(Params(a, wind_W), c1);
  RigidBodyFleetParams p = Params(a);  // no params wind: the source alone blows
  p.wind_sample_hz = 20.0;
  RigidBodyFleet with(p, c2);
  SteadyWind steady(wind_W);
  with.set_wind_source(&steady);
  const std::vector<core::UavState> u1 = RunBusyFleet(without);
  const std::vector<core::UavState> u2 = RunBusyFleet(with);
  for (std::size_t i = 0; i < u1.size(); ++i) {
    EXPECT_EQ(u1[i].p_WB, u2[i].p_WB) << i;
    EXPECT_EQ(u1[i].v_WB, u2[i].v_WB) << i;
    EXPECT_EQ(u1[i].q_WB.coeffs(), u2[i].q_WB.coeffs()) << i;
    EXPECT_EQ(u1[i].crashed, u2[i].crashed) << i;
  }
  EXPECT_EQ(with.wind_W(0), wind_W);
  // A UAV that crashed keeps its last wind.
  EXPECT_TRUE(u2[3].crashed);
  EXPECT_EQ(with.wind_W(3), wind_W);
}

TEST(RigidBodyFleetTest, StepCountIsRoundedAndAtLeastOne) {
  ConstantController hover(Hover(core::AirframeParams{}));
  RigidBodyFleet fleet(Params(core::AirframeParams{}), hover);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  fleet.Advance(v_sp, 0.0051, uavs);  // 2.04 steps -> 2
  EXPECT_EQ(fleet.physics_steps(), 2);
  EXPECT_DOUBLE_EQ(hover.last_h_s, 0.0051 / 2.0);
  fleet.Advance(v_sp, 1e-4, uavs);  // 0.04 steps -> 1
  EXPECT_EQ(fleet.physics_steps(), 3);
}

TEST(RigidBodyFleetTest, BadParametersAndCallsThrow) {
  ConstantController c(core::Vec4::Zero());
  RigidBodyFleetParams p;
  p.physics_hz = 10.0;
  EXPECT_THROW(RigidBodyFleet(p, c), std::invalid_argument);
  p = RigidBodyFleetParams{};
  p.airframe.mass_kg = 0.0;
  EXPECT_THROW(RigidBodyFleet(p, c), std::invalid_argument);
  p = RigidBodyFleetParams{};
  p.airframe.collision_radius_m = -1.0;
  EXPECT_THROW(RigidBodyFleet(p, c), std::invalid_argument);
  for (const double hz : {0.0, 0.5, 10001.0, std::nan("")}) {
    p = RigidBodyFleetParams{};
    p.wind_sample_hz = hz;
    EXPECT_THROW(RigidBodyFleet(p, c), std::invalid_argument) << hz;
  }

  RigidBodyFleet fleet(RigidBodyFleetParams{}, c);
  std::vector<core::UavState> uavs = UavsAt({{0.0, 0.0, 100.0}});
  const std::vector<core::Vec3> v_sp(1, core::Vec3::Zero());
  EXPECT_THROW(fleet.Advance(v_sp, 1.0, uavs), std::logic_error);
  fleet.Launch(uavs);
  EXPECT_THROW(fleet.Advance(v_sp, 0.0, uavs), std::invalid_argument);
  EXPECT_THROW(fleet.Advance({}, 1.0, uavs), std::invalid_argument);
  EXPECT_THROW(fleet.rigid_state(1), std::out_of_range);
}

}  // namespace
}  // namespace firetrack::dynamics
