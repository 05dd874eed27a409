// The environment (env/): stepped with the potential field's own commands it is sim::Fly's
// run bit for bit (a second path through the same step); its saturation is the field's; its
// observation, reward and episode ends are what docs/python.md says, checked against the
// run's own state and recordings; K environments on 1 or 2 threads give the same bits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "config/config_reader.hpp"
#include "env/environment.hpp"
#include "env/vector_environment.hpp"
#include "fire/fire_history.hpp"
#include "sim/run_context.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::env {
namespace {

using sim::test::ShortScenario;

// Flies `scenario` with `gains` both ways: sim::Fly, and an Environment fed the field's commands.
void ExpectOracle(const sim::Scenario& scenario, const core::Gains& gains, const sim::FlightModel& flight,
                  int replicate) {
  const fire::FireHistory history(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s);
  sim::RunOptions options{.record_trajectory = true, .replicate = replicate};
  const sim::RunResult fly = sim::Fly(scenario, gains, history, flight, options);

  Environment env(scenario, history, flight, {.neighbour_slots = 4, .reward = {}, .record_trajectory = true});
  env.Reset(replicate);
  const control::PotentialField field(scenario.control, gains);
  std::vector<double> command(static_cast<std::size_t>(scenario.fleet.uav_count) * 3);
  int steps = 0;
  while (!env.done()) {
    env.FieldCommands(field, command);
    env.Step(command);
    ++steps;
  }
  ASSERT_EQ(steps, scenario.steps);
  const sim::RunResult stepped = env.Result();
  ASSERT_EQ(stepped.trajectory.size(), fly.trajectory.size());
  for (std::size_t r = 0; r < fly.trajectory.size(); ++r) {
    const sim::TrajectorySample &a = fly.trajectory[r], &b = stepped.trajectory[r];
    ASSERT_EQ(a.p_WB, b.p_WB) << "row " << r;
    ASSERT_EQ(a.v_WB, b.v_WB) << "row " << r;
    ASSERT_EQ(a.v_sp_W, b.v_sp_W) << "row " << r;
    ASSERT_EQ(a.energy_j, b.energy_j) << "row " << r;
  }
  EXPECT_EQ(stepped.metrics.coverage_final, fly.metrics.coverage_final);
  EXPECT_EQ(stepped.metrics.coverage_mean, fly.metrics.coverage_mean);
  EXPECT_EQ(stepped.metrics.energy_remaining, fly.metrics.energy_remaining);
  EXPECT_EQ(stepped.metrics.distance_flown_m, fly.metrics.distance_flown_m);
  EXPECT_EQ(stepped.metrics.setpoint_reversal_fraction, fly.metrics.setpoint_reversal_fraction);
  EXPECT_EQ(stepped.metrics.crashed, fly.metrics.crashed);
}

TEST(EnvironmentTest, TheFieldsOwnCommandsFlySimsRunBitForBitKinematicPaperAndSmooth) {
  const core::Gains gains = config::ReadGains("hand-tuned");
  sim::Scenario paper = ShortScenario("train-1", 6, 300);
  ExpectOracle(paper, gains, {}, 0);
  ExpectOracle(paper, gains, {}, 3);  // a jittered launch
  sim::Scenario smooth = ShortScenario("test-2", 5, 200);
  smooth.control.field_mode = control::FieldMode::kSmooth;
  ExpectOracle(smooth, config::ReadGains("paper-balanced"), {}, 0);
}

TEST(EnvironmentTest, TheFieldsOwnCommandsFlySimsRunBitForBitRigidBodyPhysical) {
  sim::Scenario s = ShortScenario("train-2", 3, 40);
  const sim::Airframe airframe = config::ReadAirframe(s.rigid_body.airframe);
  const sim::FlightModel flight{sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kPhysical, nullptr};
  ExpectOracle(s, config::ReadGains("physical-balanced"), flight, 1);
}

TEST(EnvironmentTest, ACommandIsSaturatedAsTheFieldsSetpointsAreAndNanIsRefused) {
  const sim::Scenario s = ShortScenario("train-1", 2, 20);
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  Environment env(s, history, {});
  env.Reset(0);
  // 100 m/s along +x and 50 m/s up: the horizontal speed is cut to max_speed_mps along the
  // same direction, the climb to max_climb_rate_mps, the descent also to what keeps the UAV
  // above min_altitude_m over the step (both start inside the AOI, at start_altitude_m).
  const std::vector<double> command{100.0, 0.0, 50.0, -30.0, 40.0, -50.0};
  std::vector<double> sp(6);
  env.Saturate(command, sp);
  const double v = s.control.max_speed_mps, c = s.control.max_climb_rate_mps;
  EXPECT_NEAR(sp[0], v, 1e-12);
  EXPECT_NEAR(sp[1], 0.0, 1e-12);
  EXPECT_NEAR(sp[2], c, 1e-12);
  EXPECT_NEAR(sp[3], -0.6 * v, 1e-12);  // the 3-4-5 direction kept
  EXPECT_NEAR(sp[4], 0.8 * v, 1e-12);
  EXPECT_NEAR(sp[5], std::max(-c, (s.control.min_altitude_m - s.fleet.start_altitude_m) / s.dt_s), 1e-12);
  std::vector<double> bad = command;
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(env.Step(bad), std::invalid_argument);
  EXPECT_THROW(env.Step(std::vector<double>(5, 0.0)), std::invalid_argument);
  // A kinematic UAV flies its saturated setpoint for dt_s.
  std::vector<double> obs(static_cast<std::size_t>(2 * env.layout().row_size()));
  env.Observe(obs);
  const double x0 = obs[0];
  env.Step(command);
  env.Observe(obs);
  EXPECT_NEAR(obs[0] - x0, v * s.dt_s, 1e-9);
}

TEST(EnvironmentTest, RewardIsCoverageMinusTheWeightedEnergyAndCrashTerms) {
  const sim::Scenario s = ShortScenario("test-1", 4, 30);
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const double w = 2.5;
  Environment env(s, history, {}, {.neighbour_slots = 4, .reward = {.energy_weight = w, .crash_penalty = 0.0}, .record_trajectory = true});
  env.Reset(0);
  const control::PotentialField field(s.control, config::ReadGains("hand-tuned"));
  std::vector<double> command(12);
  std::vector<StepOutcome> outcomes;
  while (!env.done()) {
    env.FieldCommands(field, command);
    outcomes.push_back(env.Step(command));
  }
  EXPECT_TRUE(outcomes.back().truncated);
  EXPECT_FALSE(outcomes.back().terminated);
  const sim::RunResult r = env.Result();
  // The energy a step spent, from the trajectory's energy_j (the previous row, or full).
  const double e0 = s.energy.initial_energy_j;
  double mean_coverage = 0.0;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    double spent = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double before = k == 0 ? e0 : r.trajectory[(k - 1) * 4 + i].energy_j;
      spent += before - r.trajectory[k * 4 + i].energy_j;
    }
    EXPECT_NEAR(outcomes[k].energy_spent_j, spent, 1e-9 * e0);
    EXPECT_NEAR(outcomes[k].reward, outcomes[k].coverage - w * spent / (4 * e0), 1e-12);
    mean_coverage += outcomes[k].coverage / static_cast<double>(outcomes.size());
  }
  EXPECT_NEAR(mean_coverage, r.metrics.coverage_mean, 1e-12);  // metrics' own mean of FC(k)
  EXPECT_EQ(outcomes.back().coverage, r.metrics.coverage_final);
  EXPECT_THROW(env.Step(command), std::logic_error);
}

