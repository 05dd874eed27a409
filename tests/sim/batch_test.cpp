// The batch seam's sim side (sim/job, sim/run_codec, sim/batch): jobs and results cross as
// numbers bit for bit, a batch gives the bits of its runs flown one by one on any thread
// count, and a failed job is reported with its index.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "sim/batch.hpp"
#include "sim/run_codec.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

core::Gains SomeGains() {
  core::Gains g;
  for (int i = 0; i < core::kGainPairs; ++i) {
    g.c[i] = 1000.0 * i - 3141.5;
    g.e[i] = 0.1 * i - 0.7;
  }
  return g;
}

TEST(JobCodecTest, AJobCrossesAsNumbersAndBack) {
  Job job;
  job.scenario = 4;
  job.gains = SomeGains();
  job.overrides = {{"scenario.fleet.uav_count", 8.0}, {"airframe.body.mass_kg", 1.234567890123}};
  job.dynamics = Dynamics::kRigidBody;
  job.energy = EnergyModel::kPhysical;
  job.airframe = 2;
  job.steps = 300;
  job.replicate = 3;
  job.record = {.trajectory = false, .tracks = true, .summary_only = false};
  const Job back = DecodeJob(EncodeJob(job));
  EXPECT_EQ(back.scenario, 4u);
  EXPECT_EQ(back.gains.ToGenes(), job.gains.ToGenes());
  ASSERT_EQ(back.overrides.size(), 2u);
  EXPECT_EQ(back.overrides[1].path, "airframe.body.mass_kg");
  EXPECT_EQ(back.overrides[1].value, 1.234567890123);
  EXPECT_EQ(back.dynamics, Dynamics::kRigidBody);
  EXPECT_EQ(back.energy, EnergyModel::kPhysical);
  EXPECT_EQ(back.airframe, 2);
  EXPECT_EQ(back.steps, 300);
  EXPECT_EQ(back.replicate, 3);
  EXPECT_TRUE(back.record.tracks);
  EXPECT_FALSE(back.record.trajectory);
}

TEST(JobCodecTest, NumbersThatAreNoJobAreRefused) {
  exec::Payload p = EncodeJob(Job{});
  EXPECT_THROW(DecodeJob(std::span<const double>(p.data(), p.size() - 1)), std::invalid_argument);  // cut short
  p.push_back(0.0);
  EXPECT_THROW(DecodeJob(p), std::invalid_argument);  // one too many
  p.pop_back();
  p[2] = 7.0;  // no such dynamics
  EXPECT_THROW(DecodeJob(p), std::invalid_argument);
  p[2] = 0.5;  // not an integer
  EXPECT_THROW(DecodeJob(p), std::invalid_argument);
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context_.AddScenario(test::ShortScenario("train-1", 5, 200));
    context_.AddScenario(test::ShortScenario("test-2", 7, 150));
    gains_ = config::ReadGains("hand-tuned");
  }
  RunContext context_;
  core::Gains gains_;
};

TEST_F(BatchTest, AResultCrossesAsNumbersBitForBit) {
  Job job;
  job.gains = gains_;
  job.record = {.trajectory = true, .tracks = true};
  const RunResult r = RunJob(context_, job);
  const RunResult back = DecodeRunResult(EncodeRunResult(r, false), job, context_);
  // The encoding of the decoded result is the encoding of the result: every number survived.
  const std::vector<double> a = EncodeRunResult(r, false), b = EncodeRunResult(back, false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i]))) << i;
  }
  EXPECT_EQ(back.metrics.scenario, "train-1");
  EXPECT_TRUE(std::isnan(back.metrics.energy_remaining_physical));  // NaN under idealised energy
  EXPECT_EQ(back.trajectory.size(), 5u * 200u);
  EXPECT_EQ(back.tracks[4].size(), 201u);
  EXPECT_EQ(back.metrics.per_uav[3].final_state.p_WB, r.metrics.per_uav[3].final_state.p_WB);
  EXPECT_EQ(back.fleet_energy.power_w, r.fleet_energy.power_w);
  // A summary carries the scalars only.
  const RunResult summary = DecodeRunResult(EncodeRunResult(r, true), job, context_);
  EXPECT_EQ(summary.metrics.coverage_mean, r.metrics.coverage_mean);
  EXPECT_EQ(summary.metrics.energy_remaining_uncrashed, r.metrics.energy_remaining_uncrashed);  // evolve's fitness reads it
  EXPECT_TRUE(summary.metrics.per_uav.empty());
}

