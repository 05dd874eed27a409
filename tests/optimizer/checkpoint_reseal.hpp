// Hand-made checkpoints for tests: an FNV-1a 64 of its own (not optimizer::Fnv1a64) and the
// header line of docs/optimizer.md, so that a test can change a checkpoint's body and give it
// a right checksum again, as a user editing the file by hand with care could.
#pragma once

#include <gtest/gtest.h>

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
  std::snprintf(header, sizeof header, "firetrack-checkpoint format=2 body_bytes=%zu fnv1a64=%016llx\n", body.size(),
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

// Boost's text archive spelling of a double (17 significant digits, scientific).
inline std::string ArchiveDouble(double v) {
  char out[40];
  std::snprintf(out, sizeof out, "%.17e", v);
  return out;
}

}  // namespace firetrack::test
