// Physical energy in the co-simulation (docs/design.md section 9): the rotor power model watching
// the Bullet fleet, each step's mean power into a battery, and what an empty battery does.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control/fleet_controller.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "energy/battery_params.hpp"
#include "energy/rotor_power.hpp"
#include "config/config_reader.hpp"
#include "sim/flight_model.hpp"
#include "sim/physical_energy.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

std::vector<core::UavState> FinalStates(const RunResult& r) {
  std::vector<core::UavState> out;
  for (const UavSummary& u : r.metrics.per_uav) out.push_back(u.final_state);
  return out;
}

constexpr double kPhysicsHz = 400.0;

Scenario ShortTrain1(int uavs, int steps) { return test::ShortScenario("train-1", uavs, steps); }

TEST(PhysicalEnergyTest, AHoveringUavDrawsTheSteadyHoverPowerFromItsBattery) {
  const Airframe airframe = config::ReadAirframe("paper-quad");
  control::FleetController controller(airframe.controller, airframe.physics, 1);
  dynamics::RigidBodyFleet fleet({airframe.physics, kPhysicsHz, core::Vec3::Zero()}, controller);
  PhysicalEnergy energy(airframe, 1);
  fleet.set_observer(&energy);
  std::vector<core::UavState> uavs(1);
  uavs[0].p_WB = core::Vec3(0.0, 0.0, 100.0);
  const std::vector<core::Vec3> hold(1, core::Vec3::Zero());
  fleet.Launch(uavs);
  const double hover_w = energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, 0.0);
  double delivered_j = 0.0;
  for (int k = 0; k < 60; ++k) {
    fleet.Advance(hold, 1.0, uavs);
    const energy::BatteryStepResult r = energy.FinishStep(1.0).at(0);
    delivered_j += r.delivered_j;
    // Launched level at hover speed, the UAV hovers from the first step: the power of
    // every step is the steady hover power (within 0.01 %: motor lag transients only).
    EXPECT_NEAR(energy.step_power_w(0), hover_w, 1e-4 * hover_w) << "step " << k;
  }
  // The battery delivers what the rotors and avionics drew, 60 s of hover.
  EXPECT_NEAR(delivered_j, 60.0 * hover_w, 1e-4 * 60.0 * hover_w);
  const double drop_j = energy.initial_energy_j() - energy.stored_energy_j(0);
  // Stored energy fell by the delivered energy plus the battery's losses (and the charge of
  // its RC pair, below 0.1 % here).
  EXPECT_NEAR(drop_j, delivered_j + energy.losses_j(0), 1e-3 * drop_j);
  EXPECT_GT(energy.losses_j(0), 0.0);
  EXPECT_LT(energy.terminal_voltage_v(0),
            energy::OpenCircuitVoltage_v(airframe.battery, energy.soc(0)));
}

TEST(PhysicalEnergyTest, WatchingTheFleetDoesNotChangeTheFlight) {
  const Scenario s = ShortTrain1(3, 120);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult ideal = Fly(s, gains, history, {Dynamics::kRigidBody, &airframe, EnergyModel::kIdealised});
  const RunResult phys = Fly(s, gains, history, {Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical});
  for (std::size_t i = 0; i < ideal.metrics.per_uav.size(); ++i) {
    EXPECT_EQ(ideal.metrics.per_uav[i].final_state.p_WB, phys.metrics.per_uav[i].final_state.p_WB);
    EXPECT_EQ(ideal.metrics.per_uav[i].final_state.v_WB, phys.metrics.per_uav[i].final_state.v_WB);
  }
  EXPECT_EQ(phys.metrics.energy_model, EnergyModel::kPhysical);
  EXPECT_EQ(ideal.metrics.energy_model, EnergyModel::kIdealised);
  // The idealised rule on the same path gives the same RE under either energy model.
  EXPECT_EQ(phys.metrics.energy_remaining_idealised, ideal.metrics.energy_remaining);
  EXPECT_TRUE(std::isnan(ideal.metrics.energy_remaining_physical));
  EXPECT_EQ(phys.metrics.energy_remaining_physical, phys.metrics.energy_remaining);
}

