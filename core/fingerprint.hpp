#pragma once
// What a checkpoint belongs to, as text (docs/design.md section 11 and 17): a first word,
// then ` key value` for each thing the stored results depend on, in call order. Doubles are
// written exactly (core::ShortestNumber), so two runs share a fingerprint only when every
// value is the same; a study's checkpoint stores its hash, evolve's the text itself. The one
// builder of evolve's and a study's fingerprints.

#include <concepts>
#include <string>
#include <string_view>

#include "core/text.hpp"

namespace firetrack::core {

class Fingerprint {
 public:
  /// Starts with `first` ("morris", "experiment=paper", or a fingerprint to extend).
  explicit Fingerprint(std::string first) : text_(std::move(first)) {}

  Fingerprint& Add(std::string_view key, std::string_view value) {
    // Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
    text_ += ' ';
    text_ += key;
    text_ += ' ';
    text_ += value;
    return *this;
  }
  Fingerprint& Add(std::string_view key, const char* value) { return Add(key, std::string_view(value)); }
  Fingerprint& Add(std::string_view key, const std::string& value) { return Add(key, std::string_view(value)); }
  Fingerprint& Add(std::string_view key, std::integral auto value) { return Add(key, std::to_string(value)); }
  Fingerprint& Add(std::string_view key, double value) { return Add(key, ShortestNumber(value)); }

  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace firetrack::core
