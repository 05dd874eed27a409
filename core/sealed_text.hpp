#pragma once
// A text file's envelope for state a command resumes from (evolve's and sensitivity's
// checkpoints): one header line that names the kind, the format version, the body's length
// in bytes and the body's 64-bit FNV-1a digest, then the body byte for byte:
//
//   <magic> format=2 body_bytes=12345 fnv1a64=0123456789abcdef\n<body>
//
// Any change to the file (a digit, a byte cut off, a byte added) is found before the body
// is parsed. No I/O: the caller reads and writes the text.

#include <cstdint>
#include <string>
#include <string_view>

namespace firetrack::core {

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
std::uint64_t Fnv1a64(std::string_view bytes);

/// FNV-1a's offset basis: the digest of no bytes, from which a digest of several pieces starts.
inline constexpr std::uint64_t kFnv1a64Basis = 0xcbf29ce484222325ULL;

/// 64-bit FNV-1a continued over `bytes` from `hash`, the digest of the bytes before them:
/// Fnv1a64(b, Fnv1a64(a)) == Fnv1a64(a + b).
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash);

/// `value` as 16 lower-case hex digits, zero-padded ("00000000000000ff").
std::string Hex64(std::uint64_t value);

/// What an envelope is: the header's first word, the format version a reader reads, and
/// the key its errors name ("--resume").
struct SealKind {
  std::string_view magic;  // "firetrack-checkpoint"
  int format = 1;
  std::string_view key = "--resume";
  std::string_view what = "firetrack checkpoint";  // what such a file is, for messages
};

/// The header line (with its '\n') and `body`.
std::string SealText(const SealKind& kind, const std::string& body);

/// The body of a sealed text. Throws InputError(label, 1, kind.key, ...) for a text of another
/// kind, of another format version, with a damaged header, a body of another length
/// (truncated or extended) or another digest.
std::string UnsealText(const SealKind& kind, const std::string& text, const std::string& label);

}  // namespace firetrack::core
