#include "config/config_reader.hpp"
#include "config/evolution_settings.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "control/potential_field.hpp"
#include "core/error.hpp"
#include "output/evolution_output.hpp"
#include "config/experiment_schema.hpp"
#include "tests/config/input_error_support.hpp"
#include "energy/battery_params.hpp"
#include "energy/rotor_power_params.hpp"
#include "wind/wind_params.hpp"

namespace firetrack::config {
namespace {

using reader_test::CatchInputError;
using reader_test::ExpectAt;
using reader_test::ScenarioError;
using reader_test::GainsError;
using reader_test::ExperimentError;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string ReadSourceFile(const std::string& relative) {
  std::ifstream in(std::string(FIRETRACK_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Ten comma-separated copies of `value`, for gains lists.
std::string Ten(const std::string& value) {
  std::string out;
  for (int i = 0; i < 10; ++i) out += (i ? ", " : "") + value;
  return out;
}

// ---------------------------------------------------------------------------------------
// Embedded models

TEST(EmbeddedModelsTest, ListsTheEightScenariosSorted) {
  const std::vector<std::string> expected{"ridge",   "ridge-gridded-wind", "test-1",  "test-2",
                                          "test-3",  "train-1",            "train-2", "train-3"};
  EXPECT_EQ(EmbeddedNames("models/scenarios"), expected);
  EXPECT_EQ(EmbeddedNames("models/scenarios/"), expected);
  EXPECT_TRUE(EmbeddedNames("models/nothing-here").empty());
}

TEST(EmbeddedModelsTest, HoldsTheExperimentAndNoSubdirectoryEntries) {
  const std::vector<std::string> experiments = EmbeddedNames("models/experiments");
  EXPECT_NE(std::find(experiments.begin(), experiments.end(), "paper"), experiments.end());
  EXPECT_TRUE(EmbeddedNames("models").empty());  // all models sit in subdirectories
}

TEST(EmbeddedModelsTest, EveryEmbeddedFileMatchesTheFileOnDisk) {
  ASSERT_FALSE(EmbeddedModels().empty());
  for (const EmbeddedModel& model : EmbeddedModels()) {
    EXPECT_EQ(model.text, ReadSourceFile(std::string(model.path))) << model.path;
  }
  ASSERT_NE(FindEmbeddedModel("models/scenarios/train-1.yaml"), nullptr);
  EXPECT_EQ(FindEmbeddedModel("models/scenarios/train-9.yaml"), nullptr);
}

TEST(EmbeddedModelsTest, EveryEmbeddedScenarioGainsAndExperimentFileParses) {
  for (const std::string& name : EmbeddedNames("models/scenarios"))
    EXPECT_NO_THROW(ReadScenario(name)) << name;
  for (const std::string& name : EmbeddedNames("models/gains"))
    EXPECT_NO_THROW(ReadGains(name)) << name;
  for (const std::string& name : EmbeddedNames("models/experiments"))
    EXPECT_NO_THROW(ReadExperiment(name)) << name;
  for (const std::string& name : EmbeddedNames("models/airframes"))
    EXPECT_NO_THROW(ReadAirframe(name)) << name;
  for (const std::string& name : EmbeddedNames("models/fuels"))
    EXPECT_NO_THROW(ReadFuelModels(name)) << name;
}

// ---------------------------------------------------------------------------------------
// The model files carry the documented values

struct ScenarioCase {
  const char* name;
  double wind_direction_deg;
  double wind_speed_mps;
  double spread_rate_m_per_min;
  std::uint64_t seed;
};

class EmbeddedScenarioTest : public ::testing::TestWithParam<ScenarioCase> {};

TEST_P(EmbeddedScenarioTest, CarriesItsWindSpreadRateAndSeedAndDefaultsElsewhere) {
  const ScenarioCase& c = GetParam();
  const sim::Scenario s = ReadScenario(c.name);
  EXPECT_EQ(s.name, c.name);
  EXPECT_EQ(s.source, std::string("models/scenarios/") + c.name + ".yaml (embedded)");
  EXPECT_EQ(s.fire.seed, c.seed);
  EXPECT_NEAR(s.fire.wind_direction_rad, c.wind_direction_deg * kRadPerDeg, 1e-12);
  EXPECT_EQ(s.fire.wind_speed_mps, c.wind_speed_mps);
  EXPECT_EQ(s.fire.spread_rate_m_per_min, c.spread_rate_m_per_min);
  // Everything else is the default.
  EXPECT_EQ(s.fire.source_count, 33);
  EXPECT_EQ(s.fire.ignition_center_m, core::Vec2(1000.0, 1000.0));
  EXPECT_EQ(s.fire.ignition_spread_m, 60.0);
  EXPECT_EQ(s.fire.cell_m, 5.0);
  EXPECT_TRUE(s.fire.sources.empty());
  EXPECT_EQ(s.fleet.uav_count, 15);
  EXPECT_TRUE(s.fleet.launch_at_ignition);
  EXPECT_EQ(s.steps, 6000);
  EXPECT_EQ(s.dt_s, 1.0);
  EXPECT_EQ(s.aoi.size_x_m, 2000.0);
  EXPECT_EQ(s.aoi.size_y_m, 2000.0);
}

TEST_P(EmbeddedScenarioTest, ReadsTheSameFromItsPathOnDisk) {
  const ScenarioCase& c = GetParam();
  const std::string path =
      std::string(FIRETRACK_SOURCE_DIR) + "/models/scenarios/" + c.name + ".yaml";
  const sim::Scenario from_disk = ReadScenario(path);
  const sim::Scenario embedded = ReadScenario(c.name);
  EXPECT_EQ(from_disk.source, path);
  EXPECT_EQ(from_disk.name, embedded.name);
  EXPECT_EQ(from_disk.fire.seed, embedded.fire.seed);
  EXPECT_EQ(from_disk.fire.wind_direction_rad, embedded.fire.wind_direction_rad);
}

INSTANTIATE_TEST_SUITE_P(ModelFiles, EmbeddedScenarioTest,
                         ::testing::Values(ScenarioCase{"train-1", 30, 5, 25, 101},
                                           ScenarioCase{"train-2", 135, 4, 22, 202},
                                           ScenarioCase{"train-3", 250, 6, 28, 303},
                                           ScenarioCase{"test-1", 60, 3, 20, 404},
                                           ScenarioCase{"test-2", 190, 7, 30, 505},
                                           ScenarioCase{"test-3", 315, 5.5, 26, 606}),
                         [](const ::testing::TestParamInfo<ScenarioCase>& info) {
                           std::string name = info.param.name;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(ExperimentTest, PaperExperimentCarriesThePapersSettings) {
  const ExperimentConfig e = ReadExperiment("paper");
  EXPECT_EQ(e.name, "paper");
  EXPECT_EQ(e.uav_count, 15);
  EXPECT_EQ(e.steps, 6000);
  EXPECT_EQ(e.dt_s, 1.0);
  EXPECT_EQ(e.train_scenarios, (std::vector<std::string>{"train-1", "train-2", "train-3"}));
  EXPECT_EQ(e.test_scenarios, (std::vector<std::string>{"test-1", "test-2", "test-3"}));
  EXPECT_EQ(e.ablation_uav_count, 8);
  EXPECT_EQ(e.optimizer.nsga2.population, 20);
  EXPECT_EQ(e.optimizer.generations, 20);
  EXPECT_EQ(e.optimizer.nsga2.crossover_probability, 0.95);
  EXPECT_EQ(e.optimizer.nsga2.mutation_probability, 0.05);
  EXPECT_EQ(e.optimizer.nsga2.eta_c, 10.0);
  EXPECT_EQ(e.optimizer.nsga2.eta_m, 50.0);
  EXPECT_EQ(e.optimizer.nsga2.seed, 9u);
  EXPECT_EQ(e.optimizer.initial_gains, std::vector<std::string>{"hand-tuned"});
  EXPECT_EQ(e.transfer_scenarios, std::vector<std::string>{"ridge"});  // not the paper's: the FARSITE-grade fire
}

TEST(ExperimentTest, DefaultsAreThePaperExperiment) {
  const ExperimentConfig parsed = ParseExperiment("name: x\n", "e.yaml");
  const ExperimentConfig paper = ReadExperiment("paper");
  EXPECT_EQ(parsed.uav_count, paper.uav_count);
  EXPECT_EQ(parsed.train_scenarios, paper.train_scenarios);
  EXPECT_EQ(parsed.test_scenarios, paper.test_scenarios);
  EXPECT_EQ(parsed.optimizer.nsga2.population, paper.optimizer.nsga2.population);
  EXPECT_EQ(parsed.optimizer.nsga2.eta_m, paper.optimizer.nsga2.eta_m);
}

TEST(ExperimentTest, FieldModeAppliesToEveryScenarioOrLeavesEachItsOwn) {
  // `scenario` (the default) keeps each scenario's control.field_mode; `paper` and `smooth`
  // replace it in every run. The physical experiment flies the smooth field
  // (docs/optimizer.md): its energy objective measures flight, not the paper's dither.
  const ExperimentConfig keep = ParseExperiment("name: x\n", "e.yaml");
  EXPECT_EQ(keep.field_mode, ExperimentConfig::FieldMode::kScenario);
  EXPECT_EQ(ReadExperimentScenario("train-1", keep).control.field_mode, control::FieldMode::kPaper);
  const ExperimentConfig smooth = ParseExperiment("name: x\nfield_mode: smooth\n", "e.yaml");
  EXPECT_EQ(ReadExperimentScenario("test-2", smooth).control.field_mode, control::FieldMode::kSmooth);
  EXPECT_EQ(ReadExperiment("physical").field_mode, ExperimentConfig::FieldMode::kSmooth);
  EXPECT_EQ(ReadExperiment("paper").field_mode, ExperimentConfig::FieldMode::kScenario);
}

// ---------------------------------------------------------------------------------------
// Every key of the scenario schema

TEST(ParseScenarioTest, ReadsEveryKey) {
  const std::string yaml = R"(name: full
seed: 18446744073709551615
steps: 100
dt_s: 0.5
aoi: {size_x_m: 1000, size_y_m: 500}
fire:
  wind_direction_deg: -90
  wind_speed_mps: 0
  spread_rate_m_per_min: 200
  source_count: 7
  ignition_center_m: [400, 250.5]
  ignition_spread_m: 0
  intensity_mean_kw_per_m: 5
  intensity_sd_kw_per_m: 1
  intensity_min_kw_per_m: 3
  intensity_max_kw_per_m: 8
  cell_m: 2.5
  sources:
    - {x_m: 1, y_m: 2, intensity_kw_per_m: 3}
    - {x_m: -5, y_m: 2000}
fleet:
  uav_count: 4
  start_altitude_m: 120
  launch_center_m: [10, 20]
  collision_distance_m: 1
control:
  boundary_points: 3
  boundary_target: centroid
  neighbour_range_m: 250
  max_speed_mps: 4
  max_climb_rate_mps: 1.5
  min_altitude_m: 110
  max_altitude_m: 140
energy:
  initial_energy_j: 5e5
  hover_energy_j: 1
  altitude_energy_j: 2
  linear_energy_j: 3
)";
  const sim::Scenario s = ParseScenario(yaml, "full.yaml");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.source, "full.yaml");
  EXPECT_EQ(s.fire.seed, 18446744073709551615ull);
  EXPECT_EQ(s.steps, 100);
  EXPECT_EQ(s.dt_s, 0.5);
  EXPECT_EQ(s.aoi.size_x_m, 1000.0);
  EXPECT_EQ(s.aoi.size_y_m, 500.0);
  EXPECT_NEAR(s.fire.wind_direction_rad, 270.0 * kRadPerDeg, 1e-12);
  EXPECT_EQ(s.fire.wind_speed_mps, 0.0);
  EXPECT_EQ(s.fire.spread_rate_m_per_min, 200.0);
  EXPECT_EQ(s.fire.source_count, 7);
  EXPECT_EQ(s.fire.ignition_center_m, core::Vec2(400.0, 250.5));
  EXPECT_EQ(s.fire.ignition_spread_m, 0.0);
  EXPECT_EQ(s.fire.intensity_mean_kw_per_m, 5.0);
  EXPECT_EQ(s.fire.intensity_sd_kw_per_m, 1.0);
  EXPECT_EQ(s.fire.intensity_min_kw_per_m, 3.0);
  EXPECT_EQ(s.fire.intensity_max_kw_per_m, 8.0);
  EXPECT_EQ(s.fire.cell_m, 2.5);
  ASSERT_EQ(s.fire.sources.size(), 2u);
  EXPECT_EQ(s.fire.sources[0].x_m, 1.0);
  EXPECT_EQ(s.fire.sources[0].y_m, 2.0);
  EXPECT_EQ(s.fire.sources[0].intensity_kw_per_m, 3.0);
  EXPECT_EQ(s.fire.sources[1].x_m, -5.0);
  EXPECT_EQ(s.fire.sources[1].intensity_kw_per_m, 6.0);  // the default
  EXPECT_EQ(s.fleet.uav_count, 4);
  EXPECT_EQ(s.fleet.start_altitude_m, 120.0);
  EXPECT_EQ(s.fleet.launch_center_m, core::Vec2(10.0, 20.0));
  EXPECT_FALSE(s.fleet.launch_at_ignition);
  EXPECT_EQ(s.fleet.collision_distance_m, 1.0);
  EXPECT_EQ(s.control.boundary_points, 3);
  EXPECT_EQ(s.control.boundary_target, control::BoundaryTarget::kCentroid);
  EXPECT_EQ(s.control.neighbour_range_m, 250.0);
  EXPECT_EQ(s.control.max_speed_mps, 4.0);
  EXPECT_EQ(s.control.max_climb_rate_mps, 1.5);
  EXPECT_EQ(s.control.min_altitude_m, 110.0);
  EXPECT_EQ(s.control.max_altitude_m, 140.0);
  EXPECT_EQ(s.energy.initial_energy_j, 5e5);
  EXPECT_EQ(s.energy.hover_energy_j, 1.0);
  EXPECT_EQ(s.energy.altitude_energy_j, 2.0);
  EXPECT_EQ(s.energy.linear_energy_j, 3.0);
}

TEST(ParseScenarioTest, ReadsTheNestedWindSections) {
  const std::string yaml = R"(name: windy
rigid_body:
  wind_sample_hz: 100
  turbulence:
    w20_mps: 12.5
  shear:
    law: log
    reference_height_m: 10
    roughness_length_m: 0.1
  gusts:
    - {start_s: 30, length_m: 60, amplitude_mps: [2, -1, 0.5], direction_deg: -270}
    - start_s: 0
      amplitude_mps: [0, 0, 0]
)";
  const sim::Scenario s = ParseScenario(yaml, "windy.yaml");
  EXPECT_EQ(s.rigid_body.wind_sample_hz, 100.0);
  EXPECT_EQ(s.rigid_body.turbulence.level, wind::TurbulenceLevel::kOff);
  EXPECT_EQ(s.rigid_body.turbulence.w20_mps, 12.5);
  EXPECT_EQ(s.rigid_body.shear.law, wind::ShearLaw::kLog);
  EXPECT_EQ(s.rigid_body.shear.reference_height_m, 10.0);
  EXPECT_EQ(s.rigid_body.shear.roughness_length_m, 0.1);
  EXPECT_EQ(s.rigid_body.shear.exponent, wind::ShearParams{}.exponent);
  ASSERT_EQ(s.rigid_body.gusts.size(), 2u);
  const wind::GustParams& g = s.rigid_body.gusts[0];
  EXPECT_EQ(g.start_s, 30.0);
  EXPECT_EQ(g.length_m, 60.0);
  EXPECT_EQ(g.amplitude_mps, core::Vec3(2.0, -1.0, 0.5));
  EXPECT_NEAR(g.direction_rad, 90.0 * kRadPerDeg, 1e-12);  // -270 deg, one turn up
  EXPECT_TRUE(g.direction_given);
  EXPECT_EQ(s.rigid_body.gusts[1].length_m, 120.0);  // the default
  EXPECT_FALSE(s.rigid_body.gusts[1].direction_given);

  // A named level, in flow style; and the defaults: off, no shear, no gusts, 40 Hz.
  const sim::Scenario severe = ParseScenario("name: s\nrigid_body: {turbulence: {level: severe}}\n", "s.yaml");
  EXPECT_EQ(severe.rigid_body.turbulence.level, wind::TurbulenceLevel::kSevere);
  EXPECT_EQ(severe.rigid_body.turbulence.w20_mps, 0.0);
  EXPECT_DOUBLE_EQ(wind::W20_mps(severe.rigid_body.turbulence), 45.0 * 1852.0 / 3600.0);
  const sim::Scenario bare = ParseScenario("name: b\n", "b.yaml");
  EXPECT_EQ(wind::W20_mps(bare.rigid_body.turbulence), 0.0);
  EXPECT_EQ(bare.rigid_body.shear.law, wind::ShearLaw::kNone);
  EXPECT_TRUE(bare.rigid_body.gusts.empty());
  EXPECT_EQ(bare.rigid_body.wind_sample_hz, 40.0);  // docs/model.md, "Wind": every 10th physics step at 400 Hz
  // `level: off` is no level: w20_mps beside it is what the turbulence has (a path may set it
  // then too), while `level: light` beside it is refused (the bad-input table).
  const sim::Scenario off = ParseScenario("name: o\nrigid_body: {turbulence: {level: off, w20_mps: 5}}\n", "o.yaml");
  EXPECT_EQ(wind::W20_mps(off.rigid_body.turbulence), 5.0);
}

TEST(ConfigErrorTest, WindSectionErrorsNameTheirWholeKeyPathAndLine) {
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  turbulence:\n    w20_mps: -1\n"), "s.yaml", 4,
           "rigid_body.turbulence.w20_mps", "must be in [0, 100], got -1");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  turbulence:\n    level: light\n    w20_mps: 5\n"), "s.yaml", 5,
           "rigid_body.turbulence.w20_mps", "give rigid_body.turbulence.w20_mps or rigid_body.turbulence.level, not both");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  turbulence:\n    w20: 5\n"), "s.yaml", 4, "rigid_body.turbulence.w20",
           "unknown key 'w20'; allowed keys: level, w20_mps");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  shear:\n    law: power\n"), "s.yaml", 4, "rigid_body.shear.law",
           "needs rigid_body.shear.reference_height_m");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  shear: {reference_height_m: 2, law: log, roughness_length_m: 3}\n"),
           "s.yaml", 3, "rigid_body.shear.roughness_length_m",
           "rigid_body.shear.roughness_length_m must be below rigid_body.shear.reference_height_m = 2, got 3");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  gusts:\n    - {start_s: 1, amplitude_mps: [1, 2, 3]}\n"
                         "    - {amplitude_mps: [1, 2, 3]}\n"),
           "s.yaml", 5, "rigid_body.gusts[1].start_s", "missing required key 'start_s'");
  ExpectAt(ScenarioError("name: a\nrigid_body:\n  gusts: {start_s: 1}\n"), "s.yaml", 3, "rigid_body.gusts", "list");
}

