// Runs stopped from outside (issue 22): SIGTERM, SIGINT or SIGHUP while a run stages its
// outputs removes what it staged, says so, and ends the run with the signal's own status; a
// file-size limit (`ulimit -f`) fails the run with one message instead of SIGXFSZ; what a
// run killed without a chance to clean (SIGKILL) left is removed by the next run into the
// same --out, and what a live run owns is kept. Every child is the firetrack executable,
// started here with fork and exec so that its signals and limits are exactly as set.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kPatience = std::chrono::seconds(120);  // a loaded machine; the runs take seconds
constexpr rlim_t kNoLimit = RLIM_INFINITY;

// Starts firetrack with `args`, stdout and stderr into `log`, the stop signals and SIGXFSZ
// at their default action, nothing blocked, and at most `file_limit` bytes per file.
pid_t Start(const std::vector<std::string>& args, const fs::path& log, rlim_t file_limit = kNoLimit) {
  std::vector<std::string> words{FIRETRACK_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const std::string log_path = log.string();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // The child: async-signal-safe calls only until exec.
  const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) ::_exit(126);
  ::dup2(fd, STDOUT_FILENO);
  ::dup2(fd, STDERR_FILENO);
  ::close(fd);
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGXFSZ}) ::sigaction(sig, &action, nullptr);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (file_limit != kNoLimit) {
    const rlimit limit{file_limit, file_limit};
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

// Waits for the child; kills it (and fails) if it has not ended within kPatience.
int Wait(pid_t pid) {
  const auto deadline = Clock::now() + kPatience;
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > deadline) {
      ADD_FAILURE() << "firetrack (pid " << pid << ") did not end within " << kPatience.count() << " s";
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status;
}

std::string Describe(int status) {
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "exit code " + std::to_string(WEXITSTATUS(status));
}

// Death by `sig`, or the status a shell reports for it (128 + sig).
bool DiedOf(int status, int sig) {
  return (WIFSIGNALED(status) && WTERMSIG(status) == sig) || (WIFEXITED(status) && WEXITSTATUS(status) == 128 + sig);
}

// Whether an entry of `dir` whose name holds `part` appears within kPatience (or the child
// ends first).
bool AwaitEntry(const fs::path& dir, const std::string& part, pid_t child) {
  const auto deadline = Clock::now() + kPatience;
  while (Clock::now() < deadline) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename().string().find(part) != std::string::npos) return true;
    }
    if (::kill(child, 0) != 0) return false;
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return false;  // ended (and reaped): nothing to stop
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// The temporaries under `dir`: staging and probe directories and `.tmp-` files.
std::vector<fs::path> Temporaries(const fs::path& dir) {
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    for (const char* tag : {"firetrack-staging", "firetrack-probe", ".tmp-"}) {
      if (name.find(tag) != std::string::npos) found.push_back(e.path());
    }
  }
  return found;
}

std::string SignalName(int sig) { return sig == SIGTERM ? "SIGTERM" : sig == SIGINT ? "SIGINT" : "SIGHUP"; }

class StopSignalTest : public ::testing::TestWithParam<int> {};

TEST_P(StopSignalTest, ASimulationStoppedWhileStagingRemovesItsStagingDirectoryAndDiesOfTheSignal) {
  const int sig = GetParam();
  const firetrack::test::TempDir temp;
  const fs::path out = temp.path() / "out", log = temp.path() / "log.txt";
  // Rigid-body flight of 6000 steps: about 10 s of simulation after the staging directory
  // appears, long enough to be stopped in the middle.
  const pid_t pid = Start({"simulate", "--scenario", "train-1", "--gains", "hand-tuned", "--dynamics", "rigid-body",
                           "--uavs", "2", "--steps", "6000", "--out", out.string()},
                          log);
  ASSERT_TRUE(AwaitEntry(temp.path(), ".out.firetrack-staging-", pid)) << firetrack::test::ReadAll(log);
  ASSERT_EQ(::kill(pid, sig), 0);
  const int status = Wait(pid);
  const std::string output = firetrack::test::ReadAll(log);
  EXPECT_TRUE(DiedOf(status, sig)) << Describe(status) << "\n" << output;
  EXPECT_NE(output.find("firetrack: stopped by " + SignalName(sig) + "; removed what this run had staged: "),
            std::string::npos)
      << output;
  EXPECT_NE(output.find(".out.firetrack-staging-"), std::string::npos) << output;  // it names the directory
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Temporaries(temp.path()), std::vector<fs::path>{});
}

INSTANTIATE_TEST_SUITE_P(Signals, StopSignalTest, ::testing::Values(SIGTERM, SIGINT, SIGHUP),
                         [](const ::testing::TestParamInfo<int>& info) { return SignalName(info.param); });

