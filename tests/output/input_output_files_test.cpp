// Input files (config/input_file.hpp: only regular files, capped at 16 MiB) and output
// directories (output/staged_output.hpp: all of a run's files or none).

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "output/atomic_file.hpp"
#include "config/input_file.hpp"
#include "output/staged_output.hpp"
#include "tests/test_support.hpp"

namespace firetrack::output {
namespace {

namespace fs = std::filesystem;
using test::ReadAll;
using test::WriteFile;

std::string InputErrorOf(const std::string& path) {
  try {
    config::ReadInputFile(path, "--scenario");
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "--scenario");
    return e.what();
  }
  ADD_FAILURE() << path << " was read";
  return {};
}

TEST(InputFileTest, ARegularFileIsReadWhole) {
  const test::TempDir dir;
  const std::string text = std::string("name: x\n") + std::string(200000, '#') + "\n";
  EXPECT_EQ(config::ReadInputFile(WriteFile(dir.path() / "s.yaml", text).string()), text);
}

TEST(InputFileTest, DevicesFifosDirectoriesAndMissingFilesAreRefused) {
  const test::TempDir dir;
  const fs::path fifo = dir.path() / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(InputErrorOf(fifo.string()).find("FIFO"), std::string::npos);  // returns at once: never opened
  EXPECT_NE(InputErrorOf("/dev/zero").find("character device"), std::string::npos);
  EXPECT_NE(InputErrorOf(dir.path().string()).find("directory"), std::string::npos);
  EXPECT_NE(InputErrorOf((dir.path() / "none").string()).find("No such file"), std::string::npos);
}

TEST(InputFileTest, TheCapIsSixteenMebibytesExactly) {
  const test::TempDir dir;
  const std::string at_cap(std::size_t{16} << 20, 'x');
  EXPECT_EQ(config::ReadInputFile(WriteFile(dir.path() / "a", at_cap).string()).size(), std::size_t{16} << 20);
  const std::string over = InputErrorOf(WriteFile(dir.path() / "b", at_cap + "y").string());
  EXPECT_NE(over.find("16777217 bytes"), std::string::npos) << over;
  EXPECT_NE(over.find("16 MiB"), std::string::npos) << over;
}

TEST(StagedOutputTest, ANewDirectoryAppearsOnlyAtCommitWithAllItsFiles) {
  const test::TempDir dir;
  const fs::path out = dir.path() / "a" / "b" / "out";
  {
    StagedOutput staged(out.string());
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(staged.dir().parent_path(), out.parent_path());  // same file system: rename
    WriteFileAtomic(staged.dir() / "one.txt", "1");
    EnsureDirectory(staged.dir() / "sub");
    WriteFileAtomic(staged.dir() / "sub" / "two.txt", "2");
    EXPECT_FALSE(fs::exists(out));
    staged.Commit();
  }
  EXPECT_EQ(ReadAll(out / "one.txt"), "1");
  EXPECT_EQ(ReadAll(out / "sub" / "two.txt"), "2");
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().string().find("staging"), std::string::npos) << e.path();
  }
}

TEST(StagedOutputTest, AnUncommittedStageLeavesNothingNotEvenTheParentsItMade) {
  const test::TempDir dir;
  {
    StagedOutput staged((dir.path() / "x" / "y" / "out").string());
    WriteFileAtomic(staged.dir() / "half.txt", "half");
  }  // a failure: never committed
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(StagedOutputTest, IntoAnExistingDirectoryFilesAreReplacedAndOthersKept) {
  const test::TempDir dir;
  const fs::path out = dir.path() / "out";
  fs::create_directories(out / "sub");
  WriteFile(out / "metrics.json", "old");
  WriteFile(out / "notes.txt", "mine");
  WriteFile(out / "sub" / "keep.txt", "keep");
  {
    StagedOutput failed(out.string());
    WriteFileAtomic(failed.dir() / "metrics.json", "half");
  }
  EXPECT_EQ(ReadAll(out / "metrics.json"), "old");  // a failed run changes nothing
  {
    StagedOutput staged(out.string());
    WriteFileAtomic(staged.dir() / "metrics.json", "new");
    EnsureDirectory(staged.dir() / "sub");
    WriteFileAtomic(staged.dir() / "sub" / "fig.png", "png");
    staged.Commit();
  }
  EXPECT_EQ(ReadAll(out / "metrics.json"), "new");
  EXPECT_EQ(ReadAll(out / "notes.txt"), "mine");
  EXPECT_EQ(ReadAll(out / "sub" / "keep.txt"), "keep");
  EXPECT_EQ(ReadAll(out / "sub" / "fig.png"), "png");
  std::size_t entries = 0;
  for ([[maybe_unused]] const fs::directory_entry& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 3u);  // metrics.json, notes.txt, sub: no staging directory left
}

TEST(StagedOutputTest, AnOutThatCannotBeWrittenIsRefusedAtOnce) {
  const test::TempDir dir;
  const fs::path file = WriteFile(dir.path() / "f", "x");
  for (const std::string& out : {(file / "out").string(), file.string(), std::string("/proc/firetrack-out"), std::string()}) {
    try {
      StagedOutput staged(out);
      ADD_FAILURE() << "accepted " << out;
    } catch (const core::InputError& e) {
      EXPECT_EQ(e.key(), "--out") << e.what();
    }
  }
  EXPECT_THROW(CheckWritableDirectory((file / "out").string()), core::InputError);
  CheckWritableDirectory((dir.path() / "ok").string());
  EXPECT_TRUE(fs::is_directory(dir.path() / "ok"));
  EXPECT_TRUE(fs::is_empty(dir.path() / "ok"));  // the probe is gone
}

}  // namespace
}  // namespace firetrack::output