TEST(ParseScenarioTest, NameAloneGivesTheDefaults) {
  const sim::Scenario s = ParseScenario("name: bare\n", "bare.yaml");
  const sim::Scenario defaults;
  EXPECT_EQ(s.name, "bare");
  EXPECT_EQ(s.steps, defaults.steps);
  EXPECT_EQ(s.fire.seed, defaults.fire.seed);
  EXPECT_EQ(s.fire.wind_direction_rad, defaults.fire.wind_direction_rad);
  EXPECT_EQ(s.control.boundary_target, control::BoundaryTarget::kNearest);
  EXPECT_EQ(s.energy.hover_energy_j, defaults.energy.hover_energy_j);
}

TEST(ParseScenarioTest, NormalisesWindDirectionToOneTurn) {
  const auto direction_deg = [](const std::string& deg) {
    const std::string yaml = "name: w\nfire: {wind_direction_deg: " + deg + "}\n";
    return ParseScenario(yaml, "w.yaml").fire.wind_direction_rad / kRadPerDeg;
  };
  EXPECT_NEAR(direction_deg("720"), 0.0, 1e-9);
  EXPECT_NEAR(direction_deg("-30"), 330.0, 1e-9);
  EXPECT_NEAR(direction_deg("450"), 90.0, 1e-9);
  EXPECT_NEAR(direction_deg("-1e-20"), 0.0, 1e-9);  // not 360
}

