// The registry of what a stop signal removes (output/signal_cleanup.hpp): the temporaries of
// StagedOutput and WriteFileAtomic are registered exactly while they exist, their names
// carry the PID, and only names of our own patterns whose PID is dead count as leftovers.
// The signals themselves: tests/app/signal_cli_test.cpp.

#include "output/signal_cleanup.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <string>
#include <vector>

#include "output/atomic_file.hpp"
#include "output/staged_output.hpp"
#include "tests/test_support.hpp"

namespace firetrack::output {
namespace {

namespace fs = std::filesystem;

bool Registered(const fs::path& p) {
  const std::vector<fs::path> all = RegisteredCleanups();
  return std::find(all.begin(), all.end(), p) != all.end();
}

TEST(SignalCleanupTest, ARegistrationLastsUntilReleasedOrDestroyedAndMovesWithItsOwner) {
  const fs::path a = "/nowhere/a", b = "/nowhere/b";
  {
    SignalCleanup first(a, SignalCleanup::Kind::kTree);
    EXPECT_TRUE(Registered(a));
    SignalCleanup moved = std::move(first);
    EXPECT_TRUE(Registered(a));
    SignalCleanup second(b, SignalCleanup::Kind::kEmptyDirectory);
    second.Release();
    EXPECT_FALSE(Registered(b));
  }
  EXPECT_FALSE(Registered(a));
}

TEST(SignalCleanupTest, AStagedOutputRegistersItsStagingDirectoryAndParentsUntilCommit) {
  const test::TempDir temp;
  const fs::path out = temp.path() / "new" / "out";
  {
    StagedOutput staged(out.string());
    EXPECT_TRUE(Registered(staged.dir()));
    EXPECT_TRUE(Registered(temp.path() / "new"));  // a parent it created
    // The name carries this process's PID.
    EXPECT_EQ(LeftoverPid(staged.dir().filename().string(), "out"), ::getpid()) << staged.dir();
    WriteFileAtomic(staged.dir() / "metrics.json", "{}\n");
    EXPECT_FALSE(Registered(TempPathFor(staged.dir() / "metrics.json")));  // renamed: released
    const fs::path stage = staged.dir();
    staged.Commit();
    EXPECT_FALSE(Registered(stage));
    EXPECT_FALSE(Registered(temp.path() / "new"));
  }
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  // Uncommitted: removed by the destructor, and unregistered with it.
  fs::path stage;
  {
    StagedOutput staged(out.string());
    stage = staged.dir();
    EXPECT_EQ(LeftoverPid(stage.filename().string()), ::getpid()) << stage;  // inside the existing out
  }
  EXPECT_FALSE(fs::exists(stage));
  EXPECT_FALSE(Registered(stage));
}

TEST(SignalCleanupTest, AMessageNamesTheFileTheRunWasToLeaveNotItsStagingCopy) {
  EXPECT_EQ(ShownPath("/tmp/.fz.firetrack-staging-10994-abrsup/trajectory.csv"), fs::path("/tmp/fz/trajectory.csv"));
  EXPECT_EQ(ShownPath("out/.firetrack-staging-7-Ab12cd/figs/final.png"), fs::path("out/figs/final.png"));
  for (const char* plain : {"out/trajectory.csv", "/a/.hidden/b", "/a/firetrack-staging-1-abcdef/x"}) {
    EXPECT_EQ(ShownPath(plain), fs::path(plain)) << plain;
  }
}

TEST(SignalCleanupTest, LeftoverNamesAreOurPatternsExactly) {
  EXPECT_EQ(LeftoverPid(".firetrack-staging-123-aB3dE9"), 123);
  EXPECT_EQ(LeftoverPid(".firetrack-probe-7-000000"), 7);
  EXPECT_EQ(LeftoverPid("checkpoint.txt.tmp-4242"), 4242);
  EXPECT_EQ(LeftoverPid(".out.firetrack-staging-99-zzzzzz", "out"), 99);
  for (const char* name : {"", ".tmp-5", "x.tmp-", "x.tmp-0", "x.tmp-12a", "x.tmp--1", "x.tmp-12345678901",
                           ".firetrack-staging-abcdef",      // an older version's name: no PID to check
                           ".firetrack-staging-12-abc",      // not mkdtemp's six characters
                           ".firetrack-staging-12-abc_ef",   // not a letter or digit
                           ".firetrack-staging--abcdef", ".firetrack-stagingx12-abcdef"}) {
    EXPECT_EQ(LeftoverPid(name), std::nullopt) << name;
  }
  // Beside --out, only that output's staging directories.
  EXPECT_EQ(LeftoverPid(".other.firetrack-staging-99-zzzzzz", "out"), std::nullopt);
  EXPECT_EQ(LeftoverPid("out.tmp-99", "out"), std::nullopt);
  EXPECT_EQ(LeftoverPid(".firetrack-staging-99-zzzzzz", "out"), std::nullopt);
  // The patterns the writers use read back.
  std::string staging = StagingDirPattern("run");
  staging.replace(staging.size() - 6, 6, "Ab12Cd");
  EXPECT_EQ(LeftoverPid(staging, "run"), ::getpid()) << staging;
  std::string probe = ProbeDirPattern();
  probe.replace(probe.size() - 6, 6, "Ab12Cd");
  EXPECT_EQ(LeftoverPid(probe), ::getpid()) << probe;
  EXPECT_EQ(LeftoverPid(TempPathFor("front.png").filename().string()), ::getpid());
}

TEST(SignalCleanupTest, OnlyTheLeftoversOfDeadProcessesAreRemoved) {
  const test::TempDir temp;
  const fs::path out = temp.path() / "out";
  fs::create_directories(out);
  const std::string dead = std::to_string(firetrack::test::DeadPid()), live = std::to_string(::getpid());
  const auto dir = [](const fs::path& p) {
    fs::create_directories(p / "sub");
    return p;
  };
  const auto file = [](const fs::path& p) { return test::WriteFile(p, "partial"); };
  std::vector<fs::path> expected{dir(temp.path() / (".out.firetrack-staging-" + dead + "-abcdef")),
                                 dir(out / (".firetrack-staging-" + dead + "-abcdef")),
                                 file(out / ("a.csv.tmp-" + dead))};
  const std::vector<fs::path> kept{dir(temp.path() / (".out.firetrack-staging-" + live + "-abcdef")),
                                   file(out / ("a.csv.tmp-" + live)), dir(out / ("d.tmp-" + dead)),
                                   file(out / (".firetrack-staging-" + dead + "-abcdef2")),
                                   file(temp.path() / ("a.csv.tmp-" + dead))};
  std::vector<fs::path> removed = RemoveLeftovers(out);
  std::sort(removed.begin(), removed.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(removed, expected);
  for (const fs::path& p : expected) EXPECT_FALSE(fs::exists(p)) << p;
  for (const fs::path& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_TRUE(RemoveLeftovers(out).empty());  // nothing more the second time
}

}  // namespace
}  // namespace firetrack::output