TEST(RunCodecTest, EveryFieldOfARigidBodyTrajectoryCrossesTheWindAndShapedSetpointIncluded) {
  // Field by field, against the run itself: a field the codec leaves out (the wind did, until
  // a batch's trajectory was compared with simulate's) comes back as its default.
  RunContext context;
  const Scenario s = test::ShortScenario("train-2", 2, 12);
  ASSERT_GT(s.fire.wind_speed_mps * s.rigid_body.wind_on_uav_scale, 0.0);  // the UAVs feel a wind
  const int airframe = static_cast<int>(context.AddAirframe(config::ReadAirframe(s.rigid_body.airframe)));
  Job job;
  job.scenario = context.AddScenario(s);
  job.gains = config::ReadGains("hand-tuned");
  job.dynamics = Dynamics::kRigidBody;
  job.energy = EnergyModel::kPhysical;
  job.airframe = airframe;
  job.record = {.trajectory = true, .tracks = false};
  const RunResult r = RunJob(context, job);
  const RunResult back = DecodeRunResult(EncodeRunResult(r, false), job, context);
  ASSERT_EQ(back.trajectory.size(), r.trajectory.size());
  bool shaped = false;  // the shaped setpoint is a field of its own: somewhere not the raw one
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const TrajectorySample &a = r.trajectory[i], &b = back.trajectory[i];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.uav, b.uav);
    EXPECT_EQ(a.p_WB, b.p_WB);
    EXPECT_EQ(a.v_WB, b.v_WB);
    EXPECT_EQ(a.v_sp_W, b.v_sp_W);
    EXPECT_EQ(a.energy_j, b.energy_j);
    EXPECT_EQ(a.power_w, b.power_w);
    EXPECT_EQ(a.soc, b.soc);
    EXPECT_EQ(a.voltage_v, b.voltage_v);
    EXPECT_EQ(a.tilt_rad, b.tilt_rad);
    EXPECT_EQ(a.energy_idealised_j, b.energy_idealised_j);
    EXPECT_EQ(a.wind_W, b.wind_W);
    EXPECT_NE(a.wind_W.norm(), 0.0);
    EXPECT_EQ(a.v_shaped_W, b.v_shaped_W);
    shaped = shaped || a.v_shaped_W != a.v_sp_W;
  }
  EXPECT_TRUE(shaped) << "v_shaped_W equal to v_sp_W in every row: the codec's copy is not tested";
}

TEST_F(BatchTest, ABatchGivesTheBitsOfItsRunsFlownOneByOneOnAnyThreadCount) {
  Batch batch;
  for (std::size_t s : {0u, 1u, 0u, 1u}) {
    Job job;
    job.scenario = s;
    job.gains = gains_;
    job.replicate = static_cast<int>(batch.size());
    batch.push_back(job);
  }
  batch[2].overrides = {{"scenario.fleet.uav_count", 3.0}};
  exec::ThreadExecutor one(1), two(2);
  const std::vector<RunResult> a = RunBatch(context_, batch, one);
  const std::vector<RunResult> b = RunBatch(context_, batch, two);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const RunResult alone = RunJob(context_, batch[i]);
    EXPECT_EQ(a[i].metrics.coverage_mean, alone.metrics.coverage_mean) << i;
    EXPECT_EQ(b[i].metrics.coverage_mean, alone.metrics.coverage_mean) << i;
    EXPECT_EQ(b[i].metrics.energy_remaining, alone.metrics.energy_remaining) << i;
    EXPECT_EQ(b[i].fleet_energy.energy_j, alone.fleet_energy.energy_j) << i;
  }
  EXPECT_EQ(a[2].metrics.uav_count, 3);
  EXPECT_EQ(a[1].metrics.scenario, "test-2");
}

