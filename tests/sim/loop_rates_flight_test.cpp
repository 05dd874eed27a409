// The shipped loop rates in Bullet (docs/design.md section 8): rates equal to the physics rate are
// the single-rate cascade bit for bit; at the shipped rates the velocity step still meets
// DESIGN's target, and a train-1 flight tracks, covers and spends like the single-rate one.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "control/fleet_controller.hpp"
#include "core/uav_state.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "config/config_reader.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

constexpr double kPhysicsHz = 400.0;  // the scenarios' physics rate [Hz]

// The airframe flown by the single-rate cascade: every loop every physics step.
Airframe SingleRate(Airframe a) {
  a.controller.velocity_loop_hz = 0.0;
  a.controller.attitude_loop_hz = 0.0;
  return a;
}

TEST(LoopRatesFlightTest, TheShippedAirframesRunTheOuterLoopsSlowerThanThePhysics) {
  for (const std::string name : {"paper-quad", "consistent-quad"}) {
    const Airframe a = config::ReadAirframe(name);
    const double h_s = 1.0 / kPhysicsHz;
    // The velocity loop slower than the attitude loop, both slower than the rate loop.
    EXPECT_EQ(control::CascadeController::StepsPerUpdate(a.controller.velocity_loop_hz, h_s), 4) << name;
    EXPECT_EQ(control::CascadeController::StepsPerUpdate(a.controller.attitude_loop_hz, h_s), 2) << name;
  }
}

TEST(LoopRatesFlightTest, RatesEqualToThePhysicsRateFlyTheSingleRateRunBitForBit) {
  const Scenario s = test::ShortScenario("train-1", 4, 100);
  ASSERT_EQ(s.rigid_body.physics_hz, kPhysicsHz);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const Airframe single = SingleRate(config::ReadAirframe("paper-quad"));
  Airframe at_physics = single;
  at_physics.controller.velocity_loop_hz = kPhysicsHz;
  at_physics.controller.attitude_loop_hz = kPhysicsHz;
  const RunResult a = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &single, EnergyModel::kPhysical});
  const RunResult b = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &at_physics, EnergyModel::kPhysical});
  for (std::size_t i = 0; i < a.metrics.per_uav.size(); ++i) {
    EXPECT_EQ(a.metrics.per_uav[i].final_state.p_WB, b.metrics.per_uav[i].final_state.p_WB) << i;
    EXPECT_EQ(a.metrics.per_uav[i].final_state.v_WB, b.metrics.per_uav[i].final_state.v_WB) << i;
    EXPECT_EQ(a.metrics.per_uav[i].final_state.q_WB.coeffs(), b.metrics.per_uav[i].final_state.q_WB.coeffs()) << i;
  }
  EXPECT_EQ(a.metrics.tracking_error_mps, b.metrics.tracking_error_mps);
  EXPECT_EQ(a.metrics.coverage_mean, b.metrics.coverage_mean);
  EXPECT_EQ(a.metrics.energy_remaining, b.metrics.energy_remaining);
  EXPECT_EQ(a.metrics.mean_power_w, b.metrics.mean_power_w);
  // The shipped rates do change the flight (else the above would prove nothing).
  const Airframe shipped = config::ReadAirframe("paper-quad");
  const RunResult c = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &shipped, EnergyModel::kPhysical});
  EXPECT_NE(a.metrics.per_uav[0].final_state.p_WB, c.metrics.per_uav[0].final_state.p_WB);
}

// The 0 -> 5 m/s step of one UAV in Bullet: settling time (+-2 %) and peak speed.
struct Step {
  double settle_s = 0.0;
  double peak_mps = 0.0;
};
Step FlyStep(const Airframe& airframe, const core::Vec3& dir) {
  constexpr double kSampleS = 0.01;
  control::FleetController controller(airframe.controller, airframe.physics, 1);
  dynamics::RigidBodyFleet fleet(dynamics::RigidBodyFleetParams{airframe.physics, kPhysicsHz, core::Vec3::Zero()},
                                 controller);
  std::vector<core::UavState> uavs(1);
  uavs[0].p_WB = core::Vec3(1000.0, 1000.0, 120.0);
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp{5.0 * dir};
  Step r;
  for (int k = 1; k <= 1000; ++k) {  // 10 s
    fleet.Advance(v_sp, kSampleS, uavs);
    const double v = uavs[0].v_WB.dot(dir);
    r.peak_mps = std::max(r.peak_mps, v);
    if ((uavs[0].v_WB - v_sp[0]).norm() > 0.02 * 5.0) r.settle_s = k * kSampleS;
  }
  return r;
}

