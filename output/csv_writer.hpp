#pragma once
// A CSV table built in memory and saved atomically (docs/design.md section 14: trajectory.csv,
// evaluation.csv, generations.csv, front.csv, ...).
//
// Cells are appended to the current row with Add(...) and the row is closed with EndRow():
//
//   CsvWriter csv({"step", "uav", "x_m"});
//   csv.Add(12).Add(3).Add(101.25).EndRow();
//   csv.AddRow({"train-1", 15, 0.973});   // or a whole row at once
//   csv.Save(out / "trajectory.csv");
//
// Doubles are printed in the shortest form that reads back bit-identical (std::to_chars),
// so "0.1" stays "0.1" and every value round-trips; non-finite values print as "nan",
// "inf", "-inf". Strings are quoted (RFC 4180) only when they hold a comma, a quote or a
// line break. Lines end in "\n".

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace firetrack::output {

/// One cell of CsvWriter::AddRow: a number, a bool ("true"/"false") or a string. Holds a
/// view of a string argument; it lives only for the AddRow call.
class CsvCell {
 public:
  enum class Kind { kDouble, kInteger, kBool, kString };

  CsvCell(double value) : kind_(Kind::kDouble), double_(value) {}  // NOLINT(implicit)
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, char>)
  CsvCell(T value) : kind_(Kind::kInteger), integer_(static_cast<std::int64_t>(value)) {}  // NOLINT
  CsvCell(bool value) : kind_(Kind::kBool), bool_(value) {}                            // NOLINT
  CsvCell(std::string_view value) : kind_(Kind::kString), string_(value) {}            // NOLINT
  CsvCell(const char* value) : kind_(Kind::kString), string_(value) {}                 // NOLINT
  CsvCell(const std::string& value) : kind_(Kind::kString), string_(value) {}          // NOLINT

 private:
  friend class CsvWriter;
  Kind kind_;
  double double_ = 0.0;
  std::int64_t integer_ = 0;
  bool bool_ = false;
  std::string_view string_;
};

/// An in-memory CSV table with a fixed header; Save() writes it through WriteFileAtomic.
class CsvWriter {
 public:
  /// A table with these column names (at least one; throws std::invalid_argument otherwise).
  explicit CsvWriter(std::vector<std::string> header);

  /// Appends one cell to the current row.
  CsvWriter& Add(double value);
  CsvWriter& Add(bool value);
  CsvWriter& Add(std::string_view value);
  CsvWriter& Add(const char* value) { return Add(std::string_view(value)); }
  CsvWriter& Add(const std::string& value) { return Add(std::string_view(value)); }
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, char>)
  CsvWriter& Add(T value) {
    return AddInteger(static_cast<std::int64_t>(value));
  }

  /// Closes the current row; throws std::logic_error unless it holds exactly columns() cells.
  void EndRow();
  /// Appends one whole row (same check as EndRow).
  void AddRow(std::initializer_list<CsvCell> cells);

  /// Reserves memory for about `rows` more rows (an estimate from the header width).
  void Reserve(std::size_t rows);

  std::size_t columns() const { return header_.size(); }
  const std::vector<std::string>& header() const { return header_; }
  /// Finished rows (the header not counted).
  std::size_t rows() const { return rows_; }
  /// The text so far: header line and finished rows (an open row is not included).
  std::string_view text() const { return std::string_view(text_).substr(0, finished_size_); }

  /// Writes the table to `path` atomically; throws std::logic_error if a row is still open
  /// and core::RunError if the file cannot be written.
  void Save(const std::filesystem::path& path) const;

 private:
  CsvWriter& AddInteger(std::int64_t value);
  void BeginCell();

  std::vector<std::string> header_;  // column names, in order
  std::string text_;                 // header line, finished rows, then the open row
  std::size_t finished_size_ = 0;    // bytes of text_ up to the end of the last full row
  std::size_t rows_ = 0;             // finished rows
  std::size_t open_cells_ = 0;       // cells in the open row
};

}  // namespace firetrack::output
