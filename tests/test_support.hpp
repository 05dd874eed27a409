// Scaffolding shared by the tests: temporary directories, whole-file reads and writes, and
// running the firetrack executable.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

namespace firetrack::test {

// A fresh directory under the system temp dir, named after the running test and the pid,
// removed (with its contents) when it goes out of scope. Create it while a test runs: in
// the test body, or as a member of a test fixture.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "firetrack_" + std::string(info->test_suite_name()) + "_" +
                       std::string(info->name()) + "_" + std::to_string(::getpid());
    // Parameterised tests have names such as "Prefix/Suite" and "Test/0".
    std::replace(name.begin(), name.end(), '/', '_');
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A PID that names no process: a child that has ended and been reaped.
inline pid_t DeadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(::kill(pid, 0) == -1 && errno == ESRCH) << pid;
  return pid;
}

// The whole content of `path`, byte for byte; empty if it cannot be read.
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes `text` to `path`, replacing any content; returns `path`.
inline std::filesystem::path WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct RunOutcome {
  int exit_code;
  std::string output;  // stdout and stderr
};

// Runs the firetrack executable with `args` (a shell command line fragment), its stdout and
// stderr redirected to `log_path`.
inline RunOutcome RunFiretrack(const std::string& args, const std::filesystem::path& log_path) {
  const std::string cmd =
      std::string(FIRETRACK_BINARY) + " " + args + " > " + log_path.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), ReadAll(log_path)};
}

}  // namespace firetrack::test
