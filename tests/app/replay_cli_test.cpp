// End-to-end checks of replay.html (docs/design.md section 18) through the executable: simulate
// writes it, `firetrack replay RUN_DIR` rebuilds the same bytes from the run's files, older
// run directories still replay, and a run directory that is not what it claims is refused.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/replay/replay_page.hpp"

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::ReadAll;
using firetrack::test::RunOutcome;

constexpr std::size_t kReplayLimitBytes = std::size_t{25} << 20;  // docs/design.md section 18

nlohmann::json PageData(const std::string& page) { return firetrack::test::ReplayPageData(page); }
nlohmann::json ReadJson(const fs::path& file) { return nlohmann::json::parse(ReadAll(file)); }

class ReplayCliTest : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& args) { return firetrack::test::RunFiretrack(args, dir_ / "log.txt"); }

  // simulate into dir_/NAME; returns the run directory.
  fs::path Simulate(const std::string& name, const std::string& args) {
    const fs::path out = dir_ / name;
    const RunOutcome o = Run("simulate --scenario train-1 --gains hand-tuned " + args + " --out " + out.string());
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return out;
  }

  const firetrack::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(ReplayCliTest, TheReplayCommandRebuildsSimulatesPageByteForByte) {
  for (const std::string args : {"--steps 300 --uavs 5", "--steps 20 --uavs 3 --dynamics rigid-body"}) {
    const fs::path run = Simulate("run", args);
    const std::string page = ReadAll(run / "replay.html");
    ASSERT_FALSE(page.empty()) << args;
    EXPECT_LT(page.size(), kReplayLimitBytes);
    const RunOutcome o = Run("replay " + run.string() + " --out " + (dir_ / "again.html").string());
    ASSERT_EQ(o.exit_code, 0) << o.output;
    EXPECT_TRUE(page == ReadAll(dir_ / "again.html")) << args << ": the rebuilt page differs";
    fs::remove_all(run);
  }
}

TEST_F(ReplayCliTest, ARigidBodyPageCarriesTiltPowerSocAndBothEnergies) {
  const fs::path run = Simulate("rigid", "--steps 20 --uavs 3 --dynamics rigid-body");
  const nlohmann::json d = PageData(ReadAll(run / "replay.html"))["runs"][0];
  EXPECT_EQ(d["dynamics"], "rigid-body");
  EXPECT_EQ(d["energy_model"], "physical");
  EXPECT_TRUE(d["uav"]["tilt_deg"].is_object());
  EXPECT_TRUE(d["uav"]["power_w"].is_object());
  EXPECT_TRUE(d["uav"]["soc"].is_object());
  EXPECT_TRUE(d["uav"]["v"].is_object());  // a rigid body does not fly its setpoint exactly
  EXPECT_TRUE(d["series"]["energy_idealised_j"].is_string());
  EXPECT_FALSE(d["airframe"].get<std::string>().empty());
}

