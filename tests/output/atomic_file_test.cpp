#include "output/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iterator>
#include <string>

#include "core/error.hpp"
#include "tests/test_support.hpp"

namespace firetrack::output {
namespace {

namespace fs = std::filesystem;
using test::ReadAll;
using test::TempDir;

int CountEntries(const fs::path& dir) {
  return static_cast<int>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFileTest, ContentRoundTripsByteForByte) {
  TempDir dir;
  const fs::path file = dir.path() / "metrics.json";
  const std::string content = std::string("{\"a\": 1}\n") + '\0' + "\r\n\xff tail";
  WriteFileAtomic(file, content);
  EXPECT_EQ(ReadAll(file), content);
  EXPECT_EQ(CountEntries(dir.path()), 1) << "the temporary file must be gone";
}

TEST(AtomicFileTest, EmptyContentGivesAnEmptyFile) {
  TempDir dir;
  const fs::path file = dir.path() / "empty.csv";
  WriteFileAtomic(file, "");
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(fs::file_size(file), 0u);
}

TEST(AtomicFileTest, AnExistingFileIsReplaced) {
  TempDir dir;
  const fs::path file = dir.path() / "trajectory.csv";
  WriteFileAtomic(file, "old content that is longer than the new one\n");
  WriteFileAtomic(file, "new\n");
  EXPECT_EQ(ReadAll(file), "new\n");
  EXPECT_EQ(CountEntries(dir.path()), 1);
}

TEST(AtomicFileTest, TempFileSitsBesideTheTargetAndNamesThePid) {
  const fs::path temp = TempPathFor(fs::path("/some/dir/final.png"));
  EXPECT_EQ(temp.parent_path(), fs::path("/some/dir"));
  EXPECT_EQ(temp.filename().string(), "final.png.tmp-" + std::to_string(::getpid()));
}

TEST(AtomicFileTest, WritingIntoAMissingDirectoryThrowsRunErrorAndLeavesNoTemp) {
  TempDir dir;
  const fs::path missing = dir.path() / "no_such_dir";
  const fs::path file = missing / "metrics.json";
  try {
    WriteFileAtomic(file, "x");
    FAIL() << "expected core::RunError";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_FALSE(fs::exists(TempPathFor(file)));
  EXPECT_EQ(CountEntries(dir.path()), 0);
}

TEST(AtomicFileTest, RenameOntoADirectoryThrowsAndRemovesTheTemp) {
  TempDir dir;
  const fs::path target = dir.path() / "occupied";
  fs::create_directories(target / "child");  // a non-empty directory cannot be replaced
  EXPECT_THROW(WriteFileAtomic(target, "x"), core::RunError);
  EXPECT_FALSE(fs::exists(TempPathFor(target)));
  EXPECT_TRUE(fs::is_directory(target));
}

TEST(AtomicFileTest, EnsureDirectoryCreatesParentsAndAcceptsAnExistingOne) {
  TempDir dir;
  const fs::path nested = dir.path() / "a" / "b" / "c";
  EnsureDirectory(nested);
  EXPECT_TRUE(fs::is_directory(nested));
  EXPECT_NO_THROW(EnsureDirectory(nested));
}

TEST(AtomicFileTest, EnsureDirectoryOverAFileThrowsRunErrorNamingIt) {
  TempDir dir;
  const fs::path file = dir.path() / "plain_file";
  WriteFileAtomic(file, "x");
  try {
    EnsureDirectory(file);
    FAIL() << "expected core::RunError";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace firetrack::output
