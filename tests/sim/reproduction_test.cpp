// The plan and summary of `firetrack reproduce` (sim/reproduction): the job table, one batch,
// and the numbers the report shows, checked against the runs themselves.

#include "sim/reproduction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "sim/batch.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

ReproductionOptions Settings(int uavs, int ablation, bool rigid) {
  ReproductionOptions s;
  s.uav_count = uavs;
  s.ablation_uav_count = ablation;
  s.train_count = 1;
  s.balanced = config::ReadGains("paper-balanced");
  s.hand_tuned = config::ReadGains("hand-tuned");
  s.rigid_body = rigid;
  return s;
}

TEST(ReproductionPlanTest, OneJobPerKeyRigidBodyFirst) {
  RunContext context;
  for (const char* name : {"train-1", "test-1", "test-2"}) context.AddScenario(test::ShortScenario(name, 4, 10));
  ReproductionOptions s = Settings(4, 2, true);
  s.airframes.assign(3, static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad"))));
  const ReproductionPlan plan = PlanReproduction(context, s);
  // Per scenario: two rigid-body runs, nearest and centroid for both fleets, hand-tuned.
  ASSERT_EQ(plan.batch.size(), 3u * (2 + 4 + 1));
  for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(plan.batch[j].dynamics, Dynamics::kRigidBody) << j;
  for (std::size_t a = 0; a < plan.keys.size(); ++a) {
    for (std::size_t b = a + 1; b < plan.keys.size(); ++b) EXPECT_FALSE(plan.keys[a] == plan.keys[b]);
  }
  const PlanKey centroid{1, 2, Dynamics::kKinematic, EnergyModel::kIdealised, control::BoundaryTarget::kCentroid,
                         PlanGains::kBalanced};
  const Job& job = plan.batch[plan.Index(centroid)];
  EXPECT_EQ(JobScenario(context, job).fleet.uav_count, 2);
  EXPECT_EQ(JobScenario(context, job).control.boundary_target, control::BoundaryTarget::kCentroid);
  EXPECT_THROW(plan.Index({0, 3, Dynamics::kKinematic, EnergyModel::kIdealised, control::BoundaryTarget::kNearest,
                           PlanGains::kBalanced}),
               std::out_of_range);
}

TEST(ReproductionPlanTest, AReducedFleetEqualToTheMainOneIsFlownOnce) {
  RunContext context;
  context.AddScenario(test::ShortScenario("train-1", 4, 10));
  context.AddScenario(test::ShortScenario("test-3", 4, 10));
  ReproductionOptions s = Settings(4, 4, false);
  const ReproductionPlan plan = PlanReproduction(context, s);
  EXPECT_EQ(plan.batch.size(), 2u * 3u);  // nearest, centroid, hand-tuned
  exec::ThreadExecutor two(2);
  const ReproductionSummary summary = SummariseReproduction(context, s, plan, RunBatch(context, plan.batch, two));
  EXPECT_EQ(summary.ablation.fc_nearest, summary.main.fc_nearest);
  EXPECT_EQ(summary.ablation.nearest.size(), 2u);
}

TEST(ReproductionSummaryTest, MeansAndTheFirstMinuteComeFromTheRuns) {
  // Steps of 2 s: the first minute is 30 steps, not 60.
  RunContext context;
  Scenario a = test::ShortScenario("train-2", 3, 45), b = test::ShortScenario("test-1", 3, 45);
  a.dt_s = b.dt_s = 2.0;
  context.AddScenario(a);
  context.AddScenario(b);
  ReproductionOptions s = Settings(3, 2, true);
  s.airframes.assign(2, static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad"))));
  const ReproductionPlan plan = PlanReproduction(context, s);
  exec::ThreadExecutor two(2);
  const std::vector<RunResult> results = RunBatch(context, plan.batch, two);
  const ReproductionSummary r = SummariseReproduction(context, s, plan, results);
  const auto run = [&](std::size_t scenario, int uavs, Dynamics d, control::BoundaryTarget t) -> const RunResult& {
    return results[plan.Index(
        {scenario, uavs, d, d == Dynamics::kRigidBody ? EnergyModel::kPhysical : EnergyModel::kIdealised, t,
         PlanGains::kBalanced})];
  };
  using control::BoundaryTarget;
  const double fc = (run(0, 3, Dynamics::kKinematic, BoundaryTarget::kNearest).metrics.coverage_final +
                     run(1, 3, Dynamics::kKinematic, BoundaryTarget::kNearest).metrics.coverage_final) / 2.0;
  EXPECT_EQ(r.main.fc_nearest, fc);
  const RunResult& rigid = run(1, 3, Dynamics::kRigidBody, BoundaryTarget::kNearest);
  ASSERT_TRUE(rigid.failure.empty()) << rigid.failure;
  double sum_w = 0.0;
  for (int k = 0; k < 30; ++k) sum_w += rigid.fleet_energy.power_w[k];
  EXPECT_DOUBLE_EQ(r.main.rigid[1].power_first_minute_w, sum_w / 30.0 / 3.0);
  // Run time 90 s: the mean speed is the path over UAVs x 90 s.
  EXPECT_DOUBLE_EQ(r.main.rigid[1].mean_speed_mps, rigid.metrics.distance_flown_m / (3 * 90.0));
  const double gap = std::max(std::abs(r.main.rigid[0].coverage_rigid - r.main.rigid[0].coverage_kinematic),
                              std::abs(r.main.rigid[1].coverage_rigid - r.main.rigid[1].coverage_kinematic));
  EXPECT_EQ(r.main.max_fc_gap, gap);
  EXPECT_EQ(r.findings.runs, 2);
  EXPECT_NEAR(r.steady_hover_w, r.calibration.hover_target_w, 0.5);  // the airframe is calibrated to it
}

TEST(ReproductionSummaryTest, ReplicatesGiveMeansAndSpreadsAndTheSmoothFieldFliesBesideThePapers) {
  // Three kinematic replicates of every run, one rigid-body replicate in both field modes:
  // each figure is the mean of its replicates' metrics with their sample standard deviation,
  // recomputed here from the runs; replicate 0 is the unjittered launch of the plan without
  // replicates, bit for bit; the smooth rigid-body row is the smooth run's.
  RunContext context;
  context.AddScenario(test::ShortScenario("train-1", 4, 60));
  context.AddScenario(test::ShortScenario("test-2", 4, 60));
  ReproductionOptions s = Settings(4, 2, true);
  s.airframes.assign(2, static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad"))));
  s.replicates = 3;
  s.smooth_rigid_body = true;
  const ReproductionPlan plan = PlanReproduction(context, s);
  // Per scenario: three rigid-body runs (two fleets, the main one twice), then per replicate
  // nearest and centroid for both fleets and hand-tuned.
  ASSERT_EQ(plan.batch.size(), 2u * 3u + 3u * 2u * 5u);
  exec::ThreadExecutor two(2);
  const std::vector<RunResult> results = RunBatch(context, plan.batch, two);
  const ReproductionSummary r = SummariseReproduction(context, s, plan, results);
  using control::BoundaryTarget;
  const auto kinematic = [&](std::size_t scenario, int replicate) -> const RunMetrics& {
    return results[plan.Index({scenario, 4, Dynamics::kKinematic, EnergyModel::kIdealised, BoundaryTarget::kNearest,
                               PlanGains::kBalanced, control::FieldMode::kPaper, replicate})]
        .metrics;
  };
  double sum = 0.0, sq = 0.0;
  for (int k = 0; k < 3; ++k) sum += kinematic(1, k).coverage_final;
  const double mean = sum / 3.0;
  for (int k = 0; k < 3; ++k) sq += (kinematic(1, k).coverage_final - mean) * (kinematic(1, k).coverage_final - mean);
  EXPECT_NEAR(r.main.nearest[1].coverage_final, mean, 1e-15);
  EXPECT_NEAR(r.main.nearest[1].coverage_final_sd, std::sqrt(sq / 2.0), 1e-15);
  EXPECT_EQ(r.main.nearest[1].replicates, 3);
  EXPECT_EQ(r.replicates, 3);
  // Replicate 0 flies as the plan without replicates does.
  ReproductionOptions one = s;
  one.replicates = 1;
  one.rigid_body = false;
  const ReproductionPlan single = PlanReproduction(context, one);
  const std::vector<RunResult> single_results = RunBatch(context, single.batch, two);
  const RunMetrics& first = single_results[single.Index({1, 4, Dynamics::kKinematic, EnergyModel::kIdealised,
                                                        BoundaryTarget::kNearest, PlanGains::kBalanced})]
                                .metrics;
  EXPECT_EQ(kinematic(1, 0).coverage_final, first.coverage_final);
  EXPECT_EQ(kinematic(1, 0).coverage_mean, first.coverage_mean);
  // Jittered launches are other flights.
  EXPECT_NE(kinematic(1, 1).coverage_mean, first.coverage_mean);
  // The smooth rigid-body rows beside the paper's, the main fleet only.
  ASSERT_EQ(r.main.rigid_smooth.size(), 2u);
  EXPECT_TRUE(r.ablation.rigid_smooth.empty());
  const RunMetrics& smooth = results[plan.Index({0, 4, Dynamics::kRigidBody, EnergyModel::kPhysical,
                                                 BoundaryTarget::kNearest, PlanGains::kBalanced,
                                                 control::FieldMode::kSmooth, 0})]
                                 .metrics;
  EXPECT_EQ(smooth.field_mode, control::FieldMode::kSmooth);
  EXPECT_EQ(r.main.rigid_smooth[0].coverage_rigid, smooth.coverage_final);
  EXPECT_EQ(r.main.rigid_smooth[0].reversal, smooth.setpoint_reversal_fraction);
  EXPECT_EQ(r.main.rigid_smooth[0].unsteady_power_w, smooth.unsteady_power_w);
  EXPECT_EQ(r.main.rigid[0].reversal, results[plan.Index({0, 4, Dynamics::kRigidBody, EnergyModel::kPhysical,
                                                           BoundaryTarget::kNearest, PlanGains::kBalanced})]
                                          .metrics.setpoint_reversal_fraction);
  EXPECT_EQ(r.main.rigid_smooth_means.runs, 2);
}

TEST(ReproductionPlanTest, ATransferFireFliesTheMainFleetsRunsOfATestFireAndLeavesTheRestAlone) {
  // Second method: the same three scenarios with the last as a test fire. The transfer fire
  // flies exactly that test fire's main-fleet runs (balanced and hand-tuned kinematic, the
  // balanced rigid bodies in both field modes) and no other; the experiment's own numbers are
  // those of the plan without it, bit for bit.
  const auto context_of = [](int scenarios) {
    RunContext c;
    const char* names[] = {"train-1", "test-1", "test-3"};
    for (int i = 0; i < scenarios; ++i) c.AddScenario(test::ShortScenario(names[i], 3, 30));
    return c;
  };
  RunContext with = context_of(3), without = context_of(2), as_test = context_of(3);
  ReproductionOptions s = Settings(3, 2, true);
  s.smooth_rigid_body = true;
  for (RunContext* c : {&with, &without, &as_test}) s.airframes.assign(3, static_cast<int>(c->AddAirframe(config::ReadAirframe("paper-quad"))));
  ReproductionOptions transfer = s;
  transfer.transfer_count = 1;
  const ReproductionPlan plan = PlanReproduction(with, transfer);
  // Per experiment scenario 3 rigid-body runs (two fleets, the main one in both fields) and
  // 5 kinematic ones; the transfer fire 2 rigid-body and 3 kinematic runs: the main fleet's
  // and the reduced fleet's balanced kinematic one, nearest points only.
  ASSERT_EQ(plan.batch.size(), 2u * (3u + 5u) + 5u);
  int transfer_jobs = 0, reduced = 0;
  for (std::size_t j = 0; j < plan.keys.size(); ++j) {
    const PlanKey& k = plan.keys[j];
    if (k.scenario != 2) continue;
    ++transfer_jobs;
    EXPECT_EQ(k.target, control::BoundaryTarget::kNearest);
    if (k.uav_count == 2) {
      ++reduced;
      EXPECT_EQ(k.dynamics, Dynamics::kKinematic);
      EXPECT_EQ(k.gains, PlanGains::kBalanced);
    }
  }
  EXPECT_EQ(transfer_jobs, 5);
  EXPECT_EQ(reduced, 1);
  exec::ThreadExecutor two(2);
  const ReproductionSummary r = SummariseReproduction(with, transfer, plan, RunBatch(with, plan.batch, two));
  ReproductionOptions plain = s;
  plain.airframes.resize(2);
  const ReproductionPlan plain_plan = PlanReproduction(without, plain);
  const ReproductionSummary p = SummariseReproduction(without, plain, plain_plan, RunBatch(without, plain_plan.batch, two));
  const ReproductionPlan test_plan = PlanReproduction(as_test, s);
  const ReproductionSummary t = SummariseReproduction(as_test, s, test_plan, RunBatch(as_test, test_plan.batch, two));
  EXPECT_EQ(r.scenarios, p.scenarios);
  EXPECT_EQ(r.main.fc_nearest, p.main.fc_nearest);
  EXPECT_EQ(r.main.re_nearest, p.main.re_nearest);
  EXPECT_EQ(r.ablation.fc_centroid, p.ablation.fc_centroid);
  EXPECT_EQ(r.main.rigid_means.power_w, p.main.rigid_means.power_w);
  ASSERT_EQ(r.transfer.size(), 1u);
  const TransferRow& row = r.transfer.front();
  EXPECT_EQ(row.scenario, "test-3");
  EXPECT_FALSE(row.farsite);
  EXPECT_EQ(row.balanced.coverage_final, t.main.nearest[2].coverage_final);
  EXPECT_EQ(row.balanced.energy_remaining, t.main.nearest[2].energy_remaining);
  EXPECT_EQ(row.hand_tuned.coverage_mean, t.main.hand_tuned[2].coverage_mean);
  EXPECT_EQ(row.balanced_ablation.coverage_mean, t.ablation.nearest[2].coverage_mean);
  // The fire's size: its last boundary, and its burnt cells counted from the final map.
  const fire::FireHistory& h = with.history(2);
  EXPECT_EQ(row.boundary_points, h.Boundary(29).size());
  const double cell_area = h.final_map().cell_m() * h.final_map().cell_m();
  double burnt = 0.0;
  for (double v : h.final_map().values()) burnt += v > 0.0 ? cell_area : 0.0;
  EXPECT_EQ(row.burnt_area_m2, burnt);
  ASSERT_EQ(row.rigid.size(), 2u);
  EXPECT_EQ(row.rigid[0].coverage_rigid, t.main.rigid[2].coverage_rigid);
  EXPECT_EQ(row.rigid[0].power_physical_w, t.main.rigid[2].power_physical_w);
  EXPECT_EQ(row.rigid[1].energy_rigid_physical, t.main.rigid_smooth[2].energy_rigid_physical);
  // Every scenario a transfer fire leaves nothing to train on.
  transfer.transfer_count = 3;
  EXPECT_THROW(PlanReproduction(with, transfer), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::sim
