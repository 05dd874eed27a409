// Hand-made checkpoints for tests: an FNV-1a 64 of its own (not optimizer::Fnv1a64) and the
// header line of docs/optimizer.md, so that a test can change a checkpoint's body and give it
// a right checksum again, as a user editing the file by hand with care could.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

namespace firetrack::test {

// FNV-1a, 64 bits: offset basis 14695981039346656037, prime 1099511628211.
inline std::uint64_t IndependentFnv1a64(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

// The body of a checkpoint file: all after its first line.
inline std::string CheckpointBody(const std::string& file) { return file.substr(file.find('\n') + 1); }

// A checkpoint file around `body`, with the checksum `body` has.
inline std::string Reseal(const std::string& body) {
  char header[128];
  std::snprintf(header, sizeof header, "firetrack-checkpoint format=3 body_bytes=%zu fnv1a64=%016llx\n", body.size(),
                static_cast<unsigned long long>(IndependentFnv1a64(body)));
  return header + body;
}

// `text` with the first `from` after position `after` replaced by `to`; fails the test if absent.
inline std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to,
                               std::size_t after = 0) {
  const std::size_t at = text.find(from, after);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The checkpoint body's spelling of a double: the 16 lower-case hex digits of its bits
// (docs/optimizer.md), written here without optimizer::HexDouble.
inline std::string CheckpointDouble(double v) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(v)));
  return out;
}

// The line of `file` (1-based) on which byte `offset` is.
inline int LineOfOffset(const std::string& file, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < file.size(); ++i) line += file[i] == '\n' ? 1 : 0;
  return line;
}

// The 1-based line of `file` that starts with `prefix` (0 if none).
inline int LineStartingWith(const std::string& file, const std::string& prefix) {
  if (file.rfind(prefix, 0) == 0) return 1;
  const std::size_t at = file.find("\n" + prefix);
  return at == std::string::npos ? 0 : LineOfOffset(file, at + 1);
}

}  // namespace firetrack::test
