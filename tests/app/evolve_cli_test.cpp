// End-to-end checks of evolve, evaluate and reproduce on a small experiment.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/optimizer/checkpoint_reseal.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;

class EvolveCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A small experiment: 8 individuals, 300 steps, so that a test takes seconds.
    experiment_ = Write("small.yaml",
                        "name: small\n"
                        "uav_count: 6\n"
                        "steps: 300\n"
                        "train_scenarios: [train-1, train-2]\n"
                        "test_scenarios: [test-1]\n"
                        "ablation_uav_count: 3\n"
                        "optimizer:\n"
                        "  population: 8\n"
                        "  generations: 4\n"
                        "  seed: 7\n");
  }

  fs::path Write(const std::string& name, const std::string& text) {
    return firetrack::test::WriteFile(dir_ / name, text);
  }
  static std::string Read(const fs::path& p) { return firetrack::test::ReadAll(p); }
  int Run(const std::string& args, std::string* output = nullptr) {
    firetrack::test::RunOutcome outcome = firetrack::test::RunFiretrack(args, dir_ / "log.txt");
    if (output) *output = std::move(outcome.output);
    return outcome.exit_code;
  }

  const firetrack::test::TempDir temp_;  // before dir_, which is initialised from it
  const fs::path dir_ = temp_.path();
  fs::path experiment_;
};

TEST_F(EvolveCliTest, SameSeedGivesTheSameFrontWithOneAndTwoThreads) {
  const std::string common = "evolve --experiment " + experiment_.string();
  ASSERT_EQ(Run(common + " --threads 1 --out " + (dir_ / "t1").string()), 0);
  ASSERT_EQ(Run(common + " --threads 2 --out " + (dir_ / "t2").string()), 0);
  const std::string front = Read(dir_ / "t1" / "front.csv");
  EXPECT_GT(std::count(front.begin(), front.end(), '\n'), 1);  // header and at least one member
  EXPECT_EQ(front, Read(dir_ / "t2" / "front.csv"));
  EXPECT_EQ(Read(dir_ / "t1" / "population.csv"), Read(dir_ / "t2" / "population.csv"));
  for (const char* f : {"generations.csv", "balanced.yaml", "front.png", "front.svg", "checkpoint.txt"}) {
    EXPECT_TRUE(fs::exists(dir_ / "t1" / f)) << f;
  }
}

TEST_F(EvolveCliTest, AResumedRunEndsWithTheFrontOfAnUninterruptedOne) {
  const std::string common = "evolve --experiment " + experiment_.string() + " --threads 2";
  ASSERT_EQ(Run(common + " --out " + (dir_ / "straight").string()), 0);
  // Stopped after generation 2: its last checkpoint is what a kill -9 leaves behind.
  ASSERT_EQ(Run(common + " --generations 2 --out " + (dir_ / "killed").string()), 0);
  std::string output;
  ASSERT_EQ(Run(common + " --resume --out " + (dir_ / "killed").string(), &output), 0) << output;
  EXPECT_NE(output.find("resuming after generation 2"), std::string::npos) << output;
  EXPECT_EQ(Read(dir_ / "straight" / "front.csv"), Read(dir_ / "killed" / "front.csv"));
  EXPECT_EQ(Read(dir_ / "straight" / "population.csv"), Read(dir_ / "killed" / "population.csv"));
}

