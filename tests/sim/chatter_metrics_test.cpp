// The field's chatter and the power it costs (docs/design.md section 19; sim/metrics_accumulator):
// setpoint reversals and saturation on a sequence worked out by hand and recomputed from a
// run's recorded trajectory, the rigid body's tilt percentiles against a sort of the recorded
// tilts, and the unsteady power: recomputed from the trajectory, near 0 for a UAV holding
// station, and carried through the result codec.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "config/config_reader.hpp"
#include "sim/batch.hpp"
#include "sim/flight_model.hpp"
#include "sim/metrics_accumulator.hpp"
#include "sim/run_codec.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

// 2 UAVs, 8 steps, max_speed 5 m/s. Worked out by hand:
//   UAV 0: k  setpoint (x, y)       saturated  pair with k - 1
//          0  (5, 0) (vz 2 ignored)  yes       none (first step)
//          1  (-5, 0)                yes       reversal (dot -25)
//          2  (-3, 4)                yes (|.| = 5) no (dot 15)
//          3  (0, 0)                 no        skipped (zero)
//          4  (0, 5)                 yes       skipped (last one zero)
//          5  (1, -1e-3)             no        reversal (dot -5e-3)
//          6  (5 (1 - 0.5e-9), 0)    yes (within 1e-9) no (dot > 0)
//          7  (0, -5 (1 - 2e-9))     no (beyond 1e-9)  no (dot exactly 0: 90 degrees)
//          -> reversals 2 of 5 pairs, saturated 5 of 8 steps
//   UAV 1: 0 (0, -5), 1 (0, 5), 2 (0, 5), then dead from step 3 on with setpoints that
//          would reverse every step: they count nothing.
//          -> reversals 1 of 2 pairs, saturated 3 of 3 steps
//   fleet: reversals 3 of 7, saturated 8 of 11.
TEST(ChatterMetricsTest, ReversalsAndSaturationCountAsWorkedOutByHand) {
  const std::vector<core::Vec3> uav0 = {{5, 0, 2}, {-5, 0, 0}, {-3, 4, 0}, {0, 0, 0}, {0, 5, 0},
                                        {1, -1e-3, 0}, {5 * (1 - 0.5e-9), 0, 0}, {0, -5 * (1 - 2e-9), 0}};
  const std::vector<core::Vec3> uav1 = {{0, -5, 0}, {0, 5, 0}, {0, 5, 0}, {5, 0, 0},
                                        {-5, 0, 0}, {5, 0, 0},  {-5, 0, 0}, {5, 0, 0}};
  MetricsAccumulator acc(2, {.max_speed_mps = 5.0});
  std::vector<core::UavState> uavs(2);
  const std::vector<core::Vec3> dp(2, core::Vec3::Zero());
  for (std::size_t k = 0; k < uav0.size(); ++k) {
    const std::vector<char> live = {1, static_cast<char>(k < 3 ? 1 : 0)};
    uavs[1].crashed = k >= 2;  // crashes in step 2
    acc.AddMotion(live, dp, uavs, std::vector<core::Vec3>{uav0[k], uav1[k]});
  }
  const RunMetrics m = acc.Finish(static_cast<int>(uav0.size()), uavs);
  EXPECT_EQ(m.per_uav[0].setpoint_reversal_fraction, 2.0 / 5.0);
  EXPECT_EQ(m.per_uav[0].setpoint_saturation_fraction, 5.0 / 8.0);
  EXPECT_EQ(m.per_uav[1].setpoint_reversal_fraction, 1.0 / 2.0);
  EXPECT_EQ(m.per_uav[1].setpoint_saturation_fraction, 1.0);
  EXPECT_EQ(m.setpoint_reversal_fraction, 3.0 / 7.0);
  EXPECT_EQ(m.setpoint_saturation_fraction, 8.0 / 11.0);
  // No rigid body, no curve: no tilt samples, steady power not measured.
  EXPECT_EQ(m.tilt_p50_rad, 0.0);
  EXPECT_TRUE(std::isnan(m.steady_power_w));
}

TEST(ChatterMetricsTest, WithoutAnyStepBothFractionsAreZero) {
  MetricsAccumulator acc(1);
  std::vector<core::UavState> uavs(1);
  const RunMetrics m = acc.Finish(0, uavs);
  EXPECT_EQ(m.setpoint_reversal_fraction, 0.0);
  EXPECT_EQ(m.setpoint_saturation_fraction, 0.0);
}

