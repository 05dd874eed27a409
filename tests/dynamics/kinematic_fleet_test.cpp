// The paper's MoveAll (dynamics/kinematic_fleet.hpp): each UAV takes its setpoint at once.

#include "dynamics/kinematic_fleet.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace firetrack::dynamics {
namespace {

// A kinematic UAV has no controller between it and its setpoint: it tracks the setpoint it
// was given (and flies it: p += v dt), a crashed one tracks none.
TEST(KinematicFleetTest, EachUavTracksTheSetpointItWasGivenAndACrashedOneNone) {
  KinematicFleet fleet;
  std::vector<core::UavState> uavs(3);
  uavs[1].p_WB = core::Vec3(10.0, 0.0, 50.0);
  uavs[2].crashed = true;
  fleet.Launch(uavs);
  EXPECT_EQ(fleet.tracked_setpoint_W(0), core::Vec3::Zero()) << "before the first Advance";
  const std::vector<core::Vec3> v_sp = {{1.0, -2.0, 0.5}, {0.0, 5.0, 0.0}, {3.0, 3.0, 0.0}};
  fleet.Advance(v_sp, 2.0, uavs);
  EXPECT_EQ(fleet.tracked_setpoint_W(0), v_sp[0]);
  EXPECT_EQ(fleet.tracked_setpoint_W(1), v_sp[1]);
  EXPECT_EQ(uavs[1].p_WB, core::Vec3(10.0, 10.0, 50.0));
  EXPECT_EQ(fleet.tracked_setpoint_W(2), core::Vec3::Zero());
  EXPECT_EQ(uavs[2].v_WB, core::Vec3::Zero());
  EXPECT_THROW(fleet.tracked_setpoint_W(3), std::out_of_range);
}

}  // namespace
}  // namespace firetrack::dynamics