TEST_F(EvolveCliTest, ResumingAnotherRunOrNothingIsABadInput) {
  std::string output;
  EXPECT_EQ(Run("evolve --experiment " + experiment_.string() + " --resume --out " + (dir_ / "none").string(), &output), 2);
  EXPECT_NE(output.find("no checkpoint"), std::string::npos) << output;
  ASSERT_EQ(Run("evolve --experiment " + experiment_.string() + " --generations 1 --out " + (dir_ / "a").string()), 0);
  EXPECT_EQ(Run("evolve --experiment " + experiment_.string() + " --seed 8 --resume --out " + (dir_ / "a").string(), &output), 2);
  EXPECT_NE(output.find("another run"), std::string::npos) << output;
  // Fewer generations than the checkpoint has done: refused, not "generation 2/1".
  ASSERT_EQ(Run("evolve --experiment " + experiment_.string() + " --generations 2 --out " + (dir_ / "b").string()), 0);
  EXPECT_EQ(Run("evolve --experiment " + experiment_.string() + " --generations 1 --resume --out " + (dir_ / "b").string(), &output), 2);
  EXPECT_NE(output.find("key '--generations': the checkpoint is at generation 2, past the 1 asked for"), std::string::npos) << output;
}

// The first gene (c1) of population.csv's first individual.
double FirstGene(const std::string& population_csv) {
  std::istringstream rows(population_csv);
  std::string header, row, cell;
  std::getline(rows, header);
  std::getline(rows, row);
  std::istringstream cells(row);
  for (int column = 0; column < 3; ++column) std::getline(cells, cell, ',');  // coverage, energy_remaining, c1
  return std::stod(cell);
}

TEST_F(EvolveCliTest, AChangedCheckpointIsRefusedBeforeAnyWork) {
  const fs::path out = dir_ / "cp";
  const std::string common = "evolve --experiment " + experiment_.string() + " --threads 2";
  ASSERT_EQ(Run(common + " --generations 1 --out " + out.string()), 0);
  const fs::path checkpoint = out / "checkpoint.txt";
  const std::string original = Read(checkpoint), generations = Read(out / "generations.csv");
  const std::string body = firetrack::test::CheckpointBody(original);
  const std::string gene = firetrack::test::CheckpointDouble(FirstGene(Read(out / "population.csv")));
  std::string in_range = gene;
  in_range[8] = in_range[8] == '3' ? '4' : '3';  // the ninth hex digit: a few mantissa bits
  const std::pair<std::string, std::string> cases[] = {
      {firetrack::test::ReplaceOnce(original, gene, in_range), "checksum does not match"},
      {original.substr(0, original.size() - 100), "truncated"},
      {"22 serialization::archive 19 0 0 1 9.49999999999999956e-01\n", "written by an older firetrack"},
      {"", "not a firetrack checkpoint"},
      {firetrack::test::Reseal(firetrack::test::ReplaceOnce(body, gene, firetrack::test::CheckpointDouble(-7e5))), "is outside"},
  };
  for (const auto& [text, says] : cases) {
    Write("cp/checkpoint.txt", text);
    std::string output;
    EXPECT_EQ(Run(common + " --generations 3 --resume --out " + out.string(), &output), 2) << says;
    EXPECT_NE(output.find(checkpoint.string() + ":"), std::string::npos) << output;
    EXPECT_NE(output.find("key '--resume'"), std::string::npos) << output;
    EXPECT_NE(output.find(says), std::string::npos) << output;
    // Nothing ran: no progress line, and the files are as they were left.
    EXPECT_EQ(output.find("generation"), std::string::npos) << output;
    EXPECT_EQ(Read(checkpoint), text);
    EXPECT_EQ(Read(out / "generations.csv"), generations);
  }
  // The untouched checkpoint still resumes.
  Write("cp/checkpoint.txt", original);
  std::string output;
  EXPECT_EQ(Run(common + " --generations 2 --resume --out " + out.string(), &output), 0) << output;
  EXPECT_NE(output.find("resuming after generation 1"), std::string::npos) << output;
}

TEST_F(EvolveCliTest, PopulationMustBeAMultipleOfFourAndAtLeastEight) {
  for (const char* p : {"6", "10", "4", "0", "x"}) {
    std::string output;
    EXPECT_EQ(Run("evolve --population " + std::string(p) + " --out " + (dir_ / "p").string(), &output), 2) << p;
    EXPECT_NE(output.find("--population"), std::string::npos) << output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "p"));
}

