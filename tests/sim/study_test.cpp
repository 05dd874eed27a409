// The simulation side of a study (sim/study.hpp): a point's outputs are the means over its
// scenarios and replicates of the runs a plain job gives, with the replicate standard
// deviation; a value the fire depends on flies a fire built with it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "exec/thread_executor.hpp"
#include "output/metrics_json.hpp"
#include "config/config_reader.hpp"
#include "sim/batch.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/study.hpp"

namespace firetrack::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kSteps = 120;
constexpr int kUavs = 4;

Scenario Small(const char* name) {
  Scenario s = config::ReadScenario(name);
  s.steps = kSteps;
  s.fleet.uav_count = kUavs;
  return s;
}

StudyBase Base(int replicates) {
  StudyBase base;
  base.scenarios = {Small("train-1"), Small("train-2")};
  base.airframes = {config::ReadAirframe("paper-quad"), config::ReadAirframe("paper-quad")};
  base.gains = config::ReadGains("paper-balanced");
  base.variants = {{Dynamics::kKinematic, EnergyModel::kIdealised, "kinematic"}};
  base.replicates = replicates;
  base.parameters = {"gains.c5", "scenario.fire.wind_speed_mps"};
  base.metrics = {"coverage_mean", "distance_flown_m"};
  return base;
}

// The metric of one plain run: `scenario` with its own fire, the gains with c5 set.
double PlainRun(const Scenario& scenario, double c5, int replicate, const char* metric) {
  RunContext context;
  context.AddScenario(scenario);
  Job job;
  job.gains = config::ReadGains("paper-balanced");
  job.gains.c[4] = c5;
  job.replicate = replicate;
  return StudyMetric(RunJob(context, job).metrics, metric);
}

TEST(StudyEvaluatorTest, APointIsTheMeanOverScenariosAndReplicatesOfPlainRuns) {
  const StudyBase base = Base(3);
  const StudyEvaluator evaluator(base);
  exec::ThreadExecutor executor(2);
  // Row 0 keeps the base wind (NaN); rows 1 and 2 set it, so they fly fires of their own.
  const std::vector<std::vector<double>> rows{{0.8, kNaN}, {0.8, 0.0}, {2.0, 9.0}};
  const std::vector<PointOutputs> points = evaluator.EvaluateRows(rows, executor);
  ASSERT_EQ(points.size(), rows.size());
  for (std::size_t p = 0; p < rows.size(); ++p) {
    for (std::size_t m = 0; m < base.metrics.size(); ++m) {
      std::vector<double> per_replicate;
      for (int r = 0; r < base.replicates; ++r) {
        double sum = 0.0;
        for (const Scenario& b : base.scenarios) {
          Scenario s = b;
          if (!std::isnan(rows[p][1])) SetScenarioValue(s, "fire.wind_speed_mps", rows[p][1]);
          sum += PlainRun(s, rows[p][0], r, base.metrics[m].c_str()) / 2.0;
        }
        per_replicate.push_back(sum);
      }
      const double mean = (per_replicate[0] + per_replicate[1] + per_replicate[2]) / 3.0;
      double ss = 0.0;
      for (double y : per_replicate) ss += (y - mean) * (y - mean);
      // Bit for bit: the same runs, summed in the same order.
      EXPECT_EQ(points[p].mean[m], mean) << "row " << p << " " << base.metrics[m];
      EXPECT_EQ(points[p].std[m], std::sqrt(ss / 2.0)) << "row " << p << " " << base.metrics[m];
    }
    EXPECT_EQ(points[p].failed_runs, 0);
  }
  // The wind changes the fire, and with it where the fleet flies.
  EXPECT_NE(points[1].mean[1], points[0].mean[1]);
}

TEST(StudyEvaluatorTest, RowsWithTheBaseValueOfOneFactorStillFlyTheirOwnFires) {
  // Two rows that differ only in a fire value, with NaN in the other factor, must not share
  // a fire (NaN compares unordered: a map keyed by doubles once merged them).
  const StudyEvaluator evaluator(Base(1));
  exec::ThreadExecutor executor(1);
  const std::vector<PointOutputs> points = evaluator.EvaluateRows({{kNaN, 0.0}, {kNaN, 9.0}}, executor);
  EXPECT_NE(points[0].mean[1], points[1].mean[1]);
  EXPECT_TRUE(std::isnan(points[0].std[0])) << "one replicate: no standard deviation";
}

TEST(StudyEvaluatorTest, AnOutputPerModelWhenTheStudyFliesBoth) {
  StudyBase base = Base(1);
  base.variants.push_back({Dynamics::kRigidBody, EnergyModel::kPhysical, "rigid_body"});
  base.metrics = {"coverage_final"};
  EXPECT_EQ(StudyOutputNames(base), (std::vector<std::string>{"coverage_final_kinematic", "coverage_final_rigid_body"}));
}

