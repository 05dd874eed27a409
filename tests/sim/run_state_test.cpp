// The run split into model, state and step (sim/simulation.hpp), its energy ledger and its
// metrics accumulator, each against values worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/energy_ledger.hpp"
#include "sim/metrics_accumulator.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {
namespace {

core::UavState At(double x, double y, double z) {
  core::UavState u;
  u.p_WB = core::Vec3(x, y, z);
  return u;
}

TEST(EnergyLedgerTest, TableIChargesEachStepByItsKindAndLandsAUavThatRunsOut) {
  energy::IdealisedEnergyParams p;
  p.initial_energy_j = 300.0;  // enough for two hover steps (2 x 138.24) but not three
  EnergyLedger ledger(p, 3, nullptr, 4);
  std::vector<core::UavState> uavs{At(0, 0, 100), At(50, 0, 100), At(90, 0, 100)};
  const std::vector<char> live{1, 1, 1};
  // UAV 0 hovers, 1 flies level, 2 climbs.
  const std::vector<core::Vec3> dp{core::Vec3::Zero(), core::Vec3(5, 0, 0), core::Vec3(0, 0, 2)};
  ledger.PayStep(1.0, live, dp, uavs);
  EXPECT_DOUBLE_EQ(uavs[0].energy_j, 300.0 - 138.24);
  EXPECT_DOUBLE_EQ(uavs[1].energy_j, 300.0 - 109.44);
  EXPECT_DOUBLE_EQ(uavs[2].energy_j, 300.0 - 164.16);
  EXPECT_DOUBLE_EQ(ledger.step_power_w(2), 164.16);  // 164.16 J over 1 s
  EXPECT_DOUBLE_EQ(ledger.series().power_w[0], 138.24 + 109.44 + 164.16);
  // A second step over 2 s: the climber (135.84 J left) cannot pay 164.16 J and lands.
  ledger.PayStep(2.0, live, dp, uavs);
  EXPECT_TRUE(uavs[2].crashed);
  EXPECT_EQ(uavs[2].crash_cause, core::CrashCause::kEnergy);
  EXPECT_EQ(uavs[2].p_WB.z(), 0.0);
  EXPECT_EQ(uavs[2].energy_j, 0.0);
  EXPECT_FALSE(uavs[0].crashed);
  EXPECT_DOUBLE_EQ(ledger.step_power_w(1), 109.44 / 2.0);
  EXPECT_DOUBLE_EQ(ledger.soc(0), (300.0 - 2 * 138.24) / 300.0);
  EXPECT_TRUE(std::isnan(ledger.voltage_v(0)));
  // A UAV no longer live is not charged and draws nothing.
  ledger.PayStep(1.0, std::vector<char>{1, 1, 0}, dp, uavs);
  EXPECT_EQ(ledger.step_power_w(2), 0.0);
  RunMetrics m;
  m.per_uav.resize(3);
  ledger.Finish(uavs, m);
  EXPECT_DOUBLE_EQ(m.per_uav[2].mean_power_w, (164.16 + 164.16 / 2.0) / 2.0);  // paid for two steps
  EXPECT_DOUBLE_EQ(m.energy_remaining, (uavs[0].energy_j + uavs[1].energy_j) / 900.0);
  EXPECT_DOUBLE_EQ(m.energy_remaining_idealised, m.energy_remaining);
  EXPECT_TRUE(std::isnan(m.energy_remaining_physical));
}

TEST(EnergyLedgerTest, ACrashedUavsUnspentEnergyCountsAsSpentInTheUncrashedRe) {
  // A rigid body that hits the ground keeps its battery's energy and draws nothing more:
  // energy_remaining counts that energy, energy_remaining_uncrashed (evolve's energy objective
  // under rigid-body dynamics) does not. After one step of 300 J packs: hover 161.76 J left,
  // level flight 190.56 J (then the crash), climb 135.84 J.
  energy::IdealisedEnergyParams p;
  p.initial_energy_j = 300.0;
  EnergyLedger ledger(p, 3, nullptr, 1);
  std::vector<core::UavState> uavs{At(0, 0, 100), At(50, 0, 100), At(90, 0, 100)};
  const std::vector<core::Vec3> dp{core::Vec3::Zero(), core::Vec3(5, 0, 0), core::Vec3(0, 0, 2)};
  ledger.PayStep(1.0, std::vector<char>{1, 1, 1}, dp, uavs);
  uavs[1].crashed = true;
  uavs[1].crash_cause = core::CrashCause::kGround;
  RunMetrics m;
  m.per_uav.resize(3);
  ledger.Finish(uavs, m);
  EXPECT_DOUBLE_EQ(m.energy_remaining, (161.76 + 190.56 + 135.84) / 900.0);
  EXPECT_DOUBLE_EQ(m.energy_remaining_uncrashed, (161.76 + 135.84) / 900.0);
  // Without a crash the two are the same number.
  uavs[1].crashed = false;
  RunMetrics again;
  again.per_uav.resize(3);
  ledger.Finish(uavs, again);
  EXPECT_EQ(again.energy_remaining_uncrashed, again.energy_remaining);
}

TEST(MetricsAccumulatorTest, PathTrackingSeparationAndCoverageAddUpAsWorkedOutByHand) {
  MetricsAccumulator acc(2);
  std::vector<core::UavState> uavs{At(0, 0, 100), At(30, 40, 100)};  // 50 m apart
  uavs[0].v_WB = core::Vec3(3, 4, 0);
  const std::vector<core::Vec3> v_sp{core::Vec3::Zero(), core::Vec3::Zero()};
  const std::vector<core::Vec3> dp{core::Vec3(3, 4, 0), core::Vec3(0, 0, 0)};
  const std::vector<char> live{1, 1};
  acc.AddMotion(live, dp, uavs, v_sp);
  // Two boundary points: one under UAV 0 (value 1), one 200 m from both (value 3).
  const std::vector<core::BoundaryPoint> b{{0.0f, 0.0f, 1.0}, {0.0f, 300.0f, 3.0}};
  acc.AddStepEnd(0, live, uavs, b, 1);
  // Step 1: UAV 1 crashes; only UAV 0 covers, and separation is not measured.
  uavs[1].crashed = true;
  uavs[1].crash_cause = core::CrashCause::kGround;
  acc.AddMotion(live, dp, uavs, v_sp);
  acc.AddStepEnd(1, live, uavs, b, 0);
  const RunMetrics m = acc.Finish(2, uavs);
  EXPECT_DOUBLE_EQ(m.per_uav[0].distance_m, 10.0);
  EXPECT_DOUBLE_EQ(m.per_uav[0].tracking_error_mps, 5.0);      // |(3, 4)| every live step
  EXPECT_DOUBLE_EQ(m.tracking_error_mps, (5.0 + 0.0 + 5.0) / 3.0);  // UAV 1 crashed in step 1
  EXPECT_TRUE(m.per_uav[1].crashed);
  EXPECT_EQ(m.per_uav[1].crashed_step, 1);
  EXPECT_EQ(m.per_uav[1].crash_cause, core::CrashCause::kGround);
  EXPECT_EQ(m.crashed, 1);
  EXPECT_EQ(m.collisions, 1);
  EXPECT_DOUBLE_EQ(m.min_separation_m, 50.0);
  EXPECT_DOUBLE_EQ(m.coverage_final, 1.0 / 4.0);
  EXPECT_DOUBLE_EQ(m.coverage_points_final, 0.5);
  EXPECT_DOUBLE_EQ(m.coverage_mean, 0.25);
}

Scenario WideScenario(int uavs) {
  Scenario s;
  s.aoi = {100000.0, 100000.0};
  s.fire.ignition_center_m = core::Vec2(50000.0, 50000.0);
  s.fleet.uav_count = uavs;
  return s;
}

TEST(DeployFleetTest, ReplicatesJitterTheLaunchByOneMetreNormalDraws) {
  const Scenario s = WideScenario(200);
  const std::vector<core::UavState> nominal = DeployFleet(s);
  EXPECT_EQ(DeployFleet(s, 0)[17].p_WB, nominal[17].p_WB);
  for (int r : {1, 2}) {
    const std::vector<core::UavState> jittered = DeployFleet(s, r);
    EXPECT_EQ(DeployFleet(s, r)[5].p_WB, jittered[5].p_WB);  // seeded
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t i = 0; i < nominal.size(); ++i) {
      const core::Vec3 d = jittered[i].p_WB - nominal[i].p_WB;
      EXPECT_EQ(d.z(), 0.0);
      for (double c : {d.x(), d.y()}) {
        sum += c;
        sum2 += c * c;
      }
    }
    // 400 draws of N(0, 1 m): the mean within 4 standard errors (0.2 m) of 0, the standard
    // deviation within 15 % of 1 m (its standard error is 1 / sqrt(800) = 3.5 %).
    const double n = 400.0, mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_LT(std::abs(mean), 0.2) << r;
    EXPECT_NEAR(sd, kLaunchJitterM, 0.15) << r;
  }
  EXPECT_NE(DeployFleet(s, 1)[0].p_WB, DeployFleet(s, 2)[0].p_WB);
}

