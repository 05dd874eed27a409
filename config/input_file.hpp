#pragma once
// Reading an input file the user names (a scenario, gains, experiment or airframe file, a
// checkpoint): only a regular file, at most kMaxInputBytes, read with that cap, so that
// `--scenario /dev/zero` or a FIFO is refused at once rather than read without end.

#include <cstddef>
#include <string>

namespace firetrack::config {

/// Input files are capped at 16 MiB (docs/configuration.md); the largest shipped model is
/// a few kB, and a checkpoint of a population of 1000 is about 1 MB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

/// The whole content of the regular file `path`. Throws core::InputError(path, 0, key,
/// ...) when it does not exist, is a directory, a FIFO, a device or a socket, cannot be
/// opened, or holds more than `max_bytes` (checked before and while reading).
std::string ReadInputFile(const std::string& path, const std::string& key = "", std::size_t max_bytes = kMaxInputBytes);

}  // namespace firetrack::config