// The domains a resumed checkpoint is held to (StudyOutputDomains) must hold every output a
// run gives, or a true checkpoint would be refused: every metric of rigid-body physical runs
// on two fires, a fleet of 4 and of 1 (no pair: min_separation_m has no finite value), lies in
// its domain. Coverages and energies remaining are shares of a whole by definition (eq. 11,
// 12), and sizes, counts, tilts and drawn powers cannot be negative.
TEST(StudyEvaluatorTest, EveryOutputOfARealRunLiesInItsDomain) {
  for (const int uavs : {kUavs, 1}) {
    StudyBase base = Base(1);
    base.variants = {{Dynamics::kRigidBody, EnergyModel::kPhysical, "rigid_body"}};
    base.metrics = StudyMetricNames();
    for (Scenario& s : base.scenarios) s.fleet.uav_count = uavs;
    const StudyEvaluator evaluator(base);
    const std::vector<StudyOutputDomain> domains = StudyOutputDomains(base);
    ASSERT_EQ(domains.size(), base.metrics.size());
    exec::ThreadExecutor executor(2);
    const std::vector<PointOutputs> points = evaluator.EvaluateRows({{kNaN, kNaN}, {6.0, 12.0}}, executor);
    for (const PointOutputs& p : points) {
      ASSERT_EQ(p.failed_runs, 0);
      for (std::size_t m = 0; m < domains.size(); ++m) {
        if (std::isnan(p.mean[m])) continue;
        EXPECT_GE(p.mean[m], domains[m].first) << base.metrics[m] << ", " << uavs << " UAVs";
        EXPECT_LE(p.mean[m], domains[m].second) << base.metrics[m] << ", " << uavs << " UAVs";
      }
    }
  }
  StudyBase base = Base(1);
  base.metrics = {"coverage_final", "unsteady_power_w", "distance_flown_m"};
  const std::vector<StudyOutputDomain> domains = StudyOutputDomains(base);
  EXPECT_EQ(domains[0], (StudyOutputDomain{0.0, 1.0}));
  EXPECT_EQ(domains[1].first, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(domains[2], (StudyOutputDomain{0.0, std::numeric_limits<double>::infinity()}));
}

// Issue 25: the study called the tilt max_tilt_rad (radians) where metrics.json says
// max_tilt_deg. Oracle: metrics.json's own text for the same rigid-body run: every study
// output is a key there with the same value (name and unit agree).
TEST(StudyEvaluatorTest, EveryOutputIsMetricsJsonsKeyOfTheSameNameAndValue) {
  Scenario s = Small("train-1");
  s.fleet.uav_count = 2;
  s.steps = 40;
  RunContext context;
  context.AddScenario(s, static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad"))));
  Job job;
  job.gains = config::ReadGains("paper-balanced");
  job.dynamics = Dynamics::kRigidBody;
  job.energy = EnergyModel::kPhysical;
  const RunMetrics m = RunJob(context, job).metrics;
  ASSERT_GT(m.max_tilt_rad, 0.0);
  const nlohmann::json json = nlohmann::json::parse(output::MetricsJson(m, job.gains, {}));
  for (const std::string& name : StudyMetricNames()) {
    ASSERT_TRUE(json.contains(name)) << name << " is no key of metrics.json";
    EXPECT_NEAR(StudyMetric(m, name), json[name].get<double>(), 1e-12 * std::max(1.0, std::abs(StudyMetric(m, name)))) << name;
  }
  ASSERT_EQ(RenamedStudyOutputs().size(), 1u);
  EXPECT_STREQ(RenamedStudyOutputs()[0].former, "max_tilt_rad");
  EXPECT_FALSE(json.contains("max_tilt_rad"));
}

TEST(StudyEvaluatorTest, GenePathsNameTheChromosomeOrder) {
  EXPECT_EQ(GainsPathGene("gains.c1"), 0);
  EXPECT_EQ(GainsPathGene("gains.c10"), 9);
  EXPECT_EQ(GainsPathGene("gains.e1"), 10);
  EXPECT_EQ(GainsPathGene("gains.e10"), 19);
  for (const char* bad : {"gains.c0", "gains.c11", "gains.c01", "gains.x1", "gains.c", "c5", "gains.c1x"}) {
    EXPECT_EQ(GainsPathGene(bad), -1) << bad;
  }
}

TEST(StudyEvaluatorTest, ARowThatBreaksACheckBetweenKeysIsRefusedBeforeItRuns) {
  StudyBase base = Base(1);
  base.parameters = {"airframe.body.mass_kg"};
  EXPECT_NO_THROW(CheckStudyRow(base, {2.0}));
  // 900 kg: the rotors' 0.9 collective ceiling (37.8 N) cannot hold it.
  EXPECT_THROW(CheckStudyRow(base, {900.0}), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::sim
