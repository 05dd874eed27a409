#include "output/csv_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>

namespace firetrack::output {
namespace {

TEST(CsvWriterTest, HeaderThenRowsOfMixedCells) {
  CsvWriter csv({"scenario", "uav_count", "coverage_final", "crashed"});
  csv.Add("train-1").Add(15).Add(0.973).Add(false).EndRow();
  csv.AddRow({"test-2", 8, 1.0, true});
  EXPECT_EQ(csv.rows(), 2u);
  EXPECT_EQ(csv.text(),
            "scenario,uav_count,coverage_final,crashed\n"
            "train-1,15,0.973,false\n"
            "test-2,8,1,true\n");
}

TEST(CsvWriterTest, DoublesRoundTripBitForBitInShortestForm) {
  const double values[] = {0.1, 1.0 / 3.0, 1e-300, 123456789.125, -2.5e22, 5e-324,
                           std::numeric_limits<double>::max()};
  for (const double v : values) {
    CsvWriter csv({"v"});
    csv.Add(v).EndRow();
    const std::string_view text = csv.text().substr(2);  // after "v\n"
    double back = 0.0;
    std::from_chars(text.data(), text.data() + text.size() - 1, back);
    EXPECT_EQ(back, v) << text;
  }
  CsvWriter csv({"v"});
  csv.Add(0.1).EndRow();
  EXPECT_EQ(csv.text(), "v\n0.1\n");
}

TEST(CsvWriterTest, NonFiniteValuesPrintAsNanAndInf) {
  CsvWriter csv({"a", "b", "c"});
  csv.AddRow({std::nan(""), std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity()});
  EXPECT_EQ(csv.text(), "a,b,c\nnan,inf,-inf\n");
}

TEST(CsvWriterTest, StringsWithCommasQuotesOrNewlinesAreQuoted) {
  CsvWriter csv({"name", "note"});
  csv.AddRow({"a,b", "say \"hi\"\nbye"});
  EXPECT_EQ(csv.text(), "name,note\n\"a,b\",\"say \"\"hi\"\"\nbye\"\n");
}

TEST(CsvWriterTest, WrongCellCountThrowsLogicError) {
  CsvWriter csv({"a", "b"});
  csv.Add(1);
  EXPECT_THROW(csv.EndRow(), std::logic_error);
  csv.Add(2);
  EXPECT_THROW(csv.Add(3), std::logic_error);
  EXPECT_THROW(CsvWriter({}), std::invalid_argument);
}

TEST(CsvWriterTest, SaveWritesTheTextAndRefusesAnOpenRow) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("firetrack_csv_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  CsvWriter csv({"x"});
  csv.Add(1.5).EndRow();
  csv.Save(dir / "t.csv");
  std::ifstream in(dir / "t.csv");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "x\n1.5\n");
  csv.Add(2.0);
  EXPECT_THROW(csv.Save(dir / "u.csv"), std::logic_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace firetrack::output
