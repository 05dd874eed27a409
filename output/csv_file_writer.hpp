#pragma once
// A CSV table streamed to a file a block of rows at a time, for tables too large to hold in
// memory (wind.csv: up to 1e8 rows, some 17 GB): the bytes CsvWriter (output/csv_writer.hpp)
// gives for the same header and rows, in the same number format, with at most one block
// in memory.
//
// Not atomic by itself (the file grows as the rows come): write it into a staging directory
// (output/staged_output.hpp) and commit that, so that a reader never sees half a file and a
// failed or stopped run leaves none. Each block's write holds an OutputOperation, so a stop
// signal's cleanup never races a write (output/signal_cleanup.hpp).
//
//   CsvFileWriter csv(staged.dir() / "wind.csv", {"t_s", "u_mps"});
//   csv.AddRow({0.0, 1.25});
//   csv.Close();  // the rest, fsync, close

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "output/csv_writer.hpp"

namespace firetrack::output {

class CsvFileWriter {
 public:
  static constexpr std::size_t kDefaultBlockRows = 8192;

  /// Creates (or truncates) `path` and writes the header line. Throws std::invalid_argument
  /// for an empty header or block_rows 0, core::RunError naming the file when it cannot be
  /// created. A process whose file output is off (an MPI worker) writes nothing.
  CsvFileWriter(std::filesystem::path path, std::vector<std::string> header,
                std::size_t block_rows = kDefaultBlockRows);
  /// Closes the file if Close was not called (what was written stays: the staging
  /// directory's removal takes it).
  ~CsvFileWriter();
  CsvFileWriter(const CsvFileWriter&) = delete;
  CsvFileWriter& operator=(const CsvFileWriter&) = delete;

  /// Appends one whole row (CsvWriter::AddRow's check); writes the block when it is full.
  /// Throws core::RunError naming the file when a write fails (a full disk, `ulimit -f`).
  void AddRow(std::initializer_list<CsvCell> cells);
  /// Writes the rows left, flushes the file to the disk and closes it; core::RunError on a
  /// failure. Rows added after it are refused (std::logic_error).
  void Close();

  /// Rows added (the header not counted).
  std::size_t rows() const { return rows_; }
  /// Bytes written to the file so far, the header included.
  std::uint64_t bytes() const { return bytes_; }

 private:
  void WriteBlock();
  void Write(std::string_view text);

  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::size_t block_rows_;
  CsvWriter block_;           // the rows not yet written (its header line is not written again)
  std::size_t header_bytes_;  // the length of block_'s header line
  int fd_ = -1;               // -1: closed, or no file output
  bool closed_ = false;
  std::size_t rows_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace firetrack::output