TEST(ParseScenarioTest, AcceptsYamlNumberSpellings) {
  const sim::Scenario s =
      ParseScenario("name: n\nsteps: +12\nfire: {wind_speed_mps: .5e1}\n", "n.yaml");
  EXPECT_EQ(s.steps, 12);
  EXPECT_EQ(s.fire.wind_speed_mps, 5.0);
}

// ---------------------------------------------------------------------------------------
// Malformed files

TEST(ConfigErrorTest, MalformedYamlNamesTheLineTheParserStoppedAt) {
  ExpectAt(ScenarioError("name: a\nsteps: 5\n\tdt_s: 1\n"), "s.yaml", 3, "", "malformed YAML");
}

TEST(ConfigErrorTest, TruncatedYamlNamesTheLastLine) {
  ExpectAt(ScenarioError("name: a\nfire: {wind_speed_mps: 5\n"), "s.yaml", 2, "", "malformed YAML");
  ExpectAt(ScenarioError("name: a\nfire:\n  sources: [{x_m: 1"), "s.yaml", 3, "", "malformed YAML");
}

TEST(ConfigErrorTest, EmptyFileIsAnError) {
  ExpectAt(ScenarioError(""), "s.yaml", 0, "", "empty");
  ExpectAt(ScenarioError("# only a comment\n"), "s.yaml", 0, "", "empty");
  ExpectAt(GainsError("---\n"), "g.yaml", 0, "", "empty");
}