TEST(RunStateTest, AReplicateFliesAnotherPathFromTheSameFire) {
  Scenario s;
  s.steps = 200;
  s.fleet.uav_count = 5;
  core::Gains g;
  g.c[4] = 0.2;  // attraction to the boundary
  g.e[4] = 1.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult a = Fly(s, g, history, FlightModel{}, RunOptions{.record_trajectory = true});
  const RunResult b = Fly(s, g, history, FlightModel{}, RunOptions{.record_trajectory = true, .replicate = 1});
  // After the first step the outer UAVs are elsewhere (UAV 0, launched over the ignition,
  // may be pulled onto the same boundary cell either way).
  int moved = 0;
  for (std::size_t i = 1; i < 5; ++i) moved += a.trajectory[i].p_WB != b.trajectory[i].p_WB ? 1 : 0;
  EXPECT_EQ(moved, 4);
  // Stepping a state by hand is the same run as Fly.
  const RunModel model(s, g, history, FlightModel{}, RunOptions{.replicate = 1});
  RunState state(model);
  while (state.step < s.steps) Step(model, state);
  const RunMetrics c = Finish(model, state).metrics;
  EXPECT_EQ(c.coverage_mean, b.metrics.coverage_mean);
  EXPECT_EQ(c.per_uav[3].final_state.p_WB, b.metrics.per_uav[3].final_state.p_WB);
}

}  // namespace
}  // namespace firetrack::sim