// Whether UAV u flew step k (was live at its start): it had not crashed in an earlier step.
bool Flown(const UavSummary& s, int k) { return s.crashed_step < 0 || k <= s.crashed_step; }
// Whether it ended step k live.
bool EndedLive(const UavSummary& s, int k) { return s.crashed_step < 0 || k < s.crashed_step; }

// The definitions of RunMetrics applied to a recorded trajectory (the v_sp and tilt columns
// of trajectory.csv, which writes the shortest text that reads back as the same double).
struct Recomputed {
  double reversal = 0.0, saturation = 0.0;
  std::vector<double> tilts_rad;
};

Recomputed FromTrajectory(const RunResult& r, double max_speed_mps) {
  const RunMetrics& m = r.metrics;
  long pairs = 0, reversals = 0, flown = 0, saturated = 0;
  Recomputed out;
  for (const TrajectorySample& t : r.trajectory) {
    const UavSummary& s = m.per_uav[t.uav];
    if (!Flown(s, t.step)) continue;
    ++flown;
    const double vx = t.v_sp_W.x(), vy = t.v_sp_W.y();
    if (std::abs(std::hypot(vx, vy) - max_speed_mps) <= 1e-9 * max_speed_mps) ++saturated;
    if (t.step > 0) {
      const TrajectorySample& prev = r.trajectory[(t.step - 1) * m.uav_count + t.uav];
      const double px = prev.v_sp_W.x(), py = prev.v_sp_W.y();
      if ((vx != 0 || vy != 0) && (px != 0 || py != 0)) {
        ++pairs;
        if (vx * px + vy * py < 0) ++reversals;
      }
    }
    if (EndedLive(s, t.step)) out.tilts_rad.push_back(t.tilt_rad);
  }
  out.reversal = static_cast<double>(reversals) / static_cast<double>(pairs);
  out.saturation = static_cast<double>(saturated) / static_cast<double>(flown);
  return out;
}

// Type 7 quantile of an ascending list, written out here.
double Quantile(const std::vector<double>& x, double p) {
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const std::size_t lo = static_cast<std::size_t>(h);
  return lo + 1 < x.size() ? x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]) : x.back();
}

TEST(ChatterMetricsTest, AKinematicRunsFractionsAreThoseOfItsRecordedSetpoints) {
  RunContext context;
  const Scenario s = test::ShortScenario("train-1", 6, 400);
  Job job;
  job.scenario = context.AddScenario(s);
  job.gains = config::ReadGains("hand-tuned");
  job.record.trajectory = true;
  const RunResult r = RunJob(context, job);
  const Recomputed want = FromTrajectory(r, s.control.max_speed_mps);
  EXPECT_EQ(r.metrics.setpoint_reversal_fraction, want.reversal);
  EXPECT_EQ(r.metrics.setpoint_saturation_fraction, want.saturation);
  // The paper's relay: most steps saturated, most reversed (0.94 / 0.96 on the full run).
  EXPECT_GT(r.metrics.setpoint_reversal_fraction, 0.5);
  EXPECT_GT(r.metrics.setpoint_saturation_fraction, 0.5);
  // A kinematic UAV never tilts; no rotor power, no steady power.
  EXPECT_EQ(r.metrics.tilt_p50_rad, 0.0);
  EXPECT_EQ(r.metrics.tilt_p90_rad, 0.0);
  EXPECT_TRUE(std::isnan(r.metrics.steady_power_w));
  EXPECT_TRUE(std::isnan(r.metrics.unsteady_power_w));
}

TEST(ChatterMetricsTest, TheSmoothFieldDoesNotChatterAndCoversAsThePapersDoes) {
  // docs/model.md "Field modes": train-1 with paper-balanced gains and 15 UAVs reverses its
  // setpoint on ~0.94 of UAV-steps and saturates ~0.96 under `paper`; `smooth` is designed
  // for a reversal fraction of at most 0.10 at the coverage of `paper` (within 0.01 on the
  // full run). Over the first 2000 steps, recomputed from the recorded trajectory: paper
  // above 0.8 (a relay), smooth below 0.2 and never a saturated majority, FC mean within 0.02.
  RunContext context;
  Scenario paper = test::ShortScenario("train-1", 15, 2000);
  Scenario smooth = paper;
  smooth.control.field_mode = control::FieldMode::kSmooth;
  Recomputed got[2];
  double fc[2];
  int i = 0;
  for (const Scenario& s : {paper, smooth}) {
    Job job;
    job.scenario = context.AddScenario(s);
    job.gains = config::ReadGains("paper-balanced");
    job.record.trajectory = true;
    const RunResult r = RunJob(context, job);
    got[i] = FromTrajectory(r, s.control.max_speed_mps);
    EXPECT_EQ(r.metrics.setpoint_reversal_fraction, got[i].reversal);
    fc[i++] = r.metrics.coverage_mean;
  }
  EXPECT_GT(got[0].reversal, 0.8);
  EXPECT_GT(got[0].saturation, 0.8);
  EXPECT_LT(got[1].reversal, 0.2);
  EXPECT_LT(got[1].saturation, 0.1);
  EXPECT_NEAR(fc[1], fc[0], 0.02);
}

class RigidBodyChatterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = new RunContext;
    const int a = static_cast<int>(context_->AddAirframe(config::ReadAirframe("paper-quad")));
    Job job;
    job.scenario = context_->AddScenario(test::ShortScenario("train-1", 3, 200), a);
    job.gains = config::ReadGains("hand-tuned");
    job.dynamics = Dynamics::kRigidBody;
    job.energy = EnergyModel::kPhysical;
    job.record.trajectory = true;
    job_ = new Job(job);
    result_ = new RunResult(RunJob(*context_, job));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete job_;
    delete context_;
  }
  static RunContext* context_;
  static Job* job_;
  static RunResult* result_;
};
RunContext* RigidBodyChatterTest::context_ = nullptr;
Job* RigidBodyChatterTest::job_ = nullptr;
RunResult* RigidBodyChatterTest::result_ = nullptr;

TEST_F(RigidBodyChatterTest, FractionsAndTiltPercentilesAreThoseOfTheRecordedTrajectory) {
  const RunResult& r = *result_;
  const Scenario& s = context_->scenario(job_->scenario);
  Recomputed want = FromTrajectory(r, s.control.max_speed_mps);
  EXPECT_EQ(r.metrics.setpoint_reversal_fraction, want.reversal);
  EXPECT_EQ(r.metrics.setpoint_saturation_fraction, want.saturation);
  std::sort(want.tilts_rad.begin(), want.tilts_rad.end());
  ASSERT_EQ(want.tilts_rad.size(), 3u * 200u);  // nobody crashed
  // Same order statistics, same interpolation: equal to a few ulps.
  EXPECT_DOUBLE_EQ(r.metrics.tilt_p50_rad, Quantile(want.tilts_rad, 0.5));
  EXPECT_DOUBLE_EQ(r.metrics.tilt_p90_rad, Quantile(want.tilts_rad, 0.9));
  EXPECT_GT(r.metrics.tilt_p90_rad, r.metrics.tilt_p50_rad);
  EXPECT_LE(r.metrics.tilt_p90_rad, r.metrics.max_tilt_rad);
}

TEST_F(RigidBodyChatterTest, SteadyPowerIsTheCurveAtEachStepsAirspeedFromTheTrajectory) {
  const RunResult& r = *result_;
  const Scenario s = JobScenario(*context_, *job_);
  const SteadyPowerCurve& curve = context_->SteadyPower(context_->airframe(0), 0, {}, s.rigid_body.physics_hz,
                                                        SteadyPowerTop_mps(s));
  // The step's airspeed: its displacement (from the last step's end, at step 0 from the
  // launch position) over dt, minus the wind on the UAVs, horizontally.
  const std::vector<core::UavState> launch = DeployFleet(s);
  const core::Vec3 wind = WindOnUavs_W(s);
  double sum = 0.0;
  long n = 0;
  double power_sum = 0.0;
  for (const TrajectorySample& t : r.trajectory) {
    const core::Vec3 p0 = t.step == 0 ? launch[t.uav].p_WB : r.trajectory[(t.step - 1) * 3 + t.uav].p_WB;
    const core::Vec3 v_air = (t.p_WB - p0) / s.dt_s - wind;
    sum += curve.Power_w(std::hypot(v_air.x(), v_air.y()));
    power_sum += t.power_w;
    ++n;
  }
  // Summed in another order than the run's (per UAV, then over UAVs): equal to 1e-12.
  EXPECT_NEAR(r.metrics.steady_power_w, sum / n, 1e-12 * r.metrics.steady_power_w);
  EXPECT_NEAR(r.metrics.mean_power_w, power_sum / n, 1e-12 * r.metrics.mean_power_w);
  EXPECT_EQ(r.metrics.unsteady_power_w, r.metrics.mean_power_w - r.metrics.steady_power_w);
  for (const UavSummary& u : r.metrics.per_uav) EXPECT_EQ(u.unsteady_power_w, u.mean_power_w - u.steady_power_w);
  std::cout << "[ measured ] train-1, 3 UAVs, 200 s, rigid body: mean " << r.metrics.mean_power_w << " W, steady "
            << r.metrics.steady_power_w << " W, unsteady " << r.metrics.unsteady_power_w << " W\n";
  // The relay costs power: the flown mean lies well above steady flight at the same speeds.
  EXPECT_GT(r.metrics.unsteady_power_w, 5.0);
}