TEST(ConfigErrorTest, TopLevelMustBeAMap) {
  ExpectAt(ScenarioError("- name\n- a\n"), "s.yaml", 1, "",
           "top level must be a map of keys, got a list");
  ExpectAt(ScenarioError("# x\njust text\n"), "s.yaml", 2, "", "got 'just text'");
}

TEST(ConfigErrorTest, SeveralDocumentsAreAnError) {
  ExpectAt(ScenarioError("name: a\n---\nname: b\n"), "s.yaml", 3, "", "one YAML document, got 2");
}

// ---------------------------------------------------------------------------------------
// Keys

TEST(ConfigErrorTest, UnknownTopLevelKeyListsTheAllowedKeys) {
  ExpectAt(ScenarioError("name: a\nwind: 5\n"), "s.yaml", 2, "wind",
           "unknown key 'wind'; allowed keys: name, seed, steps, dt_s, aoi, fire, fleet, control, "
           "energy");
}

TEST(ConfigErrorTest, UnknownNestedKeyIsNamedWithItsPath) {
  const core::InputError e = ScenarioError("name: a\nfire:\n  wind_speed_mps: 5\n  windspeed: 5\n");
  ExpectAt(e, "s.yaml", 4, "fire.windspeed",
           "unknown key 'windspeed'; allowed keys: model, wind_direction_deg,");
  ExpectAt(ScenarioError("name: a\nenergy: {hover_j: 1}\n"), "s.yaml", 2, "energy.hover_j",
           "initial_energy_j");
  ExpectAt(ScenarioError("name: a\nfire:\n  sources:\n    - {x_m: 1, y_m: 2, z_m: 3}\n"), "s.yaml",
           4, "fire.sources[0].z_m", "allowed keys: x_m, y_m, intensity_kw_per_m");
}

