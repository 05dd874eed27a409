#include "control/fleet_controller.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace firetrack::control {
namespace {

using core::Vec3;
using core::Vec4;

const core::AirframeParams kAirframe{};
constexpr double kH = 1.0 / 400.0;

core::RigidBodyState StateAtYaw(double yaw_rad) {
  core::RigidBodyState s;
  s.q_WB = core::Quat(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()));
  s.w_rotor_rad_s.setConstant(kAirframe.HoverRotorSpeed_rad_s());
  return s;
}

TEST(FleetControllerTest, EachUavFliesItsOwnControllerLikeAStandaloneOne) {
  FleetController fleet({}, kAirframe, 3);
  ASSERT_EQ(fleet.uav_count(), 3);
  CascadeController alone0({}, kAirframe), alone2({}, kAirframe);
  // UAVs 0 and 2 hold different yaws; the same state then asks them for different commands.
  fleet.Reset(0, StateAtYaw(0.0));
  fleet.Reset(2, StateAtYaw(1.5));
  alone0.Reset(StateAtYaw(0.0));
  alone2.Reset(StateAtYaw(1.5));
  core::RigidBodyState s = StateAtYaw(0.7);
  s.v_WB = Vec3(1.0, -0.5, 0.2);
  for (int k = 0; k < 10; ++k) {
    const Vec3 v_sp(3.0, 1.0, 0.5);
    const Vec4 w0 = fleet.Update(0, s, v_sp, kH);
    const Vec4 w2 = fleet.Update(2, s, v_sp, kH);
    EXPECT_EQ(w0, alone0.Update(s, v_sp, kH));
    EXPECT_EQ(w2, alone2.Update(s, v_sp, kH));
    EXPECT_NE(w0, w2);
  }
  // UAV 1 was never touched: its integrators are still clear.
  EXPECT_EQ(fleet.controller(1).velocity_integral(), Vec3::Zero());
  EXPECT_NE(fleet.controller(0).velocity_integral(), Vec3::Zero());
}

TEST(FleetControllerTest, ResetClearsOnlyThatUav) {
  FleetController fleet({}, kAirframe, 2);
  core::RigidBodyState s = StateAtYaw(0.0);
  // 0.5 m/s off: a P demand of 1.75 m/s^2, inside the tilt limit, so the integrator runs
  // (at 2 m/s, 7 m/s^2 > g tan 35 deg = 6.87 m/s^2 would hold it).
  s.v_WB = Vec3(0.5, 0.0, 0.0);
  fleet.Update(0, s, Vec3::Zero(), kH);
  fleet.Update(1, s, Vec3::Zero(), kH);
  fleet.Reset(1, s);
  EXPECT_NE(fleet.controller(0).velocity_integral(), Vec3::Zero());
  EXPECT_EQ(fleet.controller(1).velocity_integral(), Vec3::Zero());
}

// With jerk-limited shaping the setpoint a UAV tracks is its S-curve's velocity: from rest
// towards a 5 m/s step it has moved, but by no more than jerk x t^2 / 2 after t (the S-curve's
// first phase, constant jerk from zero acceleration); without shaping there is none.
TEST(FleetControllerTest, TheShapedSetpointIsTheSCurvesVelocityAndNoneWithoutShaping) {
  CascadeParams shaped;
  shaped.setpoint_shaping = SetpointShaping::kJerkLimited;
  FleetController with(shaped, kAirframe, 2), without({}, kAirframe, 2);
  const core::RigidBodyState s = StateAtYaw(0.0);
  with.Reset(1, s);
  without.Reset(1, s);
  const Vec3 v_sp(5.0, 0.0, 0.0);
  const int updates = 20;
  for (int k = 0; k < updates; ++k) {
    with.Update(1, s, v_sp, kH);
    without.Update(1, s, v_sp, kH);
  }
  ASSERT_TRUE(with.shaped_setpoint_W(1).has_value());
  const Vec3 v = *with.shaped_setpoint_W(1);
  const double t = updates * kH;
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LE(v.x(), shaped.max_jerk_mps3 * t * t / 2.0 + 1e-12);
  EXPECT_EQ(v.y(), 0.0);
  EXPECT_EQ(v, with.controller(1).velocity_loop_sp_W());  // what its velocity loop tracked
  EXPECT_FALSE(without.shaped_setpoint_W(1).has_value());
  EXPECT_THROW(with.shaped_setpoint_W(2), std::out_of_range);
}

TEST(FleetControllerTest, RejectsABadCountAndOutOfRangeIndices) {
  EXPECT_THROW(FleetController({}, kAirframe, 0), std::invalid_argument);
  CascadeParams bad;
  bad.attitude_roll_pitch_p = -1.0;
  EXPECT_THROW(FleetController(bad, kAirframe, 2), std::invalid_argument);
  FleetController fleet({}, kAirframe, 2);
  EXPECT_THROW(fleet.Reset(2, StateAtYaw(0.0)), std::out_of_range);
  EXPECT_THROW(fleet.Update(-1, StateAtYaw(0.0), Vec3::Zero(), kH), std::out_of_range);
  EXPECT_THROW(fleet.controller(5), std::out_of_range);
}

}  // namespace
}  // namespace firetrack::control