TEST_F(EvolveCliTest, BadExperimentFilesExitTwo) {
  const fs::path unknown = Write("unknown.yaml", "name: x\noptimiser:\n  population: 8\n");
  const fs::path range = Write("range.yaml", "name: x\noptimizer:\n  crossover_probability: 1.5\n");
  const fs::path pop = Write("pop.yaml", "name: x\noptimizer:\n  population: 10\n");
  const fs::path scen = Write("scen.yaml", "name: x\ntrain_scenarios: [train-1, nowhere]\n");
  for (const fs::path& f : {unknown, range, pop, scen}) {
    std::string output;
    EXPECT_EQ(Run("evolve --experiment " + f.string() + " --out " + (dir_ / "bad").string(), &output), 2) << f;
    EXPECT_NE(output.find(f.string()), std::string::npos) << output;
    EXPECT_EQ(Run("reproduce --experiment " + f.string() + " --out " + (dir_ / "bad").string()), 2) << f;
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(EvolveCliTest, EvaluateWritesOneRowPerScenario) {
  ASSERT_EQ(Run("evaluate --gains hand-tuned --experiment " + experiment_.string() + " --uavs 4 --out " +
                (dir_ / "ev").string()), 0);
  std::ifstream csv(dir_ / "ev" / "evaluation.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("scenario,uav_count,dynamics,energy_model,coverage_final,coverage_mean,"
                         "energy_remaining,collisions,crashed", 0), 0u) << header;
  const std::string chatter = ",time_outside_aoi_s,setpoint_reversal_fraction,setpoint_saturation_fraction,"
                              "tilt_p50_deg,tilt_p90_deg,steady_power_w,unsteady_power_w,field_mode,replicate,"
                              "energy_remaining_uncrashed";
  EXPECT_TRUE(header.ends_with(chatter)) << header;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",4,kinematic,idealised,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 3);  // train-1, train-2, test-1
  EXPECT_EQ(Run("evaluate --gains hand-tuned --out " + (dir_ / "none").string()), 2);
}

TEST_F(EvolveCliTest, ReproduceWritesTheReportWithBothColumns) {
  std::string output;
  ASSERT_EQ(Run("reproduce --experiment " + experiment_.string() + " --out " + (dir_ / "rep").string(), &output), 0)
      << output;
  const std::string report = Read(dir_ / "rep" / "report.md");
  EXPECT_NE(report.find("| scenario | paper FC | paper RE | our FC | our RE"), std::string::npos);
  EXPECT_NE(report.find("Discussion"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "train-1-6uav.png"));
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "test-1-3uav.png"));
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "evolve" / "front.png"));
  // The main fleet's kinematic run of each scenario has its replay, linked from the report;
  // the reduced fleet has none.
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "replay-train-1-6uav.html"));
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "replay-test-1-6uav.html"));
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "figures" / "replay-test-1-3uav.html"));
  EXPECT_NE(report.find("(figures/replay-test-1-6uav.html)"), std::string::npos);
  // ... and its comparison page with its rigid-body flights in both field modes, linked too.
  const std::string compare = Read(dir_ / "rep" / "figures" / "compare-test-1-6uav.html");
  EXPECT_NE(compare.find("\"title\":\"kinematic vs rigid body, paper field vs rigid body, smooth field\""), std::string::npos);
  EXPECT_NE(report.find("(figures/compare-test-1-6uav.html)"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "figures" / "compare-test-1-3uav.html"));
  EXPECT_NE(output.find("total"), std::string::npos);  // where the time goes
  // The rigid-body comparison: both energy models on the same flights, both fleet sizes.
  EXPECT_NE(report.find("## Rigid-body flight: idealised against physical energy"), std::string::npos);
  EXPECT_NE(report.find("| RE rigid body, Table I | RE rigid body, physical |"), std::string::npos);
  EXPECT_NE(report.find("### 3 UAVs"), std::string::npos);
  EXPECT_NE(report.find("Where and why they differ"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "energy-train-1-6uav.png"));
  const std::string rigid = Read(dir_ / "rep" / "evaluation-rigid-body.csv");
  EXPECT_NE(rigid.find("rigid-body,physical"), std::string::npos);
}