TEST(EnvironmentTest, TheObservationHoldsEachUavsStateItsTargetsAndItsNeighboursNearestFirst) {
  sim::Scenario s = ShortScenario("train-1", 8, 50);
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  Environment env(s, history, {}, {.neighbour_slots = 3, .reward = {}, .record_trajectory = false});
  env.Reset(0);
  const control::PotentialField field(s.control, config::ReadGains("hand-tuned"));
  std::vector<double> command(24);
  for (int k = 0; k < 20; ++k) {
    env.FieldCommands(field, command);
    env.Step(command);
  }
  const ObservationLayout& l = env.layout();
  EXPECT_EQ(l.row_size(), 11 + 3 * s.control.boundary_points + 3 * 3);
  std::vector<double> obs(static_cast<std::size_t>(8 * l.row_size()));
  env.Observe(obs);
  const core::BoundaryView b = history.Boundary(env.step());
  for (int i = 0; i < 8; ++i) {
    const double* row = obs.data() + i * l.row_size();
    EXPECT_EQ(row[ObservationLayout::kLive], 1.0);
    EXPECT_GT(row[ObservationLayout::kEnergy], 0.0);
    EXPECT_LT(row[ObservationLayout::kEnergy], 1.0);
    // Every target slot in use is a point of B(k), relative to the UAV.
    const int targets = static_cast<int>(row[ObservationLayout::kTargetCount]);
    EXPECT_GE(targets, 1);
    for (int t = 0; t < targets; ++t) {
      const double* slot = row + l.first_target() + 3 * t;
      bool found = false;
      for (const core::BoundaryPoint& p : b) {
        found |= std::abs(slot[0] + row[0] - p.x_m) < 1e-3 && std::abs(slot[1] + row[1] - p.y_m) < 1e-3 &&
                 slot[2] == p.fim_value;
      }
      EXPECT_TRUE(found) << "UAV " << i << " target " << t;
    }
    // Neighbours: other UAVs within range, nearest first, the slots beyond the count zero.
    const int neighbours = static_cast<int>(row[ObservationLayout::kNeighbourCount]);
    double last = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double* slot = row + l.first_neighbour() + 3 * k;
      const double d = std::sqrt(slot[0] * slot[0] + slot[1] * slot[1] + slot[2] * slot[2]);
      if (k >= neighbours) {
        EXPECT_EQ(d, 0.0);
        continue;
      }
      EXPECT_GE(d, last);
      EXPECT_LE(std::hypot(slot[0], slot[1]), s.control.neighbour_range_m + 1e-9);
      // It is some other UAV's position.
      bool found = false;
      for (int j = 0; j < 8; ++j) {
        const double* other = obs.data() + j * l.row_size();
        found |= j != i && std::abs(other[0] - row[0] - slot[0]) < 1e-9 && std::abs(other[1] - row[1] - slot[1]) < 1e-9;
      }
      EXPECT_TRUE(found);
      last = d;
    }
  }
}

