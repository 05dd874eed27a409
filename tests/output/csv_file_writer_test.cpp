// CsvFileWriter (output/csv_file_writer.hpp): the bytes CsvWriter gives for the same rows,
// whatever the block size, and write failures as core::RunError naming the file.

#include "output/csv_file_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "output/csv_writer.hpp"
#include "tests/test_support.hpp"

namespace firetrack::output {
namespace {

namespace fs = std::filesystem;

// Row i of the tables below: a mix of cells, numbers that need all 17 digits among them.
void AddRowTo(CsvWriter& csv, int i) {
  csv.AddRow({i, 0.1 * i, i % 2 == 0, i % 3 == 0 ? "a,b" : "c", -1.0 / (i + 3.0)});
}
void AddRowTo(CsvFileWriter& csv, int i) {
  csv.AddRow({i, 0.1 * i, i % 2 == 0, i % 3 == 0 ? "a,b" : "c", -1.0 / (i + 3.0)});
}

const std::vector<std::string> kHeader{"i", "x", "even", "label", "y"};

TEST(CsvFileWriterTest, TheFileHoldsCsvWritersBytesForAnyBlockSize) {
  const firetrack::test::TempDir temp;
  CsvWriter reference(kHeader);
  for (int i = 0; i < 23; ++i) AddRowTo(reference, i);
  for (const std::size_t block : {std::size_t{1}, std::size_t{4}, std::size_t{23}, std::size_t{100}}) {
    std::string name = "t";  // appended: GCC 12 warns falsely (-Wrestrict) on "t" + std::string
    name.append(std::to_string(block)).append(".csv");
    const fs::path path = temp.path() / name;
    CsvFileWriter csv(path, kHeader, block);
    for (int i = 0; i < 23; ++i) AddRowTo(csv, i);
    csv.Close();
    EXPECT_EQ(csv.rows(), 23u);
    EXPECT_EQ(csv.bytes(), reference.text().size());
    EXPECT_EQ(firetrack::test::ReadAll(path), reference.text()) << "block " << block;
  }
}

TEST(CsvFileWriterTest, AnEmptyTableIsItsHeaderLineAndNonFiniteValuesAreCsvWriters) {
  const firetrack::test::TempDir temp;
  {
    CsvFileWriter csv(temp.path() / "empty.csv", {"a", "b"});
    csv.Close();
    csv.Close();  // a second Close does nothing
  }
  EXPECT_EQ(firetrack::test::ReadAll(temp.path() / "empty.csv"), "a,b\n");
  CsvFileWriter csv(temp.path() / "nan.csv", {"v"});
  csv.AddRow({std::nan("")});
  csv.AddRow({-std::numeric_limits<double>::infinity()});
  csv.Close();
  EXPECT_EQ(firetrack::test::ReadAll(temp.path() / "nan.csv"), "v\nnan\n-inf\n");
}

TEST(CsvFileWriterTest, ARowOfTheWrongWidthOrAfterCloseIsRefused) {
  const firetrack::test::TempDir temp;
  CsvFileWriter csv(temp.path() / "w.csv", {"a", "b"});
  EXPECT_THROW(csv.AddRow({1.0}), std::logic_error);
  EXPECT_THROW(csv.AddRow({1.0, 2.0, 3.0}), std::logic_error);
  csv.Close();
  EXPECT_THROW(csv.AddRow({1.0, 2.0}), std::logic_error);
  EXPECT_THROW(CsvFileWriter(temp.path() / "x.csv", {}), std::invalid_argument);
  EXPECT_THROW(CsvFileWriter(temp.path() / "y.csv", {"a"}, 0), std::invalid_argument);
}

TEST(CsvFileWriterTest, AFileThatCannotBeCreatedIsARunErrorNamingIt) {
  const firetrack::test::TempDir temp;
  const fs::path path = temp.path() / "missing" / "w.csv";
  try {
    CsvFileWriter csv(path, {"a"});
    FAIL() << "no error";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace firetrack::output
