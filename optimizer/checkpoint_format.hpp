#pragma once
// The checkpoint file's envelope (docs/optimizer.md, "The checkpoint file"): one header line
// that names the format version, the body's length in bytes and the body's 64-bit FNV-1a
// digest, then the body (the Nsga2Driver's Boost text archive) byte for byte:
//
//   firetrack-checkpoint format=2 body_bytes=12345 fnv1a64=0123456789abcdef\n<body>
//
// Any change to the file (a digit, a byte cut off, a byte added) is found before the body
// is parsed. No I/O: the caller reads and writes the text.

#include <cstdint>
#include <string>
#include <string_view>

namespace firetrack::optimizer {

constexpr int kCheckpointFormat = 2;  // format 1: a bare Boost archive (no header), not resumable

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t Fnv1a64(std::string_view bytes);

/// The header line (with its '\n') and `body`.
std::string SealCheckpoint(const std::string& body);

/// The body of a sealed checkpoint. Throws core::InputError(label, line, "--resume", ...) for
/// a file of the old format (written by an older firetrack), of another format version, with
/// a damaged header, a body of another length (truncated or extended) or another digest.
std::string UnsealCheckpoint(const std::string& text, const std::string& label);

}  // namespace firetrack::optimizer
