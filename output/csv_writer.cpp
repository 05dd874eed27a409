#include "output/csv_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "output/atomic_file.hpp"

namespace firetrack::output {
namespace {

constexpr std::size_t kNumberBufferSize = 32;  // shortest double needs at most 24 chars
constexpr std::size_t kBytesPerCellGuess = 12;  // for Reserve: typical printed cell width

// True when a string cell must be quoted (RFC 4180).
bool NeedsQuotes(std::string_view s) {
  return s.find_first_of(",\"\r\n") != std::string_view::npos;
}

// Appends `s`, quoted and with inner quotes doubled when needed.
void AppendField(std::string& out, std::string_view s) {
  if (!NeedsQuotes(s)) {
    out.append(s);
    return;
  }
  out.push_back('"');
  for (const char c : s) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

// Appends a double in its shortest round-trip form; "nan", "inf", "-inf" otherwise.
void AppendDouble(std::string& out, double value) {
  if (std::isnan(value)) {
    out.append("nan");
    return;
  }
  std::array<char, kNumberBufferSize> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

void AppendInteger(std::string& out, std::int64_t value) {
  std::array<char, kNumberBufferSize> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

}  // namespace

CsvWriter::CsvWriter(std::vector<std::string> header) : header_(std::move(header)) {
  if (header_.empty()) {
    throw std::invalid_argument("CsvWriter: the header needs at least 1 column, got 0");
  }
  // The header line is written once, like any row of string cells.
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (i > 0) text_.push_back(',');
    AppendField(text_, header_[i]);
  }
  text_.push_back('\n');
  finished_size_ = text_.size();
}

void CsvWriter::BeginCell() {
  if (open_cells_ == header_.size()) {
    throw std::logic_error("CsvWriter: row " + std::to_string(rows_ + 1) + " has more than " +
                           std::to_string(header_.size()) + " cells");
  }
  if (open_cells_ > 0) text_.push_back(',');
  ++open_cells_;
}

CsvWriter& CsvWriter::Add(double value) {
  BeginCell();
  AppendDouble(text_, value);
  return *this;
}

CsvWriter& CsvWriter::Add(bool value) {
  BeginCell();
  text_.append(value ? "true" : "false");
  return *this;
}

CsvWriter& CsvWriter::Add(std::string_view value) {
  BeginCell();
  AppendField(text_, value);
  return *this;
}

CsvWriter& CsvWriter::AddInteger(std::int64_t value) {
  BeginCell();
  AppendInteger(text_, value);
  return *this;
}

void CsvWriter::EndRow() {
  if (open_cells_ != header_.size()) {
    throw std::logic_error("CsvWriter: row " + std::to_string(rows_ + 1) + " has " +
                           std::to_string(open_cells_) + " cells, the header has " +
                           std::to_string(header_.size()));
  }
  text_.push_back('\n');
  finished_size_ = text_.size();
  open_cells_ = 0;
  ++rows_;
}

void CsvWriter::AddRow(std::initializer_list<CsvCell> cells) {
  for (const CsvCell& cell : cells) {
    switch (cell.kind_) {
      case CsvCell::Kind::kDouble: Add(cell.double_); break;
      case CsvCell::Kind::kInteger: AddInteger(cell.integer_); break;
      case CsvCell::Kind::kBool: Add(cell.bool_); break;
      case CsvCell::Kind::kString: Add(cell.string_); break;
    }
  }
  EndRow();
}

void CsvWriter::Reserve(std::size_t rows) {
  text_.reserve(text_.size() + rows * header_.size() * kBytesPerCellGuess);
}

void CsvWriter::Save(const std::filesystem::path& path) const {
  if (open_cells_ != 0) {
    throw std::logic_error("CsvWriter: cannot save '" + path.string() + "' with row " +
                           std::to_string(rows_ + 1) + " still open");
  }
  WriteFileAtomic(path, text());
}

}  // namespace firetrack::output
