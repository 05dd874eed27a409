#include "output/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "output/signal_cleanup.hpp"

namespace firetrack::output {
namespace {

bool file_output = true;  // set once at start-up (SetFileOutput), read afterwards

constexpr mode_t kFileMode = 0644;  // rw-r--r-- before the umask, as a plain fopen would

// Builds "cannot write '<path>': <reason>", naming the file the run was to leave, not its
// staging directory (ShownPath).
core::RunError WriteError(const std::filesystem::path& path, const std::string& reason) {
  return core::RunError("cannot write '" + ShownPath(path).string() + "': " + reason);
}

// Removes the temporary file, ignoring errors (it may not exist).
void RemoveQuietly(const std::filesystem::path& temp) {
  std::error_code ignored;
  std::filesystem::remove(temp, ignored);
}

// Writes all of `content` to the open descriptor; returns 0 or the errno of the failure.
int WriteAll(int fd, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return 0;
}

}  // namespace

void SetFileOutput(bool on) { file_output = on; }
bool FileOutput() { return file_output; }

void RemoveFile(const std::filesystem::path& path) {
  if (file_output) RemoveQuietly(path);
}

std::filesystem::path TempPathFor(const std::filesystem::path& path) {
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  return temp;
}

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  if (!file_output) return;
  const std::filesystem::path temp = TempPathFor(path);
  // A stop signal's cleanup waits for the rename below, or removes the temporary file.
  const OutputOperation operation;
  SignalCleanup cleanup(temp, SignalCleanup::Kind::kTree);

  // Write and flush the temporary file; a missing directory fails here, before creation.
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, kFileMode);
  if (fd < 0) throw WriteError(path, std::strerror(errno));
  int error = WriteAll(fd, content);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    RemoveQuietly(temp);
    throw WriteError(path, std::strerror(error));
  }

  // Rename over the final name: atomic on POSIX within one file system.
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    RemoveQuietly(temp);
    throw WriteError(path, ec.message());
  }
  cleanup.Release();
}

void EnsureDirectory(const std::filesystem::path& dir) {
  if (!file_output) return;
  const OutputOperation operation;  // not while a stop signal's cleanup removes the staging directory
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw core::RunError("cannot create directory '" + dir.string() + "': " + ec.message());
  }
  if (!std::filesystem::is_directory(dir, ec)) {
    throw core::RunError("cannot create directory '" + dir.string() +
                         "': exists and is not a directory");
  }
}

}  // namespace firetrack::output