TEST_F(ReplayCliTest, NoReplayWritesNoneAndTheReplayCommandAddsItToTheRunDirectory) {
  const fs::path run = Simulate("run", "--steps 50 --uavs 4 --no-replay");
  EXPECT_FALSE(fs::exists(run / "replay.html"));
  const RunOutcome o = Run("replay " + run.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(fs::exists(run / "replay.html"));
  EXPECT_EQ(PageData(ReadAll(run / "replay.html"))["runs"][0]["steps"], 50);
}

// A trajectory.csv of a version before the replay (no tilt_deg, no energy_idealised_j, no
// wind or shaped-setpoint columns) still replays: the same fire coverage, no tilt and no
// second energy.
TEST_F(ReplayCliTest, AnOlderRunDirectoryWithoutTheNewColumnsStillReplays) {
  const fs::path run = Simulate("rigid", "--steps 20 --uavs 3 --dynamics rigid-body");
  const nlohmann::json full = PageData(ReadAll(run / "replay.html"))["runs"][0];
  std::istringstream in(ReadAll(run / "trajectory.csv"));
  std::string line, older;
  while (std::getline(in, line)) {
    for (int drop = 0; drop < 8; ++drop) line.erase(line.rfind(','));
    older += line + "\n";
  }
  ASSERT_EQ(older.find("tilt_deg"), std::string::npos);
  firetrack::test::WriteFile(run / "trajectory.csv", older);
  fs::remove(run / "replay.html");
  const RunOutcome o = Run("replay " + run.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("tilt not shown"), std::string::npos) << o.output;
  const nlohmann::json d = PageData(ReadAll(run / "replay.html"))["runs"][0];
  EXPECT_TRUE(d["uav"]["tilt_deg"].is_null());
  EXPECT_TRUE(d["series"]["energy_idealised_j"].is_null());
  EXPECT_EQ(d["series"]["fc"], full["series"]["fc"]);
  EXPECT_EQ(d["uav"]["p"], full["uav"]["p"]);
}

// metrics.json's fire_digest names the run's fire: another scenario's fire has another, and
// the message says so with both digests.
TEST_F(ReplayCliTest, AnotherScenarioThanTheRunsIsRefusedByItsFireDigestAndNothingIsWritten) {
  const fs::path run = Simulate("run", "--steps 200 --uavs 4 --no-replay");
  const std::string digest = ReadJson(run / "metrics.json")["fire_digest"].get<std::string>();
  const RunOutcome o = Run("replay " + run.string() + " --scenario test-2");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(o.output.find("firetrack: error: " + (run / "metrics.json").string() + ": key 'fire_digest': is " + digest +
                          ", but scenario 'test-2' builds fire fnv1a64:"),
            0u)
      << o.output;
  EXPECT_NE(o.output.find("another scenario (pass it with --scenario)"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(run / "replay.html"));
}

// A digest that is not the fire's is refused even where FC happens to agree: the digest says
// which fire the run had, FC only whether it covered the same.
TEST_F(ReplayCliTest, AFireDigestOfAnotherFireIsRefusedThoughCoverageAgrees) {
  const fs::path run = Simulate("run", "--steps 60 --uavs 3 --no-replay");
  nlohmann::json m = ReadJson(run / "metrics.json");
  m["fire_digest"] = "fnv1a64:0123456789abcdef";
  firetrack::test::WriteFile(run / "metrics.json", m.dump(2));
  const RunOutcome o = Run("replay " + run.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(o.output.find("firetrack: error: " + (run / "metrics.json").string() +
                          ": key 'fire_digest': is fnv1a64:0123456789abcdef, but scenario 'train-1' builds fire "),
            0u)
      << o.output;
  EXPECT_FALSE(fs::exists(run / "replay.html"));
}

// With the digests equal the fire is the run's: a coverage_final that is not the trajectory's
// FC over it was edited (or the trajectory was), and the message says that, not "another
// scenario".
TEST_F(ReplayCliTest, AnEditedCoverageFinalIsSaidToBeAChangedFileNotAnotherScenario) {
  const fs::path run = Simulate("run", "--steps 200 --uavs 4 --no-replay");
  nlohmann::json m = ReadJson(run / "metrics.json");
  const double fc = m["coverage_final"].get<double>();
  m["coverage_final"] = fc / 2.0;
  firetrack::test::WriteFile(run / "metrics.json", m.dump(2));
  const RunOutcome o = Run("replay " + run.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  // Both values: the one written (shortest round-trip, as metrics.json writes it) and FC.
  EXPECT_EQ(o.output.find("firetrack: error: " + (run / "metrics.json").string() + ": key 'coverage_final': is " +
                          m["coverage_final"].dump() + ", but the trajectory's FC at the last step over the run's own fire"),
            0u)
      << o.output;
  const std::string agrees = "(its fire_digest agrees) is ";
  const std::size_t at = o.output.find(agrees);
  ASSERT_NE(at, std::string::npos) << o.output;
  EXPECT_NEAR(std::stod(o.output.substr(at + agrees.size())), fc, 1e-9) << o.output;  // the trajectory's FC
  EXPECT_NE(o.output.find("metrics.json or trajectory.csv was changed after the run"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("another scenario"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(run / "replay.html"));
}

// A run directory of a version before the digest: it still replays, and a coverage_final
// that disagrees gets both values and a message that does not guess the cause.
TEST_F(ReplayCliTest, WithoutAFireDigestADisagreementSaysItCannotTellTheCause) {
  const fs::path run = Simulate("run", "--steps 200 --uavs 4 --no-replay");
  nlohmann::json m = ReadJson(run / "metrics.json");
  ASSERT_TRUE(m.contains("fire_digest"));
  m.erase("fire_digest");
  firetrack::test::WriteFile(run / "metrics.json", m.dump(2));
  const RunOutcome ok = Run("replay " + run.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  fs::remove(run / "replay.html");

  const RunOutcome o = Run("replay " + run.string() + " --scenario test-2");
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_EQ(o.output.find("firetrack: error: " + (run / "metrics.json").string() + ": key 'coverage_final': is " +
                          m["coverage_final"].dump() +
                          ", but the trajectory's FC at the last step over scenario 'test-2' is "),
            0u)
      << o.output;
  EXPECT_NE(o.output.find("without a fire_digest"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("cannot tell whether metrics.json was edited or the run came from another scenario"),
            std::string::npos)
      << o.output;
  EXPECT_NE(o.output.find("--scenario"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(run / "replay.html"));
}

// A run directory named like the scenario (simulate --out train-1) replays from where it was
// made: the directory does not hide the shipped scenario metrics.json names.
TEST_F(ReplayCliTest, ARunDirectoryNamedLikeItsScenarioReplays) {
  const std::string in_dir = "cd " + dir_.string() + " && " + FIRETRACK_BINARY;
  const std::string log = " > " + (dir_ / "log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system((in_dir + " simulate --scenario train-1 --gains hand-tuned --steps 30 --no-replay --out train-1" + log).c_str()), 0)
      << ReadAll(dir_ / "log.txt");
  ASSERT_EQ(std::system((in_dir + " replay train-1" + log).c_str()), 0) << ReadAll(dir_ / "log.txt");
  EXPECT_TRUE(fs::exists(dir_ / "train-1" / "replay.html"));
}

// replay A B --out FILE: one page of both runs, named by their directories, in their order;
// without --out, or with a --scenario count that fits neither rule, nothing is written.
TEST_F(ReplayCliTest, TwoRunDirectoriesMakeOneComparisonPage) {
  const fs::path a = Simulate("kinematic", "--steps 40 --uavs 3 --no-replay");
  const fs::path b = Simulate("rigid", "--steps 40 --uavs 3 --dynamics rigid-body --field-mode smooth --no-replay");
  const fs::path page = dir_ / "cmp" / "compare.html";
  const RunOutcome o = Run("replay " + a.string() + " " + b.string() + " --out " + page.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json d = PageData(ReadAll(page));
  EXPECT_EQ(d["title"], "kinematic vs rigid");
  ASSERT_EQ(d["runs"].size(), 2u);
  EXPECT_EQ(d["fires"].size(), 1u);  // one scenario, one length: one fire
  EXPECT_EQ(d["runs"][0]["dynamics"], "kinematic");
  EXPECT_EQ(d["runs"][1]["dynamics"], "rigid-body");
  EXPECT_EQ(d["runs"][1]["field_mode"], "smooth");  // read back from metrics.json
  EXPECT_EQ(d["runs"][1]["gains"], "hand-tuned");

  const RunOutcome no_out = Run("replay " + a.string() + " " + b.string());
  EXPECT_EQ(no_out.exit_code, 2) << no_out.output;
  EXPECT_NE(no_out.output.find("key '--out'"), std::string::npos) << no_out.output;
  EXPECT_FALSE(fs::exists(a / "replay.html"));
  const RunOutcome scenarios = Run("replay " + a.string() + " " + b.string() + " " + a.string() +
                                   " --scenario train-1 --scenario train-1 --out " + (dir_ / "x.html").string());
  EXPECT_EQ(scenarios.exit_code, 2) << scenarios.output;
  EXPECT_NE(scenarios.output.find("key '--scenario'"), std::string::npos) << scenarios.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.html"));
}

}  // namespace