TEST(SignalCliTest, AnEvolutionStoppedBySigtermKeepsItsCheckpointAndLeavesNoTemporaryFile) {
  const firetrack::test::TempDir temp;
  const fs::path out = temp.path() / "out", log = temp.path() / "log.txt";
  // A checkpoint every generation (about 0.1 s each): the signal comes at any point of the
  // cycle, during a write and its rename too.
  const pid_t pid = Start({"evolve", "--generations", "1000", "--population", "8", "--steps", "50", "--threads", "1",
                           "--out", out.string()},
                          log);
  ASSERT_TRUE(AwaitEntry(out, "checkpoint.txt", pid)) << firetrack::test::ReadAll(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // a generation or two later
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  const int status = Wait(pid);
  const std::string output = firetrack::test::ReadAll(log);
  EXPECT_TRUE(DiedOf(status, SIGTERM)) << Describe(status) << "\n" << output;
  EXPECT_NE(output.find("firetrack: stopped by SIGTERM; "), std::string::npos) << output;
  EXPECT_TRUE(fs::exists(out / "checkpoint.txt"));  // resumable
  EXPECT_FALSE(fs::exists(out / "done"));           // and not complete
  EXPECT_EQ(Temporaries(temp.path()), std::vector<fs::path>{});
}

TEST(SignalCliTest, LeftoversOfADeadRunAreRemovedByTheNextRunAndThoseOfALiveOneKept) {
  const firetrack::test::TempDir temp;
  const fs::path& d = temp.path();
  const std::string dead = std::to_string(firetrack::test::DeadPid()), live = std::to_string(::getpid());
  const fs::path out = d / "out";
  const auto dir = [](const fs::path& p) {
    fs::create_directories(p);
    firetrack::test::WriteFile(p / "trajectory.csv", "step\n");
    return p;
  };
  const auto file = [](const fs::path& p) { return firetrack::test::WriteFile(p, "half a file"); };
  // Leftovers of the dead run: beside --out, inside it, its temporary files.
  const std::vector<fs::path> removed{dir(d / (".out.firetrack-staging-" + dead + "-abc123")),
                                      dir(out / (".firetrack-staging-" + dead + "-Zz09aB")),
                                      dir(out / (".firetrack-probe-" + dead + "-q1w2e3")),
                                      file(out / ("metrics.json.tmp-" + dead))};
  // Kept: the live run's, another output's, and names that only look like ours.
  const std::vector<fs::path> kept{dir(d / (".out.firetrack-staging-" + live + "-abc123")),
                                   dir(d / (".other.firetrack-staging-" + dead + "-abc123")),
                                   file(out / ("metrics.json.tmp-" + live)),
                                   file(out / ("notes.tmp-" + dead + "x")),
                                   dir(out / (".firetrack-staging-" + dead + "-abc")),
                                   dir(out / ("figures.tmp-" + dead)),
                                   file(d / ("s.yaml.tmp-" + dead))};  // beside --out: not in it
  const fs::path log = d / "log.txt";
  const int status = Wait(Start({"simulate", "--scenario", "train-1", "--gains", "hand-tuned", "--steps", "20",
                                 "--out", out.string()},
                                log));
  const std::string output = firetrack::test::ReadAll(log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << Describe(status) << "\n" << output;
  EXPECT_NE(output.find("firetrack: removed what a killed run left: "), std::string::npos) << output;
  for (const fs::path& p : removed) {
    EXPECT_FALSE(fs::exists(p)) << p;
    EXPECT_NE(output.find(p.string()), std::string::npos) << p << " not named in: " << output;
  }
  for (const fs::path& p : kept) EXPECT_TRUE(fs::exists(p)) << p;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  // evolve keeps its checkpoint in --out: a dead run's checkpoint.txt.tmp-PID goes too.
  const fs::path evolved = d / "evolved";
  fs::create_directories(evolved);
  const fs::path stale = file(evolved / ("checkpoint.txt.tmp-" + dead));
  const fs::path mine = file(evolved / ("checkpoint.txt.tmp-" + live));
  const int evolve_status = Wait(Start({"evolve", "--generations", "1", "--population", "8", "--steps", "20",
                                        "--threads", "1", "--out", evolved.string()},
                                       log));
  ASSERT_TRUE(WIFEXITED(evolve_status) && WEXITSTATUS(evolve_status) == 0) << firetrack::test::ReadAll(log);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(mine));
}

TEST(SignalCliTest, AFileSizeLimitFailsTheRunWithOneMessageNamingTheFileAndLeavesNothing) {
  const firetrack::test::TempDir temp;
  const fs::path out = temp.path() / "out", log = temp.path() / "log.txt";
  // 32 KiB per file: trajectory.csv of 15 UAVs x 200 steps is about ten times that. SIGXFSZ
  // is at its default action in the child: firetrack itself must ignore it.
  constexpr rlim_t kLimit = 32 * 1024;
  const int status = Wait(Start({"simulate", "--scenario", "train-1", "--gains", "hand-tuned", "--steps", "200", "--out",
                                 out.string()},
                                log, kLimit));
  const std::string output = firetrack::test::ReadAll(log);
  ASSERT_TRUE(WIFEXITED(status)) << Describe(status) << " (153 would be SIGXFSZ's)\n" << output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  std::size_t messages = 0;
  for (std::size_t at = output.find("firetrack: "); at != std::string::npos; at = output.find("firetrack: ", at + 1)) {
    ++messages;
  }
  EXPECT_EQ(messages, 1u) << output;
  // The file named is the one the run was to leave in --out, not its staging copy.
  EXPECT_NE(output.find("firetrack: run failed: cannot write '" + out.string() + "/trajectory.csv': File too large"),
            std::string::npos)
      << output;
  EXPECT_EQ(output.find("firetrack-staging"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Temporaries(temp.path()), std::vector<fs::path>{});
}

}  // namespace
