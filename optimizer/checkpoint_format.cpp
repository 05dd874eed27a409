#include "optimizer/checkpoint_format.hpp"

#include <charconv>
#include <cstdio>
#include <system_error>

#include "core/error.hpp"

namespace firetrack::optimizer {

namespace {

constexpr std::uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ULL;  // FNV-1a 64-bit
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;
constexpr std::string_view kMagic = "firetrack-checkpoint ";
constexpr std::string_view kOldMagic = " serialization::archive ";  // after the archive's version number
constexpr std::size_t kMaxHeaderBytes = 128;  // a header line is about 80 bytes
constexpr char kKey[] = "--resume";
constexpr int kHeaderLine = 1;

std::string Header(int format, std::size_t body_bytes, std::uint64_t digest) {
  char line[kMaxHeaderBytes];
  std::snprintf(line, sizeof line, "firetrack-checkpoint format=%d body_bytes=%zu fnv1a64=%016llx\n", format,
                body_bytes, static_cast<unsigned long long>(digest));
  return line;
}

// Reads `name=` and a number in `base` at `pos` of `line`, moving `pos` past them.
template <typename T>
bool Field(std::string_view line, std::size_t& pos, std::string_view name, T& value, int base) {
  if (line.substr(pos, name.size()) != name) return false;
  pos += name.size();
  const char* first = line.data() + pos;
  const auto [end, error] = std::from_chars(first, line.data() + line.size(), value, base);
  if (error != std::errc{}) return false;
  pos += static_cast<std::size_t>(end - first);
  return true;
}

[[noreturn]] void Refuse(const std::string& label, const std::string& message) {
  throw core::InputError(label, kHeaderLine, kKey, message);
}

// True for a bare Boost text archive ("22 serialization::archive 18 ..."): format 1.
bool IsOldFormat(std::string_view text) {
  std::size_t digits = 0;
  while (digits < text.size() && digits < 4 && text[digits] >= '0' && text[digits] <= '9') ++digits;
  return digits > 0 && text.substr(digits, kOldMagic.size()) == kOldMagic;
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t h = kFnvOffsetBasis;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

std::string SealCheckpoint(const std::string& body) {
  return Header(kCheckpointFormat, body.size(), Fnv1a64(body)) + body;
}

std::string UnsealCheckpoint(const std::string& text, const std::string& label) {
  if (IsOldFormat(text)) {
    Refuse(label, "this checkpoint was written by an older firetrack (format 1, without a checksum) and cannot be "
                  "resumed; start the run again without --resume, or into another --out");
  }
  const std::string_view all(text);
  const std::size_t newline = all.substr(0, kMaxHeaderBytes).find('\n');
  if (all.substr(0, kMagic.size()) != kMagic || newline == std::string_view::npos) {
    Refuse(label, "not a firetrack checkpoint: the first line must be 'firetrack-checkpoint format=" +
                      std::to_string(kCheckpointFormat) + " body_bytes=N fnv1a64=DIGEST'");
  }
  const std::string_view line = all.substr(0, newline + 1);
  std::size_t pos = kMagic.size();
  int format = 0;
  if (!Field(line, pos, "format=", format, 10) || format < 1) Refuse(label, "the checkpoint's header line is damaged");
  if (format != kCheckpointFormat) {
    Refuse(label, "checkpoint format " + std::to_string(format) + " was written by " +
                      (format < kCheckpointFormat ? "an older" : "a newer") + " firetrack; this one reads format " +
                      std::to_string(kCheckpointFormat) + ", so it cannot be resumed");
  }
  std::size_t body_bytes = 0;
  std::uint64_t digest = 0;
  // Only the canonical spelling of the header is accepted (no extra spaces, zeros or capitals).
  if (!Field(line, pos, " body_bytes=", body_bytes, 10) || !Field(line, pos, " fnv1a64=", digest, 16) ||
      line != Header(format, body_bytes, digest)) {
    Refuse(label, "the checkpoint's header line is damaged");
  }
  const std::string_view body = all.substr(line.size());
  if (body.size() != body_bytes) {
    Refuse(label, "the checkpoint was changed or damaged: its header says " + std::to_string(body_bytes) +
                      " bytes follow, but " + std::to_string(body.size()) + " do" +
                      (body.size() < body_bytes ? " (the file is truncated)" : ""));
  }
  if (Fnv1a64(body) != digest) {
    Refuse(label, "the checkpoint was changed or damaged: its checksum does not match its contents; it cannot be "
                  "resumed (start the run again without --resume, or into another --out)");
  }
  return std::string(body);
}

}  // namespace firetrack::optimizer
