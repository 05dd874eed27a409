// metrics.json's one codec (output/metrics_json.hpp): what simulate writes, replay reads back
// bit for bit (JSON numbers in shortest round-trip form), for kinematic and rigid-body runs.

#include <gtest/gtest.h>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "output/metrics_json.hpp"
#include "sim/batch.hpp"

namespace firetrack::output {
namespace {

TEST(MetricsJsonTest, WhatSimulateWritesReadsBackExactly) {
  for (const sim::Dynamics dynamics : {sim::Dynamics::kKinematic, sim::Dynamics::kRigidBody}) {
    sim::Scenario s = config::ReadScenario("test-2");
    s.fleet.uav_count = 3;
    s.steps = 30;
    sim::RunContext context;
    sim::Job job;
    job.gains = config::ReadGains("paper-balanced");
    job.dynamics = dynamics;
    job.energy = dynamics == sim::Dynamics::kRigidBody ? sim::EnergyModel::kPhysical : sim::EnergyModel::kIdealised;
    if (dynamics == sim::Dynamics::kRigidBody) job.airframe = static_cast<int>(context.AddAirframe(config::ReadAirframe("paper-quad")));
    job.scenario = context.AddScenario(s, job.airframe);
    const sim::RunMetrics m = sim::RunJob(context, job).metrics;
    const sim::RunMetrics back = ReadMetricsJson(MetricsJson(m, job.gains, {"paper-balanced", 0.25, ""}), "m.json");
    EXPECT_EQ(back.scenario, m.scenario);
    EXPECT_EQ(back.uav_count, m.uav_count);
    EXPECT_EQ(back.steps, m.steps);
    EXPECT_EQ(back.dt_s, m.dt_s);
    EXPECT_EQ(back.dynamics, m.dynamics);
    EXPECT_EQ(back.energy_model, m.energy_model);
    EXPECT_EQ(back.airframe, m.airframe);
    EXPECT_EQ(back.coverage_final, m.coverage_final);
    EXPECT_EQ(back.coverage_mean, m.coverage_mean);
    EXPECT_EQ(back.energy_remaining, m.energy_remaining);
    EXPECT_EQ(back.collisions, m.collisions);
    EXPECT_EQ(back.crashed, m.crashed);
    ASSERT_EQ(back.per_uav.size(), m.per_uav.size());
    for (std::size_t i = 0; i < m.per_uav.size(); ++i) {
      EXPECT_EQ(back.per_uav[i].energy_initial_j, m.per_uav[i].energy_initial_j);
      EXPECT_EQ(back.per_uav[i].crashed_step, m.per_uav[i].crashed_step);
    }
  }
}

// The provenance: gains_file, fire_history_s and fire_digest read back as written; a run
// whose fire is not known writes no fire_digest, and a metrics.json without the keys (an
// older version's) reads them as empty.
TEST(MetricsJsonTest, TheProvenanceReadsBackAndAnUnknownFireWritesNoDigest) {
  sim::RunMetrics m;
  m.scenario = "train-1";
  m.uav_count = 1;
  m.steps = 2;
  m.dt_s = 1.0;
  m.per_uav.resize(1);
  const core::Gains gains{};
  const std::string with = MetricsJson(m, gains, {"g.yaml", 0.25, "fnv1a64:00ff00ff00ff00ff"});
  RunProvenance back;
  ReadMetricsJson(with, "m.json", back);
  EXPECT_EQ(back.gains_file, "g.yaml");
  EXPECT_EQ(back.fire_history_s, 0.25);
  EXPECT_EQ(back.fire_digest, "fnv1a64:00ff00ff00ff00ff");
  const std::string without = MetricsJson(m, gains, {"g.yaml", 0.25, ""});
  EXPECT_EQ(without.find("fire_digest"), std::string::npos);
  ReadMetricsJson(without, "m.json", back);
  EXPECT_EQ(back.fire_digest, "");
  std::string older = without;
  older.replace(older.find("\"gains_file\""), std::string("\"gains_file\"").size(), "\"gains_file_\"");
  ReadMetricsJson(older, "m.json", back);
  EXPECT_EQ(back.gains_file, "");
}

TEST(MetricsJsonTest, AFleetTheScenarioTableForbidsIsRefusedNamingTheKey) {
  try {
    ReadMetricsJson(R"({"scenario": "x", "uav_count": 201})", "m.json");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.key(), "uav_count");
    EXPECT_NE(std::string(e.what()).find("[1, 200]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace firetrack::output