TEST(LoopRatesFlightTest, AtTheShippedRatesAFiveMetrePerSecondStepSettlesWithinThreeSecondsAndTenPercent) {
  // docs/design.md section 8's target, on both shipped airframes (consistent-quad is 55 % heavier,
  // with the same gains), along x and along a diagonal.
  for (const std::string name : {"paper-quad", "consistent-quad"}) {
    const Airframe shipped = config::ReadAirframe(name);
    ASSERT_GT(shipped.controller.velocity_loop_hz, 0.0) << name;
    for (const core::Vec3& dir : {core::Vec3(1.0, 0.0, 0.0), core::Vec3(-0.6, 0.8, 0.0)}) {
      const Step multi = FlyStep(shipped, dir);
      EXPECT_LE(multi.settle_s, 3.0) << name << " along " << dir.transpose();
      EXPECT_LE(multi.peak_mps, 5.5) << name << " along " << dir.transpose();
      // Against the single-rate cascade: the held outer loops add about 1.5 physics steps
      // (3.75 ms) of lag to a loop whose time constant is 1 / K_p = 0.29 s, so the settling
      // time may move by a few of the 10 ms samples, not by tenths of a second.
      const Step single = FlyStep(SingleRate(shipped), dir);
      EXPECT_NEAR(multi.settle_s, single.settle_s, 0.1) << name;
      EXPECT_NEAR(multi.peak_mps, single.peak_mps, 0.05) << name;
    }
  }
}

TEST(LoopRatesFlightTest, OnTrain1TheShippedRatesTrackCoverAndSpendLikeTheSingleRateCascade) {
  // The whole fleet (15 UAVs) under physical energy, 300 s: long enough for ~25 boundary
  // reversals per UAV, short enough that the potential field's chaos has not yet turned
  // centimetre differences into different paths. Tolerances:
  // - tracking error 3 % relative: the extra lag (3.75 ms velocity hold + 1.25 ms attitude
  //   hold) over the velocity loop's 0.29 s time constant is at most 1.7 % of a first-order
  //   loop's error;
  // - coverage 0.005 absolute: the paths differ by centimetres against 100 m radii;
  // - mean power 1 % relative (and the energy left accordingly, 15 x 134 W x 300 s x 1 % /
  //   15 MJ = 4e-4): power is set by the weight and the flight; the held loops change only
  //   the rotor speeds' ripple, as the 400 / 1000 Hz physics-rate test allows 1 %.
  const Scenario s = test::ShortScenario("train-1", 15, 300);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const Airframe shipped = config::ReadAirframe("paper-quad");
  const Airframe single = SingleRate(shipped);
  const RunMetrics m = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &shipped, EnergyModel::kPhysical}).metrics;
  const RunMetrics r = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &single, EnergyModel::kPhysical}).metrics;
  EXPECT_EQ(m.crashed, 0);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_NEAR(m.tracking_error_mps, r.tracking_error_mps, 0.03 * r.tracking_error_mps);
  EXPECT_NEAR(m.coverage_final, r.coverage_final, 0.005);
  EXPECT_NEAR(m.coverage_mean, r.coverage_mean, 0.005);
  EXPECT_NEAR(m.coverage_points_final, r.coverage_points_final, 0.005);
  EXPECT_NEAR(m.mean_power_w, r.mean_power_w, 0.01 * r.mean_power_w);
  EXPECT_NEAR(m.energy_remaining, r.energy_remaining, 4e-4);
  EXPECT_NEAR(m.max_tilt_rad, r.max_tilt_rad, 0.01 * r.max_tilt_rad);
}

}  // namespace
}  // namespace firetrack::sim
