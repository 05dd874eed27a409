#include "config/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace firetrack::config {
namespace {

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string CapText(std::size_t max_bytes) { return std::to_string(max_bytes >> 20) + " MiB"; }

// Closes the descriptor on every path out.
struct Descriptor {
  explicit Descriptor(int fd) : fd(fd) {}
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int fd;
};

}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& key, std::size_t max_bytes) {
  const auto fail = [&](const std::string& message) { throw core::InputError(path, 0, key, message); };
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) fail(std::string("cannot open file: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) fail("cannot read it: it is " + KindOf(info.st_mode) + ", not a regular file");
  if (static_cast<unsigned long long>(info.st_size) > max_bytes) {
    fail("the file has " + std::to_string(info.st_size) + " bytes; input files are capped at " + CapText(max_bytes));
  }
  // O_NONBLOCK: should the path turn into a FIFO between stat and open, open does not wait.
  const Descriptor in(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (in.fd < 0) fail(std::string("cannot open file: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(in.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::string("cannot read file: ") + std::strerror(errno));
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    // A file that grows while read, or a /proc file that reports size 0.
    if (text.size() > max_bytes) fail("the file has more than " + CapText(max_bytes) + "; input files are capped there");
  }
  return text;
}

}  // namespace firetrack::config
