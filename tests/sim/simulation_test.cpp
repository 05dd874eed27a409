#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "energy/idealised_energy.hpp"

namespace firetrack::sim {
namespace {

Scenario SmallScenario(int uavs, int steps) {
  Scenario s;
  s.name = "unit";
  s.steps = steps;
  s.fleet.uav_count = uavs;
  s.fire.seed = 3;
  return s;
}

TEST(SimulationTest, WithNoFireEveryUavHoldsStillAndPaysHoverEnergy) {
  Scenario s = SmallScenario(3, 50);
  s.fire.sources = {{-500.0, -500.0, 5.0}};  // outside the AOI: no fire is ever seen
  core::Gains g;
  g.c[8] = 1e4;  // an altitude pull that would move the UAVs if there were a fire
  g.e[8] = 1.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, g, history, FlightModel{});
  const std::vector<core::UavState> start = DeployFleet(s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.metrics.per_uav[i].final_state.p_WB, start[i].p_WB);
    EXPECT_NEAR(r.metrics.per_uav[i].energy_remaining_j, 1e6 - 50 * 138.24, 1e-6);
  }
  EXPECT_DOUBLE_EQ(r.metrics.coverage_final, 1.0);  // nothing to cover
}

TEST(SimulationTest, AnAltitudePullClimbsAtTheClimbLimitToTheCeilingAndStops) {
  Scenario s = SmallScenario(1, 60);
  core::Gains g;
  g.c[8] = 1e4;
  g.e[8] = 1.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, g, history, FlightModel{}, RunOptions{.record_trajectory = true});
  ASSERT_EQ(r.trajectory.size(), 60u);
  for (int k = 0; k < 60; ++k) {
    EXPECT_NEAR(r.trajectory[k].p_WB.z(), std::min(100.0 + 2.0 * (k + 1), 150.0), 1e-9) << k;
  }
  // 25 climbing steps, then 35 hovering ones: the energy is exactly Table I's.
  EXPECT_NEAR(r.metrics.per_uav[0].energy_remaining_j, 1e6 - 25 * 164.16 - 35 * 138.24, 1e-6);
}

TEST(SimulationTest, EnergyBalanceMatchesTheStepClassificationOfTheTrajectory) {
  Scenario s = SmallScenario(15, 300);
  core::Gains g;
  g.c[4] = 0.2;  // attraction to the boundary
  g.e[4] = 1.0;
  g.c[1] = 2e4;  // neighbour repulsion
  g.e[1] = -1.0;
  g.c[8] = 1e4;
  g.e[8] = 1.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, g, history, FlightModel{}, RunOptions{.record_trajectory = true});
  const std::vector<core::UavState> start = DeployFleet(s);
  std::vector<double> spent(15, 0.0);
  std::vector<core::Vec3> prev(15);
  for (int i = 0; i < 15; ++i) prev[i] = start[i].p_WB;
  for (const TrajectorySample& t : r.trajectory) {
    spent[t.uav] += energy::StepEnergy_j(s.energy, t.p_WB - prev[t.uav]);
    prev[t.uav] = t.p_WB;
  }
  double remaining = 0.0;
  for (int i = 0; i < 15; ++i) {
    EXPECT_NEAR(r.metrics.per_uav[i].energy_remaining_j, 1e6 - spent[i], 1e-6);
    remaining += r.metrics.per_uav[i].energy_remaining_j;
  }
  EXPECT_NEAR(r.metrics.energy_remaining, remaining / 15e6, 1e-12);
  EXPECT_GT(r.metrics.distance_flown_m, 0.0);
}

TEST(SimulationTest, SameInputsGiveBitIdenticalResults) {
  Scenario s = SmallScenario(15, 200);
  core::Gains g;
  g.c[4] = 0.3;
  g.e[4] = 1.0;
  g.c[1] = 1e4;
  g.e[1] = -1.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult a = Fly(s, g, history, FlightModel{});
  const RunResult b = Fly(s, g, history, FlightModel{});
  EXPECT_EQ(a.metrics.coverage_mean, b.metrics.coverage_mean);
  EXPECT_EQ(a.metrics.energy_remaining, b.metrics.energy_remaining);
  for (int i = 0; i < 15; ++i) EXPECT_EQ(a.metrics.per_uav[i].final_state.p_WB, b.metrics.per_uav[i].final_state.p_WB);
}

// Neighbours repelling each other at the speed limit in a 400 m box press the UAVs against
// its edges and corners, where the AOI clamp holds them: a kinematic UAV never leaves it.
TEST(SimulationTest, KinematicUavsPressedAgainstTheAoiEdgesNeverCountTimeOutside) {
  for (double dt : {1.0, 0.3}) {
    Scenario s = SmallScenario(6, 300);
    s.dt_s = dt;
    s.aoi = core::Aoi{400.0, 400.0};
    s.fire.ignition_center_m = core::Vec2(200.0, 200.0);
    s.fire.sources = {{200.0, 200.0, 6.0}};
    core::Gains g;
    g.c[1] = 100.0;  // PF_nd = -100 u_kj: a constant repulsion, saturated to 5 m/s
    const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
    const RunResult r = Fly(s, g, history, FlightModel{}, RunOptions{.record_trajectory = true});
    int on_edge = 0;
    for (const TrajectorySample& t : r.trajectory) {
      const double x = t.p_WB.x(), y = t.p_WB.y();
      const double to_edge = std::min({x, 400.0 - x, y, 400.0 - y});
      EXPECT_GE(to_edge, -1e-9) << "dt " << dt << " step " << t.step << " uav " << t.uav;
      on_edge += std::abs(to_edge) <= 1e-9 ? 1 : 0;
    }
    EXPECT_GT(on_edge, 6 * 200) << "dt " << dt;  // most of the run is spent on an edge (1443 and 1483 of 1800)
    for (const UavSummary& u : r.metrics.per_uav) EXPECT_EQ(u.time_outside_aoi_s, 0.0);
    EXPECT_EQ(r.metrics.time_outside_aoi_s, 0.0);
  }
}

TEST(SimulationTest, ANonFiniteFieldIsARunFailure) {
  Scenario s = SmallScenario(2, 10);
  core::Gains g;
  // No real fire overflows a double; a fim value of 1e300 with c7 fI^2 does.
  s.fire.sources = {{1000.0, 1000.0, 1e300}};
  g.c[6] = 5e5;
  g.e[6] = 2.0;
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  EXPECT_THROW(Fly(s, g, history, FlightModel{}), core::RunError);
}

}  // namespace
}  // namespace firetrack::sim
