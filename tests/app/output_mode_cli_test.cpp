// The modes of what a command creates (docs/outputs.md, "Output directories"): a new --out
// directory, and every missing parent made for it, gets the mode any new directory gets,
// 0777 less the umask, though its files are built in a staging directory that mkdtemp makes
// 0700; its files 0644 less the umask. An existing --out keeps its own mode. Each command that
// stages (simulate, evaluate, replay's page, wind's record) and a resumable one (evolve) is run
// under umask 022 and 077, set in this test process and inherited by the command.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::RunOutcome;

// Sets the process's umask for its life, then restores the one before.
class ScopedUmask {
 public:
  explicit ScopedUmask(mode_t mask) : before_(::umask(mask)) {}
  ~ScopedUmask() { ::umask(before_); }
  ScopedUmask(const ScopedUmask&) = delete;
  ScopedUmask& operator=(const ScopedUmask&) = delete;

 private:
  mode_t before_;
};

mode_t ModeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::stat(p.c_str(), &st), 0) << p;
  return st.st_mode & 07777;
}

std::string Octal(mode_t m) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(m));
  return text;
}

class OutputModeCliTest : public ::testing::TestWithParam<mode_t> {
 protected:
  RunOutcome Run(const std::string& args) { return firetrack::test::RunFiretrack(args, dir_ / "log.txt"); }

  // Every directory in `dirs` has 0777 less the umask; every regular file under the last one
  // (recursively) 0644 less it; and at least `files` files are there.
  void ExpectModes(const std::vector<fs::path>& dirs, std::size_t files) {
    const mode_t mask = GetParam();
    for (const fs::path& d : dirs) {
      ASSERT_TRUE(fs::is_directory(d)) << d;
      EXPECT_EQ(Octal(ModeOf(d)), Octal(0777 & ~mask)) << d;
    }
    std::size_t seen = 0;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dirs.back())) {
      if (e.is_directory()) {
        EXPECT_EQ(Octal(ModeOf(e.path())), Octal(0777 & ~mask)) << e.path();
        continue;
      }
      EXPECT_EQ(Octal(ModeOf(e.path())), Octal(0644 & ~mask)) << e.path();
      ++seen;
    }
    EXPECT_GE(seen, files) << dirs.back();
  }

  const firetrack::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_P(OutputModeCliTest, ANewSimulateOutAndItsNewParentsGetTheUmasksMode) {
  const ScopedUmask mask(GetParam());
  const fs::path out = dir_ / "new" / "a" / "run";
  const RunOutcome o = Run("simulate --scenario train-1 --gains hand-tuned --steps 20 --uavs 3 --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ExpectModes({dir_ / "new", dir_ / "new" / "a", out}, 5);  // metrics, trajectory, final.png/.svg, replay
}

TEST_P(OutputModeCliTest, AReplayPageInANewDirectoryGetsTheUmasksMode) {
  const fs::path run = dir_ / "run";
  {
    const ScopedUmask open(022);
    ASSERT_EQ(Run("simulate --scenario train-1 --gains hand-tuned --steps 20 --uavs 3 --no-replay --out " + run.string())
                  .exit_code,
              0);
  }
  const ScopedUmask mask(GetParam());
  const fs::path page = dir_ / "pages" / "x" / "page.html";
  const RunOutcome o = Run("replay " + run.string() + " --out " + page.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ExpectModes({dir_ / "pages", dir_ / "pages" / "x"}, 1);
  EXPECT_TRUE(fs::is_regular_file(page));
}

TEST_P(OutputModeCliTest, ANewEvaluateOutAndAWindRecordsNewDirectoryGetTheUmasksMode) {
  const ScopedUmask mask(GetParam());
  const fs::path evaluation = dir_ / "eval" / "a" / "b";
  RunOutcome o = Run("evaluate --gains hand-tuned --scenarios train-1 --steps 5 --uavs 3 --out " + evaluation.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ExpectModes({dir_ / "eval", dir_ / "eval" / "a", evaluation}, 1);
  const fs::path record = dir_ / "wind" / "a" / "w.csv";
  o = Run("wind --scenario train-1 --seconds 2 --rate-hz 1 --out " + record.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ExpectModes({dir_ / "wind", dir_ / "wind" / "a"}, 1);
}

TEST_P(OutputModeCliTest, ANewEvolveOutGetsTheUmasksMode) {
  const fs::path experiment = firetrack::test::WriteFile(dir_ / "small.yaml",
                                                         "name: small\nuav_count: 3\nsteps: 40\n"
                                                         "train_scenarios: [train-1]\ntest_scenarios: [test-1]\n"
                                                         "ablation_uav_count: 2\n"
                                                         "optimizer:\n  population: 8\n  generations: 1\n  seed: 7\n");
  const ScopedUmask mask(GetParam());
  const fs::path out = dir_ / "evo" / "a";
  const RunOutcome o = Run("evolve --experiment " + experiment.string() + " --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  ExpectModes({dir_ / "evo", out}, 5);
}

// An --out that exists keeps its mode; the files staged into it get the umask's.
TEST_P(OutputModeCliTest, AnExistingOutKeepsItsOwnMode) {
  const fs::path out = dir_ / "kept";
  fs::create_directory(out);
  ASSERT_EQ(::chmod(out.c_str(), 0750), 0);
  const ScopedUmask mask(GetParam());
  const RunOutcome o = Run("simulate --scenario train-1 --gains hand-tuned --steps 20 --uavs 3 --no-replay --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_EQ(Octal(ModeOf(out)), "0750");
  EXPECT_EQ(Octal(ModeOf(out / "metrics.json")), Octal(0644 & ~GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Umasks, OutputModeCliTest, ::testing::Values(mode_t{022}, mode_t{077}),
                         [](const ::testing::TestParamInfo<mode_t>& info) { return "umask" + Octal(info.param).substr(1); });

}  // namespace
