// `mpirun -np 3 firetrack ...` (docs/design.md section 16): the batch commands give the bits of
// `--threads 1`, bad input ends every rank with exit 2 and one message, a killed or hung
// worker ends the job naming its rank, and the checkpoint it leaves resumes to the bits of
// an uninterrupted run. Runs when the build has MPI (FIRETRACK_HAVE_MPI) and mpirun exists.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::ReadAll;
using firetrack::test::RunOutcome;
using firetrack::test::TempDir;
using firetrack::test::WriteFile;
using Clock = std::chrono::steady_clock;

#ifdef FIRETRACK_MPIEXEC
constexpr const char* kMpiexec = FIRETRACK_MPIEXEC;
#else
constexpr const char* kMpiexec = "";
#endif

// The launcher line: three ranks on this 2-core machine (hence --oversubscribe), as root in CI.
std::string Mpirun(int ranks = 3) {
  return std::string(kMpiexec) + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " " +
         FIRETRACK_BINARY;
}

RunOutcome Shell(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  return {WEXITSTATUS(status), ReadAll(log)};
}

// How often `needle` occurs in `text`.
std::size_t Count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// `text` without the last comma-separated field of each line (generations.csv's wall time).
std::string WithoutLastColumn(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// An experiment small enough for a test: 8 individuals, 10 UAVs, two training fires.
std::string SmallExperiment(int steps, int generations) {
  return "name: small\nuav_count: 10\nsteps: " + std::to_string(steps) +
         "\ndt_s: 1.0\ntrain_scenarios: [train-1, train-3]\ntest_scenarios: [test-1]\nablation_uav_count: 5\n"
         "optimizer:\n  population: 8\n  generations: " + std::to_string(generations) +
         "\n  seed: 4\n  initial_gains: [hand-tuned]\n";
}

class MpiCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
#ifndef FIRETRACK_HAVE_MPI
    GTEST_SKIP() << "this build has no MPI";
#endif
    if (std::string(kMpiexec).empty() || !fs::exists(kMpiexec)) GTEST_SKIP() << "no mpirun";
  }
  TempDir temp_;
  const fs::path dir_ = temp_.path();
};

// Starts `command` in the background; returns its pid (the launcher's).
pid_t Spawn(const std::string& command, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + command + " > " + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// The pid of the process started by `launcher` as MPI rank `rank`, or 0.
pid_t RankPid(pid_t launcher, int rank) {
  const std::string tag = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    long long ppid = 0;
    if (!(stat >> pid >> comm >> state >> ppid) || ppid != launcher) continue;
    const std::string environ = ReadAll(e.path() / "environ");
    if (environ.find(tag + '\0') != std::string::npos) return static_cast<pid_t>(std::stoll(name));
  }
  return 0;
}