TEST_F(RigidBodyChatterTest, TheNewMetricsCrossTheResultCodec) {
  const RunResult& r = *result_;
  const RunResult back = DecodeRunResult(EncodeRunResult(r, false), *job_, *context_);
  for (const RunMetrics* m : {&back.metrics}) {
    EXPECT_EQ(m->setpoint_reversal_fraction, r.metrics.setpoint_reversal_fraction);
    EXPECT_EQ(m->setpoint_saturation_fraction, r.metrics.setpoint_saturation_fraction);
    EXPECT_EQ(m->tilt_p50_rad, r.metrics.tilt_p50_rad);
    EXPECT_EQ(m->tilt_p90_rad, r.metrics.tilt_p90_rad);
    EXPECT_EQ(m->steady_power_w, r.metrics.steady_power_w);
    EXPECT_EQ(m->unsteady_power_w, r.metrics.unsteady_power_w);
  }
  for (std::size_t i = 0; i < r.metrics.per_uav.size(); ++i) {
    const UavSummary &a = r.metrics.per_uav[i], &b = back.metrics.per_uav[i];
    EXPECT_EQ(b.setpoint_reversal_fraction, a.setpoint_reversal_fraction);
    EXPECT_EQ(b.setpoint_saturation_fraction, a.setpoint_saturation_fraction);
    EXPECT_EQ(b.steady_power_w, a.steady_power_w);
    EXPECT_EQ(b.unsteady_power_w, a.unsteady_power_w);
  }
  const RunResult summary = DecodeRunResult(EncodeRunResult(r, true), *job_, *context_);
  EXPECT_EQ(summary.metrics.unsteady_power_w, r.metrics.unsteady_power_w);
  EXPECT_EQ(summary.metrics.tilt_p90_rad, r.metrics.tilt_p90_rad);
  // Idealised energy on the same rigid body: no rotor power, no unsteady power.
  Job idealised = *job_;
  idealised.energy = EnergyModel::kIdealised;
  idealised.steps = 20;
  idealised.record = {.summary_only = true};
  const RunResult i = RunJob(*context_, idealised);
  EXPECT_TRUE(std::isnan(i.metrics.steady_power_w));
  EXPECT_TRUE(std::isnan(i.metrics.unsteady_power_w));
  EXPECT_GT(i.metrics.tilt_p50_rad, 0.0);
}

// One UAV whose setpoint is zero the whole run (all gains' coefficients 0): it holds station
// in the wind the scenario blows on it, which is steady flight at the wind's airspeed, so the
// flown power is the curve's but for the launch transient (launched at rest, level, it leans
// into the wind in the first seconds) and the wobble of a velocity loop holding zero.
// Measured over 300 s: 1e-11 W in still air (hover is exact at once, sim/steady_flight.hpp),
// -1.4e-4 W in train-1's 5 m/s; the bound 1e-3 W is seven times the settle's share.
TEST(UnsteadyPowerTest, AUavHoldingStationHasAlmostNoUnsteadyPower) {
  for (const double wind_scale : {0.0, 1.0}) {
    RunContext context;
    const int a = static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad")));
    Scenario s = test::ShortScenario("train-1", 1, 300);
    s.rigid_body.wind_on_uav_scale = wind_scale;
    Job job;
    job.scenario = context.AddScenario(s, a);
    job.gains.c.fill(0.0);
    job.gains.e.fill(1.0);
    job.dynamics = Dynamics::kRigidBody;
    job.energy = EnergyModel::kPhysical;
    job.record.trajectory = true;
    const RunResult r = RunJob(context, job);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    for (const TrajectorySample& t : r.trajectory) ASSERT_EQ(t.v_sp_W, core::Vec3::Zero()) << t.step;
    EXPECT_EQ(r.metrics.setpoint_saturation_fraction, 0.0);
    EXPECT_EQ(r.metrics.setpoint_reversal_fraction, 0.0);
    std::cout << "[ measured ] holding station, wind " << WindOnUavs_W(s).norm() << " m/s: mean "
              << r.metrics.mean_power_w << " W, steady " << r.metrics.steady_power_w << " W, unsteady "
              << r.metrics.unsteady_power_w << " W\n";
    EXPECT_NEAR(r.metrics.unsteady_power_w, 0.0, 1e-3) << "wind scale " << wind_scale;
  }
}

}  // namespace
}  // namespace firetrack::sim
