#include "core/sealed_text.hpp"

#include <charconv>
#include <system_error>

#include "core/error.hpp"

namespace firetrack::core {

namespace {

constexpr std::uint64_t kFnvOffsetBasis = kFnv1a64Basis;  // FNV-1a 64-bit
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;
constexpr std::size_t kMaxHeaderBytes = 128;  // a header line is about 80 bytes
constexpr int kHeaderLine = 1;
constexpr int kDigestDigits = 16;

std::string Header(const SealKind& kind, int format, std::size_t body_bytes, std::uint64_t digest) {
  std::string line(kind.magic);
  line += " format=";
  line += std::to_string(format);
  line += " body_bytes=";
  line += std::to_string(body_bytes);
  line += " fnv1a64=";
  line += Hex64(digest);
  line += '\n';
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

}  // namespace

std::string Hex64(std::uint64_t value) {
  std::string hex(kDigestDigits, '0');
  for (int i = kDigestDigits - 1; i >= 0; --i, value >>= 4) hex[static_cast<std::size_t>(i)] = "0123456789abcdef"[value & 0xf];
  return hex;
}

std::uint64_t Fnv1a64(std::string_view bytes) { return Fnv1a64(bytes, kFnvOffsetBasis); }

std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash) {
  for (char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnvPrime;
  }
  return hash;
}

std::string SealText(const SealKind& kind, const std::string& body) {
  return Header(kind, kind.format, body.size(), Fnv1a64(body)) + body;
}

std::string UnsealText(const SealKind& kind, const std::string& text, const std::string& label) {
  const auto refuse = [&](const std::string& message) {
    throw InputError(label, kHeaderLine, std::string(kind.key), message);
  };
  const std::string magic = std::string(kind.magic) + " ";
  const std::string_view all(text);
  const std::size_t newline = all.substr(0, kMaxHeaderBytes).find('\n');
  if (all.substr(0, magic.size()) != magic || newline == std::string_view::npos) {
    refuse("not a " + std::string(kind.what) + ": the first line must be '" + std::string(kind.magic) +
           " format=" + std::to_string(kind.format) + " body_bytes=N fnv1a64=DIGEST'");
  }
  const std::string_view line = all.substr(0, newline + 1);
  std::size_t pos = magic.size();
  int format = 0;
  if (!Field(line, pos, "format=", format, 10) || format < 1) refuse("the checkpoint's header line is damaged");
  if (format != kind.format) {
    refuse("checkpoint format " + std::to_string(format) + " was written by " +
           (format < kind.format ? "an older" : "a newer") + " firetrack; this one reads format " +
           std::to_string(kind.format) + ", so it cannot be resumed");
  }
  std::size_t body_bytes = 0;
  std::uint64_t digest = 0;
  // Only the canonical spelling of the header is accepted (no extra spaces, zeros or capitals).
  if (!Field(line, pos, " body_bytes=", body_bytes, 10) || !Field(line, pos, " fnv1a64=", digest, 16) ||
      line != Header(kind, format, body_bytes, digest)) {
    refuse("the checkpoint's header line is damaged");
  }
  const std::string_view body = all.substr(line.size());
  if (body.size() != body_bytes) {
    refuse("the checkpoint was changed or damaged: its header says " + std::to_string(body_bytes) +
           " bytes follow, but " + std::to_string(body.size()) + " do" +
           (body.size() < body_bytes ? " (the file is truncated)" : ""));
  }
  if (Fnv1a64(body) != digest) {
    refuse("the checkpoint was changed or damaged: its checksum does not match its contents; it cannot be "
           "resumed (start the run again without --resume, or into another --out)");
  }
  return std::string(body);
}

}  // namespace firetrack::core
