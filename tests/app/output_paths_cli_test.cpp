// The output-path check (output/output_paths.hpp, issue 22) through the executable: an output
// that would replace an input or another output, an --out the file system cannot hold, and
// a file --out that is a directory are refused with exit 2 before any work, leaving the
// inputs' bytes and the file tree as they were; and each command's list of what it writes
// (output::written) holds every file a real run writes.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "output/output_paths.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::ReadAll;
using firetrack::test::RunOutcome;

// Every file and directory under `dir`, relative to it.
std::set<std::string> Tree(const fs::path& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.insert(fs::relative(e.path(), dir).string());
  return out;
}

// Whether output::PathPlan, given `names` and `subdirectories`, counts `file` (in `dir`) as written.
bool Declared(const fs::path& dir, const fs::path& file, const std::vector<std::string>& names,
              const std::vector<std::string>& subdirectories = {}) {
  firetrack::output::PathPlan plan;
  plan.Input(file, "probe");
  plan.OutputDirectory(dir, "--out", names, subdirectories);
  try {
    plan.Check();
  } catch (const std::exception&) {
    return true;
  }
  return false;
}

class OutputPathsCliTest : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& args) { return firetrack::test::RunFiretrack(args, dir_ / "log.txt"); }

  fs::path Simulate(const std::string& name, const std::string& args) {
    const fs::path out = dir_ / name;
    const RunOutcome o = Run("simulate --scenario train-1 --gains hand-tuned " + args + " --out " + out.string());
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return out;
  }

  // Runs `args`, expects exit 2 with one line naming each of `words`, and the tree under
  // dir_ (log.txt aside) unchanged.
  void ExpectRefused(const std::string& args, const std::vector<std::string>& words) {
    std::set<std::string> before = Tree(dir_);
    const RunOutcome o = Run(args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
    EXPECT_EQ(o.output.find('\n'), o.output.size() - 1) << "one line: " << o.output;
    for (const std::string& w : words) EXPECT_NE(o.output.find(w), std::string::npos) << w << " in: " << o.output;
    std::set<std::string> after = Tree(dir_);
    before.erase("log.txt");
    after.erase("log.txt");
    EXPECT_EQ(after, before) << args;
  }

  const firetrack::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(OutputPathsCliTest, AReplayOverItsOwnRunFilesIsRefusedAndTheFilesKeepTheirBytes) {
  const fs::path run = Simulate("run", "--steps 30 --uavs 3 --no-replay");
  const std::string trajectory = ReadAll(run / "trajectory.csv"), metrics = ReadAll(run / "metrics.json");
  ExpectRefused("replay " + run.string() + " --out " + (run / "trajectory.csv").string(),
                {"--out", "trajectory.csv", "which this command reads"});
  ExpectRefused("replay " + run.string() + " --out " + (run / "." / "metrics.json").string(), {"--out", "metrics.json"});
  EXPECT_TRUE(trajectory == ReadAll(run / "trajectory.csv"));
  EXPECT_TRUE(metrics == ReadAll(run / "metrics.json"));
  // A symbolic link to the trajectory is the trajectory.
  fs::create_symlink(run / "trajectory.csv", dir_ / "link.csv");
  ExpectRefused("replay " + run.string() + " --out " + (dir_ / "link.csv").string(), {"--out", "trajectory.csv"});
  EXPECT_TRUE(trajectory == ReadAll(run / "trajectory.csv"));
}

TEST_F(OutputPathsCliTest, AReplayIntoADirectoryOrATooLongNameIsRefusedBeforeAnyWork) {
  const fs::path run = Simulate("run", "--steps 30 --uavs 3 --no-replay");
  fs::create_directory(dir_ / "existing");
  ExpectRefused("replay " + run.string() + " --out " + (dir_ / "existing").string(), {"--out", "is a directory"});
  const std::string name(300, 'n');
  ExpectRefused("replay " + run.string() + " --out " + (dir_ / "new" / "deeper" / (name + ".html")).string(),
                {"--out", "a file name may have at most 255 bytes"});
  std::string deep = dir_.string();
  for (int i = 0; i < 20000; ++i) deep += "/a";
  ExpectRefused("replay " + run.string() + " --out " + deep + "/r.html", {"--out", "a path may have at most 4095 bytes"});
  ExpectRefused("simulate --scenario train-1 --gains hand-tuned --steps 5 --out " + deep, {"--out", "4095 bytes"});
}

TEST_F(OutputPathsCliTest, CalibrateRefusesOneFileForBothOutputsAndAReportThatIsTheOutsDirectory) {
  const fs::path c = dir_ / "c";
  ExpectRefused("calibrate --airframe paper-quad --out " + (c / "q.yaml").string() + " --report " + (c / "q.yaml").string(),
                {"--report", "--out", "give two files"});
  ExpectRefused("calibrate --airframe paper-quad --out " + (c / "q.yaml").string() + " --report " + c.string(),
                {"--out", "lies inside --report's file"});
  EXPECT_FALSE(fs::exists(c));
}

TEST_F(OutputPathsCliTest, CalibrateRefusesToOverwriteTheAirframeItReads) {
  fs::copy_file(FIRETRACK_SOURCE_DIR "/models/airframes/paper-quad.yaml", dir_ / "q.yaml");
  const std::string before = ReadAll(dir_ / "q.yaml");
  ExpectRefused("calibrate --airframe " + (dir_ / "q.yaml").string() + " --out " + (dir_ / "q.yaml").string(),
                {"--out", "would overwrite --airframe"});
  EXPECT_TRUE(before == ReadAll(dir_ / "q.yaml"));
}

TEST_F(OutputPathsCliTest, EachCommandsListHoldsEveryFileItsRunWrites) {
  // Kinematic and rigid-body simulate (the rigid-body run adds tracking and energy figures),
  // and evaluate: each file the run left must be one output::written names.
  for (const std::string args : {"--steps 20 --uavs 3", "--steps 10 --uavs 2 --dynamics rigid-body"}) {
    const fs::path run = Simulate("sim", args);
    const std::set<std::string> files = Tree(run);
    EXPECT_GE(files.size(), 4u) << args;
    for (const std::string& f : files) EXPECT_TRUE(Declared(run, run / f, firetrack::output::written::kSimulate)) << f;
    fs::remove_all(run);
  }
  const fs::path eval = dir_ / "eval";
  const RunOutcome o = Run("evaluate --gains hand-tuned --scenarios train-1 --steps 10 --uavs 3 --out " + eval.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const std::string& f : Tree(eval)) EXPECT_TRUE(Declared(eval, eval / f, firetrack::output::written::kEvaluate)) << f;
  // And a name the list does not hold is not counted as written.
  EXPECT_FALSE(Declared(eval, eval / "scenario.yaml", firetrack::output::written::kEvaluate));
}

TEST_F(OutputPathsCliTest, AnInputInsideOutAtANameTheRunWritesIsRefused) {
  // A gains file named evaluation.csv in evaluate's --out; beside it under another name it
  // is fine.
  fs::create_directory(dir_ / "out");
  fs::copy_file(FIRETRACK_SOURCE_DIR "/models/gains/hand-tuned.yaml", dir_ / "out" / "evaluation.csv");
  ExpectRefused("evaluate --gains " + (dir_ / "out" / "evaluation.csv").string() +
                    " --scenarios train-1 --steps 5 --uavs 2 --out " + (dir_ / "out").string(),
                {"--out", "would overwrite --gains"});
  fs::copy_file(FIRETRACK_SOURCE_DIR "/models/gains/hand-tuned.yaml", dir_ / "out" / "g.yaml");
  const RunOutcome o = Run("evaluate --gains " + (dir_ / "out" / "g.yaml").string() +
                           " --scenarios train-1 --steps 5 --uavs 2 --out " + (dir_ / "out").string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
}

}  // namespace