TEST(ConfigErrorTest, MissingRequiredKeyNamesTheLineOfItsMap) {
  ExpectAt(ScenarioError("# comment\nseed: 5\nsteps: 10\n"), "s.yaml", 2, "name",
           "missing required key 'name'");
  ExpectAt(ScenarioError("name: a\nfire:\n  sources:\n    - {x_m: 1, y_m: 2}\n    - {y_m: 2}\n"),
           "s.yaml", 5, "fire.sources[1].x_m", "missing required key 'x_m'");
}

TEST(ConfigErrorTest, DuplicateKeyNamesBothLines) {
  ExpectAt(ScenarioError("name: a\nsteps: 5\nsteps: 6\n"), "s.yaml", 3, "steps",
           "duplicate key 'steps' (first given on line 2)");
  ExpectAt(ScenarioError("name: a\naoi: {size_x_m: 10, size_x_m: 10}\n"), "s.yaml", 2,
           "aoi.size_x_m", "duplicate key");
}

// ---------------------------------------------------------------------------------------
// Types and values

TEST(ConfigErrorTest, StringWhereANumberGoes) {
  ExpectAt(ScenarioError("name: a\nfire:\n  wind_speed_mps: fast\n"), "s.yaml", 3,
           "fire.wind_speed_mps", "expected a number, got 'fast'");
  ExpectAt(ScenarioError("name: a\nfire:\n  wind_speed_mps: \"5\"\n"), "s.yaml", 3,
           "fire.wind_speed_mps", "expected a number, got the quoted string \"5\"");
  ExpectAt(ScenarioError("name: a\nsteps: [1]\n"), "s.yaml", 2, "steps",
           "expected an integer, got a list");
}

TEST(ConfigErrorTest, EmptyValueNamesTheLineOfItsKey) {
  ExpectAt(ScenarioError("name: a\nsteps:\ndt_s: 1\n"), "s.yaml", 2, "steps",
           "expected an integer, got nothing");
  ExpectAt(ScenarioError("name:\nsteps: 3\n"), "s.yaml", 1, "name",
           "expected a string, got nothing");
}

TEST(ConfigErrorTest, SectionMustBeAMap) {
  ExpectAt(ScenarioError("name: a\nfire: 5\n"), "s.yaml", 2, "fire",
           "expected a map of keys, got '5'");
  ExpectAt(ScenarioError("name: a\nfleet: [1, 2]\n"), "s.yaml", 2, "fleet",
           "expected a map of keys, got a list");
}

TEST(ConfigErrorTest, IntegerKeysRejectFractionsAndFloats) {
  ExpectAt(ScenarioError("name: a\nfire: {source_count: 2.5}\n"), "s.yaml", 2, "fire.source_count",
           "expected an integer, got '2.5'");
  ExpectAt(ScenarioError("name: a\nsteps: 6e3\n"), "s.yaml", 2, "steps",
           "expected an integer, got '6e3'");
  ExpectAt(ScenarioError("name: a\nsteps: 99999999999999999999999\n"), "s.yaml", 2, "steps",
           "must be in [1, 1000000], got 99999999999999999999999");
}

TEST(ConfigErrorTest, NanAndInfinityAreRejected) {
  ExpectAt(ScenarioError("name: a\nfire:\n  wind_direction_deg: .nan\n"), "s.yaml", 3,
           "fire.wind_direction_deg", "expected a finite number, got .nan");
  ExpectAt(ScenarioError("name: a\ndt_s: .inf\n"), "s.yaml", 2, "dt_s",
           "expected a finite number, got .inf");
  ExpectAt(ScenarioError("name: a\nfire: {ignition_center_m: [-.inf, 3]}\n"), "s.yaml", 2,
           "fire.ignition_center_m[0]", "expected a finite number, got -.inf");
  ExpectAt(ScenarioError("name: a\ndt_s: nan\n"), "s.yaml", 2, "dt_s", "expected a finite number");
  ExpectAt(ScenarioError("name: a\ndt_s: 1e999\n"), "s.yaml", 2, "dt_s",
           "expected a finite number");
}

TEST(ConfigErrorTest, OutOfRangeValuesStateTheRangeAndTheValue) {
  const core::InputError e = ScenarioError("name: a\nfire:\n  wind_speed_mps: -1\n");
  ExpectAt(e, "s.yaml", 3, "fire.wind_speed_mps", "must be in [0, 30], got -1");
  EXPECT_STREQ(e.what(), "s.yaml:3: key 'fire.wind_speed_mps': must be in [0, 30], got -1");
  ExpectAt(ScenarioError("name: a\nfire: {spread_rate_m_per_min: 0}\n"), "s.yaml", 2,
           "fire.spread_rate_m_per_min", "must be in [0.01, 200], got 0");
  ExpectAt(ScenarioError("name: a\nfire: {cell_m: 0.25}\n"), "s.yaml", 2, "fire.cell_m",
           "must be in [0.5, 100], got 0.25");
  ExpectAt(ScenarioError("name: a\nfleet: {uav_count: 0}\n"), "s.yaml", 2, "fleet.uav_count",
           "must be in [1, 200], got 0");
  ExpectAt(ScenarioError("name: a\nseed: -1\n"), "s.yaml", 2, "seed",
           "must be in [0, 18446744073709551615], got -1");
  ExpectAt(ScenarioError("name: a\nenergy:\n  hover_energy_j: -5\n"), "s.yaml", 3,
           "energy.hover_energy_j", "must be in [0, 1000000000], got -5");
}

TEST(ConfigErrorTest, ChoiceListsTheChoices) {
  ExpectAt(ScenarioError("name: a\ncontrol:\n  boundary_target: middle\n"), "s.yaml", 3,
           "control.boundary_target", "must be one of nearest, centroid, got 'middle'");
}