// Waits until `file` exists and holds `needle` (or 60 s pass).
bool WaitFor(const fs::path& file, const std::string& needle) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < deadline) {
    if (ReadAll(file).find(needle) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST_F(MpiCliTest, EvaluateOnThreeRanksGivesTheBitsOfOneThreadKinematicAndRigidBody) {
  for (const std::string& flight : {std::string("--uavs 6 --steps 400"),
                                   std::string("--uavs 3 --steps 40 --dynamics rigid-body")}) {
    const std::string args = " evaluate --gains hand-tuned --scenarios train-1,test-2 " + flight + " --out ";
    const RunOutcome one = Shell(std::string(FIRETRACK_BINARY) + args + (dir_ / "t1").string() + " --threads 1",
                               dir_ / "log1");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    const RunOutcome three = Shell(Mpirun() + args + (dir_ / "r3").string(), dir_ / "log3");
    ASSERT_EQ(three.exit_code, 0) << three.output;
    const std::string expected = ReadAll(dir_ / "t1" / "evaluation.csv");
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(ReadAll(dir_ / "r3" / "evaluation.csv"), expected) << flight;
    // One voice: rank 0's lines only (the workers print nothing).
    EXPECT_EQ(Count(three.output, "wrote "), 1u) << three.output;
    fs::remove_all(dir_ / "t1");
    fs::remove_all(dir_ / "r3");
  }
}

TEST_F(MpiCliTest, EvolveOnThreeRanksGivesTheFrontOfOneThread) {
  const fs::path experiment = WriteFile(dir_ / "e.yaml", SmallExperiment(300, 3));
  const std::string args = " evolve --experiment " + experiment.string() + " --out ";
  ASSERT_EQ(Shell(std::string(FIRETRACK_BINARY) + args + (dir_ / "t1").string() + " --threads 1", dir_ / "l1").exit_code, 0);
  const RunOutcome three = Shell(Mpirun() + args + (dir_ / "r3").string(), dir_ / "l3");
  ASSERT_EQ(three.exit_code, 0) << three.output;
  for (const char* file : {"front.csv", "population.csv", "balanced.yaml", "front.svg"}) {
    const std::string expected = ReadAll(dir_ / "t1" / file);
    ASSERT_FALSE(expected.empty()) << file;
    EXPECT_EQ(ReadAll(dir_ / "r3" / file), expected) << file << "\n" << three.output;
  }
  // Every column but the wall time.
  EXPECT_EQ(WithoutLastColumn(ReadAll(dir_ / "r3" / "generations.csv")),
            WithoutLastColumn(ReadAll(dir_ / "t1" / "generations.csv")));
  EXPECT_TRUE(fs::exists(dir_ / "r3" / "done"));
}

TEST_F(MpiCliTest, AStudyOnThreeRanksGivesTheFilesOfOneThread) {
  const std::string args = " sensitivity --study gains-morris --trajectories 2 --steps 200 --out ";
  ASSERT_EQ(Shell(std::string(FIRETRACK_BINARY) + args + (dir_ / "t1").string() + " --threads 1", dir_ / "l1").exit_code, 0);
  const RunOutcome three = Shell(Mpirun() + args + (dir_ / "r3").string(), dir_ / "l3");
  ASSERT_EQ(three.exit_code, 0) << three.output;
  for (const char* file : {"results.csv", "indices.csv", "samples.csv", "problem.json", "checkpoint.txt"}) {
    const std::string expected = ReadAll(dir_ / "t1" / file);
    ASSERT_FALSE(expected.empty()) << file;
    EXPECT_EQ(ReadAll(dir_ / "r3" / file), expected) << file;
  }
}

TEST_F(MpiCliTest, BadInputEndsEveryRankWithExit2AndOneMessage) {
  const fs::path bad_study = WriteFile(dir_ / "bad.yaml", "method: morris\nmodel: gains\nsurprise: 1\n");
  const std::vector<std::string> cases = {
      Mpirun() + " evaluate --gains no-such-gains --scenarios train-1 --out " + (dir_ / "out").string(),
      Mpirun() + " sensitivity --study " + bad_study.string() + " --out " + (dir_ / "out").string(),
      Mpirun() + " evolve --population 9 --out " + (dir_ / "out").string(),
      "FIRETRACK_MPI_TIMEOUT_S=soon " + Mpirun() + " evaluate --gains hand-tuned --out " + (dir_ / "out").string(),
      Mpirun() + " simulate --scenario train-1 --gains hand-tuned --out " + (dir_ / "out").string(),
  };
  for (const std::string& c : cases) {
    const RunOutcome o = Shell(c, dir_ / "log");
    EXPECT_EQ(o.exit_code, 2) << c << "\n" << o.output;
    EXPECT_EQ(Count(o.output, "firetrack: error: "), 1u) << c << "\n" << o.output;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << c;
  }
}

TEST_F(MpiCliTest, AKilledWorkerEndsTheJobNamingItsRankAndAThreadedResumeGivesTheUninterruptedFront) {
  const fs::path experiment = WriteFile(dir_ / "e.yaml", SmallExperiment(2500, 6));
  const std::string args = " evolve --experiment " + experiment.string() + " --out ";
  ASSERT_EQ(Shell(std::string(FIRETRACK_BINARY) + args + (dir_ / "straight").string() + " --threads 2", dir_ / "l1").exit_code, 0);
  const fs::path killed = dir_ / "killed";
  const pid_t launcher = Spawn(Mpirun() + args + killed.string(), dir_ / "l2");
  ASSERT_TRUE(WaitFor(killed / "generations.csv", "\n1,")) << ReadAll(dir_ / "l2");
  const pid_t worker = RankPid(launcher, 2);
  ASSERT_GT(worker, 0);
  kill(worker, SIGKILL);
  const auto killed_at = Clock::now();
  int status = 0;
  waitpid(launcher, &status, 0);
  const double ended_after_s = std::chrono::duration<double>(Clock::now() - killed_at).count();
  EXPECT_LT(ended_after_s, 60.0);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string log = ReadAll(dir_ / "l2");
  EXPECT_NE(log.find("rank 2"), std::string::npos) << log;
  ASSERT_FALSE(fs::exists(killed / "done"));
  const RunOutcome resumed = Shell(std::string(FIRETRACK_BINARY) + args + killed.string() + " --threads 2 --resume",
                                 dir_ / "l3");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(resumed.output.find("resuming after generation 0\n"), std::string::npos) << resumed.output;
  for (const char* file : {"front.csv", "population.csv", "balanced.yaml"}) {
    EXPECT_EQ(ReadAll(killed / file), ReadAll(dir_ / "straight" / file)) << file;
  }
}

TEST_F(MpiCliTest, AHungWorkerIsNoticedByRankZeroWhichExits1NamingItAndAStudyResumesUnderMpi) {
  const std::string args = " sensitivity --study gains-morris --trajectories 4 --steps 1000 --out ";
  ASSERT_EQ(Shell(std::string(FIRETRACK_BINARY) + args + (dir_ / "straight").string() + " --threads 2", dir_ / "l1").exit_code, 0);
  const fs::path hung = dir_ / "hung";
  const pid_t launcher = Spawn("env FIRETRACK_MPI_TIMEOUT_S=2 " + Mpirun() + args + hung.string(), dir_ / "l2");
  ASSERT_TRUE(WaitFor(hung / "checkpoint.txt", "firetrack-study-checkpoint")) << ReadAll(dir_ / "l2");
  const pid_t worker = RankPid(launcher, 1);
  ASSERT_GT(worker, 0);
  kill(worker, SIGSTOP);  // alive, but silent: mpirun sees nothing wrong
  const auto stopped_at = Clock::now();
  int status = 0;
  waitpid(launcher, &status, 0);
  const double ended_after_s = std::chrono::duration<double>(Clock::now() - stopped_at).count();
  EXPECT_LT(ended_after_s, 30.0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string log = ReadAll(dir_ / "l2");
  EXPECT_NE(log.find("rank 1: sent nothing for 2 s"), std::string::npos) << log;
  ASSERT_FALSE(fs::exists(hung / "done"));
  const RunOutcome resumed = Shell(Mpirun() + args + hung.string() + " --resume", dir_ / "l3");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  for (const char* file : {"results.csv", "indices.csv", "samples.csv", "problem.json"}) {
    EXPECT_EQ(ReadAll(hung / file), ReadAll(dir_ / "straight" / file)) << file;
  }
}

}  // namespace
