// A study's design and analysis (workflow/study_design.hpp): the facts each sampler and
// estimator promises, checked on small studies of the Ishigami model with values computed
// here by hand, not by the code under test.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "config/config_reader.hpp"
#include "workflow/study_design.hpp"

namespace firetrack::workflow {
namespace {

config::StudyConfig Study(const std::string& method_block) {
  return config::ParseStudy("name: t\nmethod: " + method_block +
                                "\nmodel: ishigami\noutputs: [y]\nseed: 3\nparameters:\n"
                                "  - {name: x1, bounds: [-2, 6]}\n  - {name: x2, bounds: [0, 1]}\n"
                                "  - {name: x3, bounds: [10, 20]}\n",
                            "t.yaml");
}

TEST(StudyDesignTest, MorrisTrajectoriesMoveOneFactorAtATimeInsideTheBounds) {
  const config::StudyConfig c = Study("morris\nmorris: {trajectories: 6, levels: 4}");
  const Design d = MakeDesign(c, BaseValues(c, nullptr));
  ASSERT_EQ(d.group_rows, 4u);  // k + 1
  ASSERT_EQ(d.run_rows.size(), 6u * 4u);
  const double lo[] = {-2, 0, 10}, hi[] = {6, 1, 20};
  for (std::size_t r = 0; r < d.run_rows.size(); ++r) {
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_GE(d.run_rows[r][i], lo[i]);
      EXPECT_LE(d.run_rows[r][i], hi[i]);
    }
    if (r % d.group_rows == 0) continue;
    int moved = 0;
    for (std::size_t i = 0; i < 3; ++i) moved += d.run_rows[r][i] != d.run_rows[r - 1][i] ? 1 : 0;
    EXPECT_EQ(moved, 1) << "row " << r;
  }
}

TEST(StudyDesignTest, OatSweepsOneFactorWithTheOthersAtTheBase) {
  const config::StudyConfig c = Study("oat\noat: {points: 5}");
  const std::vector<double> base = BaseValues(c, nullptr);
  EXPECT_EQ(base, (std::vector<double>{2.0, 0.5, 15.0}));  // the middle of each range
  const Design d = MakeDesign(c, base);
  ASSERT_EQ(d.run_rows.size(), 15u);
  for (std::size_t r = 0; r < d.run_rows.size(); ++r) {
    const std::size_t swept = r / 5;
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(std::isnan(d.run_rows[r][i]), i != swept) << r << " " << i;
    if (r % 5 > 0) {
      EXPECT_GT(d.run_rows[r][swept], d.run_rows[r - 1][swept]);
    }
  }
}

TEST(StudyDesignTest, TheFingerprintChangesWithAnyValueItDependsOn) {
  config::StudyConfig c = Study("morris\nmorris: {trajectories: 4}");
  const Design d = MakeDesign(c, BaseValues(c, nullptr));
  const std::string f = Fingerprint(c, d, {"y"});
  EXPECT_EQ(Fingerprint(c, MakeDesign(c, BaseValues(c, nullptr)), {"y"}), f);
  Design nudged = d;
  nudged.run_rows[5][1] = std::nextafter(nudged.run_rows[5][1], 2.0);  // one ulp
  EXPECT_NE(Fingerprint(c, nudged, {"y"}), f);
  EXPECT_NE(Fingerprint(c, d, {"z"}), f);
  c.replicates = 2;
  EXPECT_NE(Fingerprint(c, d, {"y"}), f);
}

// field_mode sets every base scenario's control.field_mode (train-1's own is paper); without
// it the scenario keeps its own and the fingerprint its old text (no field_mode entry).
TEST(StudyDesignTest, TheFieldModeReachesEveryScenarioAndOnlyThenTheFingerprint) {
  const std::string head = "name: t\nmethod: oat\nscenarios: [train-1, test-2]\nuav_count: 3\nsteps: 5\noutputs: [coverage_final]\n";
  const std::string tail = "parameters:\n  - {name: scenario.fire.wind_speed_mps, bounds: [1, 2]}\n";
  const config::StudyConfig plain = config::ParseStudy(head + tail, "t.yaml");
  const config::StudyConfig smooth = config::ParseStudy(head + "field_mode: smooth\n" + tail, "t.yaml");
  for (const sim::Scenario& s : MakeBase(plain).scenarios) EXPECT_EQ(s.control.field_mode, control::FieldMode::kPaper);
  for (const sim::Scenario& s : MakeBase(smooth).scenarios) EXPECT_EQ(s.control.field_mode, control::FieldMode::kSmooth);
  const Design d = MakeDesign(plain, BaseValues(plain, nullptr));
  EXPECT_EQ(Fingerprint(plain, d, {"coverage_final"}).find("field_mode"), std::string::npos);
  EXPECT_NE(Fingerprint(smooth, d, {"coverage_final"}), Fingerprint(plain, d, {"coverage_final"}));
}

TEST(StudyDesignTest, BlocksHoldWholeGroupsKeepWorkersBusyAndCapTheCheckpoints) {
  for (const int trajectories : {2, 50, 1000}) {
    const config::StudyConfig c = Study("morris\nmorris: {trajectories: " + std::to_string(trajectories) + "}");
    const Design d = MakeDesign(c, BaseValues(c, nullptr));
    for (const std::size_t jobs : {std::size_t{1}, std::size_t{6}}) {
      for (const int concurrency : {1, 2, 64}) {
        const std::size_t rows = BlockRows(d, jobs, concurrency);
        EXPECT_EQ(rows % d.group_rows, 0u);
        const std::size_t blocks = (d.run_rows.size() + rows - 1) / rows;
        EXPECT_LE(blocks, 200u);
        // At least 4 runs per worker, unless one group alone is more than that.
        EXPECT_TRUE(rows * jobs >= 4u * static_cast<std::size_t>(concurrency) || rows == d.group_rows ||
                    rows >= d.run_rows.size())
            << trajectories << " " << jobs << " " << concurrency;
      }
    }
  }
}

// y = 3 x1 (physical units): every elementary effect of x1 in unit coordinates is 3 x its
// range (8), so mu_star = 24 and sigma = 0; x2 and x3 have none.
TEST(StudyDesignTest, MorrisOfALinearFunctionGivesItsSlopeTimesTheRange) {
  const config::StudyConfig c = Study("morris\nmorris: {trajectories: 8}");
  const Design d = MakeDesign(c, BaseValues(c, nullptr));
  output::StudyOutcome o;
  o.config = &c;
  o.factors = Factors(c);
  o.outputs = {"y"};
  for (const std::vector<double>& row : d.run_rows) {
    o.mean.push_back({3.0 * row[0]});
    o.std.push_back({std::numeric_limits<double>::quiet_NaN()});
  }
  const output::StudyOutputIndices x = Analyze(c, d, o, 0);
  EXPECT_NEAR(x.morris.mu_star[0], 24.0, 1e-12);
  EXPECT_NEAR(x.morris.sigma[0], 0.0, 1e-12);
  EXPECT_EQ(x.morris.mu_star[1], 0.0);
  EXPECT_EQ(x.morris.mu_star[2], 0.0);
}

}  // namespace
}  // namespace firetrack::workflow
