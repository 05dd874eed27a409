// The workflow functions as a library caller sees them (workflow/commands.hpp): what they
// say goes to the sink a line per call, and what they return is exactly the set of files
// left in --out.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/test_support.hpp"
#include "workflow/commands.hpp"

namespace firetrack::workflow {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> FilesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(WorkflowCommandsTest, SimulateSaysLinesToItsSinkAndReturnsTheFilesItLeft) {
  const test::TempDir dir;
  SimulateRequest r;
  r.scenario = "train-2";
  r.gains = "hand-tuned";
  r.uavs = 3;
  r.steps = 40;
  r.out = (dir.path() / "run").string();
  std::vector<std::string> lines;
  const Written written = Simulate(r, [&lines](const std::string& line) { lines.push_back(line); });
  EXPECT_EQ(written.files, FilesUnder(dir.path() / "run"));
  EXPECT_TRUE(std::find(written.files.begin(), written.files.end(), dir.path() / "run" / "metrics.json") != written.files.end());
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines.front().rfind("firetrack simulate: train-2, 3 UAVs, 40 steps", 0), 0u) << lines.front();
  for (const std::string& line : lines) EXPECT_EQ(line.find('\n'), std::string::npos) << line;
}

TEST(WorkflowCommandsTest, ReplayReturnsThePageItWrote) {
  const test::TempDir dir;
  SimulateRequest s;
  s.scenario = "test-1";
  s.gains = "paper-balanced";
  s.uavs = 2;
  s.steps = 30;
  s.no_replay = true;
  s.out = (dir.path() / "run").string();
  Simulate(s, {});
  ReplayRequest r;
  r.run_dirs = {s.out};
  r.out = (dir.path() / "page.html").string();
  const Written written = Replay(r, {});
  EXPECT_EQ(written.files, std::vector<fs::path>{dir.path() / "page.html"});
  EXPECT_GT(fs::file_size(dir.path() / "page.html"), 1000u);
}

}  // namespace
}  // namespace firetrack::workflow
