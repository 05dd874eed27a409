#pragma once
// The checkpoint file's envelope (docs/optimizer.md, "The checkpoint file"): one header line
// that names the format version, the body's length in bytes and the body's 64-bit FNV-1a
// digest, then the body (Nsga2Driver::Serialize's line-oriented text) byte for byte:
//
//   firetrack-checkpoint format=3 body_bytes=12345 fnv1a64=0123456789abcdef\n<body>
//
// Any change to the file (a digit, a byte cut off, a byte added) is found before the body
// is parsed. No I/O: the caller reads and writes the text.

#include <cstdint>
#include <string>
#include <string_view>

namespace firetrack::optimizer {

// Format 1: a bare Boost archive (no header); format 2: a Boost archive under this header.
// Neither is resumable.
constexpr int kCheckpointFormat = 3;

/// The file's line of the body's line `body_line` (the header is line 1).
constexpr int CheckpointFileLine(int body_line) { return body_line + 1; }

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t Fnv1a64(std::string_view bytes);

/// The header line (with its '\n') and `body`.
std::string SealCheckpoint(const std::string& body);

/// The body of a sealed checkpoint. Throws core::InputError(label, 1, "--resume", ...) for
/// a file of an old format (1 or 2, written by an older firetrack), of another format
/// version, with a damaged header, a body of another length (truncated or extended) or
/// another digest.
std::string UnsealCheckpoint(const std::string& text, const std::string& label);

}  // namespace firetrack::optimizer