TEST_F(EvolveCliTest, ReproduceKinematicOnlySkipsThePhysics) {
  std::string output;
  ASSERT_EQ(Run("reproduce --kinematic-only --experiment " + experiment_.string() + " --out " +
                    (dir_ / "rep").string(),
                &output),
            0)
      << output;
  const std::string report = Read(dir_ / "rep" / "report.md");
  EXPECT_NE(report.find("| scenario | paper FC | paper RE | our FC | our RE"), std::string::npos);
  EXPECT_EQ(report.find("Rigid-body flight"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "evaluation-rigid-body.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "replay-train-1-6uav.html"));
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "figures" / "compare-train-1-6uav.html"));  // no rigid bodies to compare
  EXPECT_EQ(report.find("compare-"), std::string::npos);
}

TEST_F(EvolveCliTest, ReproduceNoReplayWritesNoReplayAndNoLink) {
  std::string output;
  ASSERT_EQ(Run("reproduce --kinematic-only --no-replay --experiment " + experiment_.string() + " --out " +
                    (dir_ / "rep").string(),
                &output),
            0)
      << output;
  EXPECT_TRUE(fs::exists(dir_ / "rep" / "figures" / "train-1-6uav.png"));
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "figures" / "replay-train-1-6uav.html"));
  EXPECT_EQ(Read(dir_ / "rep" / "report.md").find("replay-"), std::string::npos);
}

}  // namespace

namespace {

// The energy each individual of population.csv spent (1 - RE), in file order.
std::vector<double> EnergySpent(const std::string& population_csv) {
  std::istringstream in(population_csv);
  std::string line;
  std::getline(in, line);  // header: coverage,energy_remaining,c1,...
  std::vector<double> spent;
  while (std::getline(in, line)) {
    const std::size_t a = line.find(','), b = line.find(',', a + 1);
    spent.push_back(1.0 - std::stod(line.substr(a + 1, b - a - 1)));
  }
  return spent;
}

// (largest - smallest) / smallest.
double RelativeSpread(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return (*hi - *lo) / *lo;
}

}  // namespace

// docs/design.md section 11, issue 13: physical.yaml shortened to 60 s. Its fitness runs are Bullet
// flights paid for by the batteries: the same bits on 1 and 2 threads, and individuals whose
// energies spent differ by more than 3 % (issue 13's check; under Table I the paper's front
// spans 0.0014 in RE). Measured here: 0.0065 to 0.0079 of the packs, 22 % apart.
TEST_F(EvolveCliTest, ThePhysicalExperimentShortenedIsDeterministicAndItsEnergyObjectiveSeparatesIndividuals) {
  const std::string common = "evolve --experiment physical --steps 60 --population 8 --generations 1";
  std::string output;
  ASSERT_EQ(Run(common + " --threads 1 --out " + (dir_ / "t1").string(), &output), 0) << output;
  ASSERT_EQ(Run(common + " --threads 2 --out " + (dir_ / "t2").string(), &output), 0) << output;
  const std::string population = Read(dir_ / "t1" / "population.csv");
  EXPECT_EQ(population, Read(dir_ / "t2" / "population.csv"));
  EXPECT_EQ(Read(dir_ / "t1" / "front.csv"), Read(dir_ / "t2" / "front.csv"));
  const std::vector<double> spent = EnergySpent(population);
  ASSERT_EQ(spent.size(), 8u);
  EXPECT_GT(RelativeSpread(spent), 0.03);
  EXPECT_NE(output.find("fitness runs: rigid-body with physical energy, 60 steps"), std::string::npos) << output;
}
