#include "output/csv_file_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "output/atomic_file.hpp"
#include "output/signal_cleanup.hpp"

namespace firetrack::output {
namespace {

constexpr mode_t kFileMode = 0644;  // rw-r--r-- before the umask, as WriteFileAtomic's files

// "cannot write '<path>': <reason>", naming the file as it will be after the commit.
core::RunError WriteError(const std::filesystem::path& path, int error) {
  std::string message = "cannot write '";
  message.append(ShownPath(path).string()).append("': ").append(std::strerror(error));
  return core::RunError(message);
}

}  // namespace

CsvFileWriter::CsvFileWriter(std::filesystem::path path, std::vector<std::string> header, std::size_t block_rows)
    : path_(std::move(path)),
      header_(std::move(header)),
      block_rows_(block_rows),
      block_(header_),
      header_bytes_(block_.text().size()) {
  if (block_rows_ == 0) throw std::invalid_argument("CsvFileWriter: block_rows must be > 0");
  block_.Reserve(block_rows_);
  if (FileOutput()) {
    const OutputOperation operation;
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, kFileMode);
    if (fd_ < 0) throw WriteError(path_, errno);
  }
  try {
    Write(block_.text());
  } catch (...) {
    if (fd_ >= 0) ::close(fd_);  // the destructor does not run for a constructor that throws
    throw;
  }
}

CsvFileWriter::~CsvFileWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvFileWriter::AddRow(std::initializer_list<CsvCell> cells) {
  if (closed_) throw std::logic_error("CsvFileWriter: a row added after Close");
  block_.AddRow(cells);
  ++rows_;
  if (block_.rows() == block_rows_) WriteBlock();
}

void CsvFileWriter::Close() {
  if (closed_) return;
  WriteBlock();
  closed_ = true;
  if (fd_ < 0) return;
  const OutputOperation operation;
  int error = ::fsync(fd_) != 0 ? errno : 0;
  if (::close(fd_) != 0 && error == 0) error = errno;
  fd_ = -1;
  if (error != 0) throw WriteError(path_, error);
}

void CsvFileWriter::WriteBlock() {
  if (block_.rows() == 0) return;
  Write(block_.text().substr(header_bytes_));
  block_ = CsvWriter(header_);
  block_.Reserve(block_rows_);
}

void CsvFileWriter::Write(std::string_view text) {
  bytes_ += text.size();
  if (fd_ < 0) return;
  const OutputOperation operation;  // a stop signal's cleanup waits for this block
  while (!text.empty()) {
    const ssize_t written = ::write(fd_, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      throw WriteError(path_, errno);
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
}

}  // namespace firetrack::output