TEST(ConfigErrorTest, PointNeedsTwoNumbers) {
  ExpectAt(ScenarioError("name: a\nfire:\n  ignition_center_m: [1, 2, 3]\n"), "s.yaml", 3,
           "fire.ignition_center_m", "expected a list of 2 numbers, got 3");
  ExpectAt(ScenarioError("name: a\nfire:\n  ignition_center_m:\n    - 1\n    - east\n"), "s.yaml",
           5, "fire.ignition_center_m[1]", "expected a number, got 'east'");
}

TEST(ConfigErrorTest, SourceListEntriesAreChecked) {
  ExpectAt(ScenarioError("name: a\nfire:\n  sources: []\n"), "s.yaml", 3, "fire.sources",
           "expected a list of 1 to 10000 entries, got 0");
  ExpectAt(
      ScenarioError("name: a\nfire:\n  sources:\n    - {x_m: 1, y_m: 2}\n    - {x_m: 1, y_m: 2, "
                    "intensity_kw_per_m: 0}\n"),
      "s.yaml", 5, "fire.sources[1].intensity_kw_per_m", "must be in [0.001, 100000], got 0");
}

// ---------------------------------------------------------------------------------------
// Checks between keys fail on the last-given key involved

TEST(ConfigErrorTest, IgnitionCentreMustLieInsideTheAoi) {
  ExpectAt(ScenarioError("name: a\nfire:\n  ignition_center_m: [2500, 1000]\n"), "s.yaml", 3,
           "fire.ignition_center_m",
           "must lie inside the AOI [0, 2000] x [0, 2000], got [2500, 1000]");
  // Shrinking the AOI after the fire section blames the AOI size.
  ExpectAt(ScenarioError("name: a\nfire: {ignition_center_m: [900, 10]}\naoi: {size_x_m: 500}\n"),
           "s.yaml", 3, "aoi.size_x_m", "inside the AOI [0, 500] x [0, 2000]");
}

TEST(ConfigErrorTest, AoiMustBeWholeCells) {
  ExpectAt(ScenarioError("name: a\naoi:\n  size_x_m: 2001\n"), "s.yaml", 3, "aoi.size_x_m",
           "must be a multiple of fire.cell_m, got 2001 and 5");
  ExpectAt(ScenarioError("name: a\naoi: {size_y_m: 2000}\nfire:\n  cell_m: 3\n"), "s.yaml", 4,
           "fire.cell_m", "aoi.size_x_m must be a multiple of fire.cell_m, got 2000 and 3");
}

TEST(ConfigErrorTest, StartAltitudeMustLieInTheAltitudeBand) {
  ExpectAt(ScenarioError("name: a\nfleet:\n  start_altitude_m: 90\n"), "s.yaml", 3,
           "fleet.start_altitude_m",
           "must lie in [control.min_altitude_m, control.max_altitude_m] = [100, 150], got 90");
  ExpectAt(ScenarioError("name: a\ncontrol:\n  min_altitude_m: 120\n"), "s.yaml", 3,
           "control.min_altitude_m", "= [120, 150], got 100");
  ExpectAt(ScenarioError("name: a\ncontrol:\n  min_altitude_m: 100\n  max_altitude_m: 100\n"),
           "s.yaml", 4, "control.max_altitude_m",
           "need control.min_altitude_m < control.max_altitude_m, got 100 and 100");
}

TEST(ConfigErrorTest, IntensityBoundsMustBeOrdered) {
  ExpectAt(ScenarioError("name: a\nfire:\n  intensity_mean_kw_per_m: 12\n"), "s.yaml", 3,
           "fire.intensity_mean_kw_per_m", "got 2, 12, 10");
  ExpectAt(
      ScenarioError("name: a\nfire:\n  intensity_mean_kw_per_m: 5\n  intensity_min_kw_per_m: 5\n"
                    "  intensity_max_kw_per_m: 5\n"),
      "s.yaml", 5, "fire.intensity_max_kw_per_m", "must exceed fire.intensity_min_kw_per_m");
  // With no spread a single intensity is fine.
  EXPECT_NO_THROW(
      ParseScenario("name: a\nfire: {intensity_mean_kw_per_m: 5, intensity_sd_kw_per_m: 0, "
                    "intensity_min_kw_per_m: 5, intensity_max_kw_per_m: 5}\n",
                    "s.yaml"));
}

TEST(ConfigErrorTest, LaunchCentreMustLieInsideTheAoi) {
  ExpectAt(ScenarioError("name: a\nfleet: {launch_center_m: [-1, 5]}\n"), "s.yaml", 2,
           "fleet.launch_center_m", "got [-1, 5]");
}

// ---------------------------------------------------------------------------------------
// Gains

TEST(ParseGainsTest, ReadsCoefficientsAndExponentsInOrder) {
  const std::string yaml =
      "name: g\ndescription: test gains\npotential_fields:\n"
      "  c: [1, 2, 3, 4, 5, 6, 7, 8, 9, -500000]\n  e: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, "
      "-2]\n";
  const core::Gains g = ParseGains(yaml, "g.yaml");
  EXPECT_EQ(g.c[0], 1.0);
  EXPECT_EQ(g.c[9], -500000.0);
  EXPECT_EQ(g.e[1], 0.1);
  EXPECT_EQ(g.e[9], -2.0);
}

TEST(ParseGainsTest, GainOutsideItsBoundNamesTheElement) {
  const std::string yaml = "potential_fields:\n  c:\n    - 0\n    - 0\n    - 0\n    - 600000\n";
  ExpectAt(GainsError(yaml), "g.yaml", 3, "potential_fields.c",
           "expected a list of 10 numbers, got 4");
  const std::string c_bad =
      "potential_fields:\n  c: [0, 0, 0, 600000, 0, 0, 0, 0, 0, 0]\n  e: [" + Ten("0") + "]\n";
  ExpectAt(GainsError(c_bad), "g.yaml", 2, "potential_fields.c[3]",
           "must be in [-500000, 500000], got 600000");
  const std::string e_bad = "potential_fields:\n  c: [" + Ten("0") + "]\n  e:\n" +
                            "    - 0\n    - 0\n    - 2.5\n    - 0\n    - 0\n    - 0\n    - 0\n    "
                            "- 0\n    - 0\n    - 0\n";
  ExpectAt(GainsError(e_bad), "g.yaml", 6, "potential_fields.e[2]", "must be in [-2, 2], got 2.5");
}

