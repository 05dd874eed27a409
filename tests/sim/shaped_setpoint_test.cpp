// The shaped velocity setpoint a run records (sim::TrajectorySample::v_shaped_W, trajectory.csv's
// vx_shaped_mps, ...; docs/design.md section 19): with jerk-limited shaping it is an S-curve
// whose acceleration never exceeds the airframe's limits, so between two step ends it moves
// by at most accel x dt on each axis, while the field's raw setpoint jumps by more; without
// shaping, and in kinematic runs, it is the raw setpoint itself.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "config/config_reader.hpp"
#include "sim/batch.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

// Rounding of the S-curve's exact polynomials over a step's velocity-loop runs [m/s].
constexpr double kRoundingMps = 1e-9;

RunResult FlyTrain1(const Airframe* airframe, Dynamics dynamics, int uavs, int steps) {
  RunContext context;
  const int a = airframe != nullptr ? static_cast<int>(context.AddAirframe(*airframe)) : -1;
  Job job;
  job.scenario = context.AddScenario(test::ShortScenario("train-1", uavs, steps), a);
  job.gains = config::ReadGains("hand-tuned");
  job.dynamics = dynamics;
  job.energy = EnergyModel::kIdealised;
  job.airframe = a;
  job.record.trajectory = true;
  return RunJob(context, job);
}

TEST(ShapedSetpointTest, WithJerkLimitedShapingItMovesNoFasterThanTheAccelerationLimits) {
  const Airframe airframe = config::ReadAirframe("paper-quad");
  ASSERT_EQ(airframe.controller.setpoint_shaping, control::SetpointShaping::kJerkLimited);
  const control::CascadeParams& c = airframe.controller;
  const int uavs = 3, steps = 150;
  const RunResult r = FlyTrain1(&airframe, Dynamics::kRigidBody, uavs, steps);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_EQ(r.trajectory.size(), static_cast<std::size_t>(uavs * steps));
  const double dt_s = r.metrics.dt_s;
  double raw_jump = 0.0, shaped_jump = 0.0;  // largest horizontal change per axis between step ends [m/s]
  double shaped_error = 0.0, raw_error = 0.0;  // summed |v_WB - setpoint| at the step ends [m/s]
  int compared = 0;
  for (int i = 0; i < uavs; ++i) {
    // Launched at rest, the profile starts at zero velocity.
    core::Vec3 last_shaped = core::Vec3::Zero(), last_raw = core::Vec3::Zero();
    for (int k = 0; k < steps; ++k) {
      const TrajectorySample& t = r.trajectory[static_cast<std::size_t>(k * uavs + i)];
      ASSERT_EQ(t.uav, i);
      ASSERT_TRUE(t.v_shaped_W.allFinite()) << "step " << k << ", UAV " << i;
      if (r.metrics.per_uav[i].crashed_step >= 0 && k >= r.metrics.per_uav[i].crashed_step) break;
      const core::Vec3 d = t.v_shaped_W - last_shaped;
      EXPECT_LE(std::abs(d.x()), c.max_accel_hor_mps2 * dt_s + kRoundingMps) << "step " << k << ", UAV " << i;
      EXPECT_LE(std::abs(d.y()), c.max_accel_hor_mps2 * dt_s + kRoundingMps) << "step " << k << ", UAV " << i;
      EXPECT_LE(d.z(), c.max_accel_up_mps2 * dt_s + kRoundingMps) << "step " << k << ", UAV " << i;
      EXPECT_GE(d.z(), -c.max_accel_down_mps2 * dt_s - kRoundingMps) << "step " << k << ", UAV " << i;
      shaped_jump = std::max({shaped_jump, std::abs(d.x()), std::abs(d.y())});
      raw_jump = std::max({raw_jump, std::abs(t.v_sp_W.x() - last_raw.x()), std::abs(t.v_sp_W.y() - last_raw.y())});
      shaped_error += (t.v_WB - t.v_shaped_W).norm();
      raw_error += (t.v_WB - t.v_sp_W).norm();
      ++compared;
      last_shaped = t.v_shaped_W;
      last_raw = t.v_sp_W;
    }
  }
  ASSERT_GT(compared, uavs * steps / 2);
  // The same run's raw setpoint jumps by more than the S-curve may move in one step: the
  // shaping is what kept the recorded column within it.
  EXPECT_GT(raw_jump, c.max_accel_hor_mps2 * dt_s + 0.5) << "the raw setpoint never jumped: no test";
  EXPECT_GT(shaped_jump, 0.0);
  // And the vehicle follows the S-curve more closely than the setpoint it is shaped from.
  EXPECT_LT(shaped_error, raw_error);
}

TEST(ShapedSetpointTest, WithoutShapingAndInKinematicRunsItIsTheRawSetpoint) {
  Airframe airframe = config::ReadAirframe("paper-quad");
  airframe.controller.setpoint_shaping = control::SetpointShaping::kNone;
  const RunResult rigid = FlyTrain1(&airframe, Dynamics::kRigidBody, 3, 40);
  const RunResult kinematic = FlyTrain1(nullptr, Dynamics::kKinematic, 4, 200);
  for (const RunResult* r : {&rigid, &kinematic}) {
    ASSERT_TRUE(r->failure.empty()) << r->failure;
    ASSERT_FALSE(r->trajectory.empty());
    bool moved = false;
    for (const TrajectorySample& t : r->trajectory) {
      ASSERT_EQ(t.v_shaped_W, t.v_sp_W) << "step " << t.step << ", UAV " << t.uav;
      moved = moved || t.v_sp_W.norm() > 0.0;
    }
    EXPECT_TRUE(moved) << "every setpoint zero: no test";
  }
}

}  // namespace
}  // namespace firetrack::sim