TEST_F(BatchTest, ARunFailureComesBackWithItsIndexAndABadJobStopsTheBatch) {
  // No real fire overflows a double; a source of 1e300 kW/m pulled on with c7 fI^2 does, so
  // the run of that scenario stops with a RunError at its first step with a boundary.
  Scenario overflowing = test::ShortScenario("train-1", 3, 20);
  overflowing.fire.sources = {{1000.0, 1000.0, 1e300}};
  const std::size_t bad = context_.AddScenario(overflowing);
  Batch batch(3);
  for (Job& job : batch) job.gains = gains_;
  batch[1].scenario = bad;
  batch[1].gains.c[6] = 5e5;
  batch[1].gains.e[6] = 2.0;
  exec::ThreadExecutor two(2);
  const std::vector<RunResult> r = RunBatch(context_, batch, two);
  EXPECT_TRUE(r[0].failure.empty());
  EXPECT_TRUE(r[2].failure.empty());
  EXPECT_NE(r[1].failure.find("the potential field is not finite"), std::string::npos) << r[1].failure;
  EXPECT_EQ(r[1].metrics.scenario, "train-1");
  EXPECT_EQ(r[1].metrics.uav_count, 3);
  // Rigid body without an airframe is no run at all: the batch stops, naming the job.
  batch[2].dynamics = Dynamics::kRigidBody;
  try {
    RunBatch(context_, batch, two);
    FAIL() << "no JobError";
  } catch (const exec::JobError& e) {
    EXPECT_EQ(e.index(), 2u);
    EXPECT_NE(std::string(e.what()).find("job 2: train-1, rigid-body"), std::string::npos) << e.what();
  }
}

TEST_F(BatchTest, OverridesSetKeysByTheirPathsAndAreCheckedLikeTheFiles) {
  // A heavier airframe by override flies the very run of a heavier airframe in the context.
  Airframe heavy = config::ReadAirframe("paper-quad");
  heavy.physics.mass_kg = 2.25;
  const int standard = static_cast<int>(context_.AddAirframe(config::ReadAirframe("paper-quad")));
  const int heavier = static_cast<int>(context_.AddAirframe(heavy));
  Job job;
  job.gains = gains_;
  job.steps = 5;
  job.dynamics = Dynamics::kRigidBody;
  job.energy = EnergyModel::kPhysical;
  job.airframe = standard;
  job.overrides = {{"airframe.body.mass_kg", 2.25}, {"scenario.fleet.uav_count", 2.0}};
  Job reference = job;
  reference.airframe = heavier;
  reference.overrides = {{"scenario.fleet.uav_count", 2.0}};
  exec::ThreadExecutor two(2);
  const std::vector<RunResult> r = RunBatch(context_, {job, reference}, two);
  EXPECT_EQ(r[0].metrics.uav_count, 2);
  EXPECT_EQ(r[0].metrics.mean_power_w, r[1].metrics.mean_power_w);
  EXPECT_EQ(r[0].fleet_energy.energy_j, r[1].fleet_energy.energy_j);
  // Out of its key's range, an airframe key on a kinematic run, an unknown key: no run at all.
  for (const Override& bad : {Override{"scenario.fleet.uav_count", 0.0}, Override{"airframe.body.mass_kg", 2.0},
                              Override{"scenario.fire.wind_knots", 3.0}}) {
    Job k;
    k.gains = gains_;
    k.overrides = {bad};
    EXPECT_THROW(RunBatch(context_, {k}, two), exec::JobError) << bad.path;
  }
  // Each value in range, together breaking a check between keys (start altitude above the band).
  Job band;
  band.gains = gains_;
  band.overrides = {{"scenario.fleet.start_altitude_m", 140.0}, {"scenario.control.max_altitude_m", 120.0}};
  EXPECT_THROW(RunBatch(context_, {band}, two), exec::JobError);
}

TEST_F(BatchTest, MeanObjectivesAverageTheRunsOverTheScenarios) {
  exec::ThreadExecutor two(2);
  core::Gains other = gains_;
  other.c[4] *= 0.5;
  const std::vector<MeanObjectives> m = EvaluateMeans(context_, {gains_, other}, two);
  ASSERT_EQ(m.size(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const core::Gains& gains = g == 0 ? gains_ : other;
    double fc = 0.0, re = 0.0;
    for (std::size_t s = 0; s < 2; ++s) {
      const RunMetrics r = Fly(context_.scenario(s), gains, context_.history(s), FlightModel{}).metrics;
      fc += r.coverage_final;
      re += r.energy_remaining;
    }
    EXPECT_EQ(m[g].coverage, fc / 2.0) << g;
    EXPECT_EQ(m[g].energy_remaining, re / 2.0) << g;
    EXPECT_EQ(m[g].failed_runs, 0);
  }
  const std::vector<std::vector<double>> f = MeanObjectivesFitness(context_, two)({gains_.ToGenes()});
  EXPECT_EQ(f, (std::vector<std::vector<double>>{{-m[0].coverage, -m[0].energy_remaining}}));
}

}  // namespace
}  // namespace firetrack::sim