TEST(ParseGainsTest, WrongListLengthAndMissingKeysAreErrors) {
  ExpectAt(GainsError("potential_fields:\n  c: [1, 2]\n  e: [" + Ten("0") + "]\n"), "g.yaml", 2,
           "potential_fields.c", "expected a list of 10 numbers, got 2");
  ExpectAt(GainsError("name: g\npotential_fields:\n  c: [" + Ten("0") + "]\n"), "g.yaml", 3,
           "potential_fields.e", "missing required key 'e'");
  ExpectAt(GainsError("name: g\n"), "g.yaml", 1, "potential_fields",
           "missing required key 'potential_fields'");
  ExpectAt(
      GainsError("potential_fields:\n  c: [" + Ten("0") + "]\n  e: [" + Ten("0") + "]\n  f: 1\n"),
      "g.yaml", 4, "potential_fields.f", "allowed keys: c, e");
  ExpectAt(GainsError("potential_fields:\n  c: [" + Ten(".nan") + "]\n  e: [" + Ten("0") + "]\n"),
           "g.yaml", 2, "potential_fields.c[0]", "expected a finite number, got .nan");
}

TEST(ReadGainsTest, ReadsAFileOnDiskAndRoundTripsTheGenes) {
  const std::string path = ::testing::TempDir() + "/config_reader_test_gains.yaml";
  {
    std::ofstream out(path);
    out << "potential_fields:\n  c: [" << Ten("-3.5") << "]\n  e: [" << Ten("1.25") << "]\n";
  }
  const core::Gains g = ReadGains(path);
  const std::vector<double> genes = g.ToGenes();
  ASSERT_EQ(genes.size(), 20u);
  EXPECT_EQ(genes[0], -3.5);
  EXPECT_EQ(genes[19], 1.25);
  std::filesystem::remove(path);
}

// ---------------------------------------------------------------------------------------
// Experiment errors

TEST(ConfigErrorTest, ExperimentOptimizerSettingsAreChecked) {
  ExpectAt(ExperimentError("optimizer:\n  population: 22\n"), "e.yaml", 2, "optimizer.population",
           "must be a multiple of 4 (pagmo's NSGA-II), got 22");
  ExpectAt(ExperimentError("optimizer:\n  population: 4\n"), "e.yaml", 2, "optimizer.population",
           "must be in [8, 100000], got 4");
  ExpectAt(ExperimentError("optimizer:\n  crossover_probability: 1\n"), "e.yaml", 2,
           "optimizer.crossover_probability", "must be in [0, 1), got 1");
  ExpectAt(ExperimentError("optimizer:\n  mutation_probability: 1.5\n"), "e.yaml", 2,
           "optimizer.mutation_probability", "must be in [0, 1], got 1.5");
  ExpectAt(ExperimentError("optimizer:\n  eta_c: 0.5\n"), "e.yaml", 2, "optimizer.eta_c",
           "must be in [1, 100], got 0.5");
  ExpectAt(ExperimentError("optimizer:\n  eta_m: 101\n"), "e.yaml", 2, "optimizer.eta_m",
           "must be in [1, 100], got 101");
  ExpectAt(ExperimentError("optimizer:\n  seed: 4294967296\n"), "e.yaml", 2, "optimizer.seed",
           "must be in [0, 4294967295], got 4294967296");
  ExpectAt(ExperimentError("optimizer:\n  generation: 5\n"), "e.yaml", 2, "optimizer.generation",
           "unknown key 'generation'");
}

TEST(ConfigErrorTest, ExperimentScenarioListsMustResolve) {
  ExpectAt(ExperimentError("train_scenarios:\n  - train-1\n  - trian-2\n"), "e.yaml", 3,
           "train_scenarios[1]", "the scenario it names cannot be used: trian-2: no such file, and no embedded scenario");
  ExpectAt(ExperimentError("train_scenarios: []\n"), "e.yaml", 1, "train_scenarios",
           "expected a list of 1 to 1000 entries, got 0");
  EXPECT_TRUE(ParseExperiment("test_scenarios: []\n", "e.yaml").test_scenarios.empty());
  ExpectAt(ExperimentError("test_scenarios: test-1\n"), "e.yaml", 1, "test_scenarios",
           "expected a list, got 'test-1'");
  const std::string path = std::string(FIRETRACK_SOURCE_DIR) + "/models/scenarios/test-2.yaml";
  EXPECT_EQ(ParseExperiment("test_scenarios: [" + path + "]\n", "e.yaml").test_scenarios,
            std::vector<std::string>{path});
  // Transfer fires: none by default, resolved like the others.
  EXPECT_TRUE(ParseExperiment("name: x\n", "e.yaml").transfer_scenarios.empty());
  EXPECT_EQ(ParseExperiment("transfer_scenarios: [ridge, test-1]\n", "e.yaml").transfer_scenarios,
            (std::vector<std::string>{"ridge", "test-1"}));
  ExpectAt(ExperimentError("transfer_scenarios: [ridge, rigde]\n"), "e.yaml", 1, "transfer_scenarios[1]",
           "the scenario it names cannot be used: rigde: no such file, and no embedded scenario");
}

// ---------------------------------------------------------------------------------------
// Name resolution

TEST(ResolveTest, MissingPathCannotBeOpened) {
  const std::string path = "/nonexistent/firetrack/scenario.yaml";
  const core::InputError e = CatchInputError([&] { ReadScenario(path); });
  ExpectAt(e, path, 0, "", "cannot open file");
  EXPECT_STREQ(e.what(), "/nonexistent/firetrack/scenario.yaml: cannot open file");
  ExpectAt(CatchInputError([] { ReadGains("no-such-gains.yaml"); }), "no-such-gains.yaml", 0, "",
           "cannot open file");
}

