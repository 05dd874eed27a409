#include "optimizer/checkpoint_format.hpp"

#include "core/error.hpp"
#include "core/sealed_text.hpp"

namespace firetrack::optimizer {

namespace {

constexpr std::string_view kOldMagic = " serialization::archive ";  // after the archive's version number
constexpr std::string_view kFormat2Header = "firetrack-checkpoint format=2 ";  // a sealed Boost archive
constexpr char kKey[] = "--resume";
constexpr int kHeaderLine = 1;
constexpr core::SealKind kKind{"firetrack-checkpoint", kCheckpointFormat, kKey, "firetrack checkpoint"};

// True for a bare Boost text archive ("22 serialization::archive 18 ..."): format 1.
bool IsOldFormat(std::string_view text) {
  std::size_t digits = 0;
  while (digits < text.size() && digits < 4 && text[digits] >= '0' && text[digits] <= '9') ++digits;
  return digits > 0 && text.substr(digits, kOldMagic.size()) == kOldMagic;
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) { return core::Fnv1a64(bytes); }

std::string SealCheckpoint(const std::string& body) { return core::SealText(kKind, body); }

std::string UnsealCheckpoint(const std::string& text, const std::string& label) {
  if (IsOldFormat(text)) {
    throw core::InputError(label, kHeaderLine, kKey,
                           "this checkpoint was written by an older firetrack (format 1, without a checksum) and "
                           "cannot be resumed; start the run again without --resume, or into another --out");
  }
  if (std::string_view(text).substr(0, kFormat2Header.size()) == kFormat2Header) {
    throw core::InputError(label, kHeaderLine, kKey,
                           "this checkpoint was written by an older firetrack (format 2, a Boost archive) and "
                           "cannot be resumed; start the run again without --resume, or into another --out");
  }
  return core::UnsealText(kKind, text, label);
}

}  // namespace firetrack::optimizer