TEST(PhysicalEnergyTest, TheTrajectoryPowerAddsUpToTheEnergyTheBatteriesLost) {
  const Scenario s = ShortTrain1(3, 200);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, gains, history, {Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical},
                          RunOptions{.record_trajectory = true});
  ASSERT_EQ(r.trajectory.size(), 3u * 200u);
  std::vector<double> drawn(3, 0.0), last_soc(3, 1.0);
  for (const TrajectorySample& t : r.trajectory) {
    drawn[t.uav] += t.power_w * s.dt_s;
    EXPECT_LT(t.soc, last_soc[t.uav]);  // a flying UAV always draws
    last_soc[t.uav] = t.soc;
    EXPECT_GT(t.voltage_v, 6 * 3.0);   // above the 6S cut-off
    EXPECT_LT(t.voltage_v, 6 * 4.2);   // below a full pack's OCV
  }
  for (int i = 0; i < 3; ++i) {
    const UavSummary& u = r.metrics.per_uav[i];
    const double drop_j = u.energy_initial_j - u.energy_remaining_j;
    // Stored energy lost = drawn + heat in the battery (+ the RC pair's charge, < 0.5 %).
    EXPECT_NEAR(drop_j, drawn[i] + u.battery_losses_j, 5e-3 * drop_j) << "UAV " << i;
    EXPECT_NEAR(u.mean_power_w, drawn[i] / (s.steps * s.dt_s), 1e-9 * u.mean_power_w);
  }
  // Fleet series: the last step's energy is the sum of what the UAVs have left.
  double left = 0.0;
  for (const UavSummary& u : r.metrics.per_uav) left += u.energy_remaining_j;
  EXPECT_NEAR(r.fleet_energy.energy_j.back(), left, 1e-9 * left);
}

TEST(PhysicalEnergyTest, AUavWhoseBatteryEmptiesLandsAndCountsAsCrashed) {
  const Scenario s = ShortTrain1(2, 60);
  const core::Gains gains = config::ReadGains("hand-tuned");
  Airframe airframe = config::ReadAirframe("paper-quad");
  // A battery holding about 25 s of hover: it empties at its SoC floor well within the run.
  const double hover_w = energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, 0.0);
  const double full_j = energy::StoredEnergy_j(airframe.battery);
  airframe.battery.capacity_ah *= 25.0 * hover_w / full_j;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, gains, history, {Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical});
  EXPECT_EQ(r.metrics.crashed, 2);
  for (const UavSummary& u : r.metrics.per_uav) {
    EXPECT_TRUE(u.crashed);
    EXPECT_EQ(u.crash_cause, core::CrashCause::kEnergy);
    EXPECT_EQ(u.battery_empty_cause, energy::BatteryEmptyCause::kSocFloor);  // the OCV table's 0 % is above cut-off
    // The launch climb costs more than hovering, so the pack lasts a little under 25 s.
    EXPECT_GE(u.crashed_step, 15);
    EXPECT_LE(u.crashed_step, 25);
    EXPECT_EQ(u.final_state.p_WB.z(), 0.0);  // landed below where it was
    EXPECT_NEAR(u.energy_remaining_j, 0.0, 1e-6 * full_j);  // at the SoC floor (0): nothing left
  }
  EXPECT_EQ(r.metrics.energy_remaining, 0.0);
  EXPECT_EQ(r.metrics.coverage_final, MeasureCoverage(history.Boundary(s.steps - 1), FinalStates(r)).weighted());
}

TEST(PhysicalEnergyTest, SamplingRotorPowerAt100Or200HzChangesTheMeanPowerByLessThan3e4Or1e4) {
  // Holding each sample over N physics steps biases a step's energy by about
  // -(N - 1) / 2 steps times dP/dt: 0.5 steps at 200 Hz (N = 2 at 400 Hz physics), 1.5 at
  // the shipped 100 Hz (N = 4). The 200 Hz bound (1e-4 relative, launch climb and first
  // manoeuvres included) therefore scales to 3e-4 at 100 Hz; the flight itself is the same.
  Scenario s = ShortTrain1(3, 200);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const FlightModel model{Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical};
  ASSERT_EQ(s.rigid_body.power_sample_hz, 100.0);  // the default: every 4th physics step at 400 Hz
  ASSERT_EQ(s.rigid_body.physics_hz, 400.0);
  const RunMetrics at_100 = Fly(s, gains, history, model).metrics;
  s.rigid_body.power_sample_hz = 200.0;  // every 2nd physics step
  const RunMetrics at_200 = Fly(s, gains, history, model).metrics;
  s.rigid_body.power_sample_hz = s.rigid_body.physics_hz;  // every physics step
  const RunMetrics full = Fly(s, gains, history, model).metrics;
  EXPECT_NEAR(at_100.mean_power_w, full.mean_power_w, 3e-4 * full.mean_power_w);
  EXPECT_NEAR(at_200.mean_power_w, full.mean_power_w, 1e-4 * full.mean_power_w);
  EXPECT_NE(at_100.mean_power_w, full.mean_power_w);  // they are different estimates
  EXPECT_NE(at_100.mean_power_w, at_200.mean_power_w);
  EXPECT_EQ(at_100.distance_flown_m, full.distance_flown_m);
  EXPECT_EQ(at_200.distance_flown_m, full.distance_flown_m);
}

TEST(PhysicalEnergyTest, PhysicalEnergyNeedsRigidBodyDynamics) {
  const Scenario s = ShortTrain1(2, 10);
  const Airframe airframe = config::ReadAirframe("paper-quad");
  EXPECT_THROW(Fleet(s, FlightModel{Dynamics::kKinematic, &airframe, EnergyModel::kPhysical}),
               std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::sim