TEST(ResolveTest, DirectoryCannotBeOpened) {
  const std::string dir = std::string(FIRETRACK_SOURCE_DIR) + "/models";
  ExpectAt(CatchInputError([&] { ReadScenario(dir); }), dir, 0, "", "cannot open file");
}

TEST(ResolveTest, UnknownNameListsTheKnownNames) {
  const core::InputError e = CatchInputError([] { ReadScenario("train-9"); });
  ExpectAt(e, "train-9", 0, "",
           "no embedded scenario of that name; known names: ridge, ridge-gridded-wind, test-1, test-2, "
           "test-3, train-1, train-2, train-3");
  ExpectAt(CatchInputError([] { ReadExperiment("nope"); }), "nope", 0, "", "paper");
}

TEST(ResolveTest, ErrorsInEmbeddedFilesNameTheEmbeddedPath) {
  // A parse of embedded text labels the file as embedded; simulate with the same label.
  const std::string label = "models/scenarios/train-1.yaml (embedded)";
  ExpectAt(CatchInputError([&] { ParseScenario("name: a\nsteps: 0\n", label); }), label, 2, "steps",
           "must be in [1, 1000000], got 0");
}

TEST(ResolveTest, DiskFileErrorsNameThePath) {
  const std::string path = ::testing::TempDir() + "/config_reader_test_bad.yaml";
  {
    std::ofstream out(path);
    out << "name: bad\n# comment\nfire:\n  wind_speed_mps: 31\n";
  }
  ExpectAt(CatchInputError([&] { ReadScenario(path); }), path, 4, "fire.wind_speed_mps",
           "must be in [0, 30], got 31");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace firetrack::config

namespace firetrack::config {
namespace {

TEST(ConfigErrorTest, ExperimentInitialGainsMustResolveAndLeaveRoom) {
  EXPECT_EQ(ParseExperiment("optimizer:\n  initial_gains: [hand-tuned]\n", "e.yaml").optimizer.initial_gains,
            std::vector<std::string>{"hand-tuned"});
  EXPECT_TRUE(ParseExperiment("name: x\n", "e.yaml").optimizer.initial_gains.empty());
  ExpectAt(ExperimentError("optimizer:\n  initial_gains:\n    - hand-tuned\n    - handtuned\n"), "e.yaml", 4,
           "optimizer.initial_gains[1]", "the gains file it names cannot be used: handtuned: no such file, and no embedded gains");
  std::string eight = "optimizer:\n  population: 8\n  initial_gains: [";
  for (int i = 0; i < 8; ++i) eight += i ? ", hand-tuned" : "hand-tuned";
  ExpectAt(ExperimentError(eight + "]\n"), "e.yaml", 3, "optimizer.initial_gains",
           "at most population - 1 = 7 entries, got 8");
}

TEST(ConfigErrorTest, ExperimentFieldScalesSoftenEachWarmStart) {
  const ExperimentConfig e = ParseExperiment(
      "optimizer:\n  initial_gains: [hand-tuned, paper-balanced]\n  initial_field_scales: [0.5, 2]\n", "e.yaml");
  ASSERT_EQ(e.optimizer.initial_field_scales, (std::vector<double>{0.5, 2.0}));
  EXPECT_EQ(InitialCount(e.optimizer), 6u);
  const optimizer::EvolutionSettings s = config::EvolutionSettingsOf(e);
  EXPECT_EQ(s.initial_names, (std::vector<std::string>{"hand-tuned", "paper-balanced", "hand-tuned*0.5", "hand-tuned*2",
                                                        "paper-balanced*0.5", "paper-balanced*2"}));
  ASSERT_EQ(s.initial.size(), 6u);
  // The horizontal resultant is linear in c1..c8 and PF_alt's is not touched: halving them
  // halves F_xy exactly (a power of two), keeps F_z, so the horizontal equilibria stay put.
  const control::PotentialField field({}, s.initial[1]);
  const control::PotentialField half({}, s.initial[4]);
  const std::vector<core::Vec3> neighbours{{40.0, -25.0, 100.0}, {-70.0, 10.0, 98.0}};
  const std::vector<double> nI{3.0, 1.5};
  const std::vector<core::BoundaryPoint> targets{{120.0F, 35.0F, 2.0}, {95.0F, -60.0F, 4.5}};
  control::PotentialFieldInput in;
  in.p_WB = {3.0, 4.0, 90.0};
  in.neighbour_p_WB = neighbours;
  in.neighbour_nI = nI;
  in.targets = targets;
  const core::Vec3 f = field.Resultant(in);
  const core::Vec3 g = half.Resultant(in);
  EXPECT_GT(f.head<2>().norm(), 1.0);
  EXPECT_EQ(g.x(), 0.5 * f.x());
  EXPECT_EQ(g.y(), 0.5 * f.y());
  EXPECT_EQ(g.z(), f.z());
  for (std::size_t i = 0; i < core::kGainPairs; ++i) {
    EXPECT_EQ(s.initial[5].e[i], s.initial[1].e[i]) << i;
    if (i >= static_cast<std::size_t>(kScaledFieldCoefficients)) {
      EXPECT_EQ(s.initial[5].c[i], s.initial[1].c[i]) << i;
    }
  }
  ExpectAt(ExperimentError("optimizer:\n  initial_field_scales: [1, 0]\n"), "e.yaml", 2,
           "optimizer.initial_field_scales[1]", "must be in (0, 100], got 0");
  ExpectAt(ExperimentError("optimizer:\n  population: 8\n  initial_gains: [hand-tuned, hand-tuned]\n"
                           "  initial_field_scales: [1, 0.5, 0.25]\n"),
           "e.yaml", 4, "optimizer.initial_field_scales", "= 8 warm-start individuals, at most population - 1 = 7");
}

}  // namespace
}  // namespace firetrack::config