TEST(VectorEnvironmentTest, OneOrTwoThreadsGiveTheSameBitsAndAnEndedEpisodeResetsOnTheNextStep) {
  const sim::Scenario s = ShortScenario("test-3", 4, 12);
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const control::PotentialField field(s.control, config::ReadGains("hand-tuned"));
  std::vector<std::vector<double>> traces;
  for (unsigned threads : {1u, 2u}) {
    VectorEnvironment envs(s, history, {}, 3, threads);
    const std::size_t obs_size = 3 * 4 * static_cast<std::size_t>(envs.layout().row_size());
    std::vector<double> obs(obs_size), commands(3 * 4 * 3), rewards(3), trace;
    std::vector<std::uint8_t> term(3), trunc(3);
    envs.Reset(5, obs);
    for (int k = 0; k < 13; ++k) {
      envs.FieldCommands(field, commands);
      envs.Step(commands, obs, rewards, term, trunc);
      trace.insert(trace.end(), obs.begin(), obs.end());
      trace.insert(trace.end(), rewards.begin(), rewards.end());
      if (k == 11) {
        EXPECT_TRUE(trunc[0] && trunc[1] && trunc[2]);
      }
      if (k == 12) {
        // The step after the end: each environment's next episode, at step 0, reward 0,
        // replicates 5 + k + 3.
        EXPECT_FALSE(trunc[0]);
        EXPECT_EQ(rewards[1], 0.0);
        EXPECT_EQ(envs.at(1).step(), 0);
        EXPECT_EQ(envs.at(1).model().options().replicate, 5 + 1 + 3);
      }
    }
    EXPECT_EQ(envs.next_unused_replicate(), 5 + 3 + 3);
    traces.push_back(trace);
  }
  EXPECT_EQ(traces[0], traces[1]);
}

}  // namespace
}  // namespace firetrack::env
