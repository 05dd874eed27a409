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
