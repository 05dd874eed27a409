#pragma once
// Writing and reading the numbers of a payload or a result in order: what a job sends
// across the batch seam (docs/design.md section 16). Doubles are copied, never printed, so every
// value (NaN and infinities included) crosses bit for bit; integers must be exact in a
// double (|n| <= 2^53), text is sent as its character codes.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace firetrack::exec {

class PayloadWriter {
 public:
  PayloadWriter& Number(double v) {
    values_.push_back(v);
    return *this;
  }
  PayloadWriter& Integer(long long v) { return Number(static_cast<double>(v)); }
  PayloadWriter& Flag(bool v) { return Number(v ? 1.0 : 0.0); }
  PayloadWriter& Text(const std::string& s) {
    Integer(static_cast<long long>(s.size()));
    for (const unsigned char c : s) Number(c);
    return *this;
  }
  PayloadWriter& Numbers(std::span<const double> v) {
    Integer(static_cast<long long>(v.size()));
    values_.insert(values_.end(), v.begin(), v.end());
    return *this;
  }
  std::vector<double> Take() { return std::move(values_); }

 private:
  std::vector<double> values_;
};

/// Reads what a PayloadWriter wrote, in the same order; throws std::invalid_argument when
/// the numbers run out or an integer is not one.
class PayloadReader {
 public:
  explicit PayloadReader(std::span<const double> values) : values_(values) {}

  double Number() {
    if (at_ >= values_.size()) throw std::invalid_argument("payload: ends after " + std::to_string(at_) + " numbers");
    return values_[at_++];
  }
  long long Integer() {
    const double v = Number();
    if (!(std::abs(v) <= 9007199254740992.0) || v != std::trunc(v)) {
      throw std::invalid_argument("payload: number " + std::to_string(at_ - 1) + " is not an integer");
    }
    return static_cast<long long>(v);
  }
  bool Flag() { return Integer() != 0; }
  std::string Text() {
    const long long n = Size();
    std::string s;
    s.reserve(static_cast<std::size_t>(n));
    for (long long i = 0; i < n; ++i) s.push_back(static_cast<char>(static_cast<unsigned char>(Integer())));
    return s;
  }
  std::vector<double> Numbers() {
    const long long n = Size();
    std::vector<double> v(values_.begin() + static_cast<std::ptrdiff_t>(at_),
                          values_.begin() + static_cast<std::ptrdiff_t>(at_ + n));
    at_ += static_cast<std::size_t>(n);
    return v;
  }
  /// A count that the remaining numbers can hold.
  long long Size() {
    const long long n = Integer();
    if (n < 0 || static_cast<std::size_t>(n) > values_.size() - at_) {
      throw std::invalid_argument("payload: a count of " + std::to_string(n) + " with " +
                                  std::to_string(values_.size() - at_) + " numbers left");
    }
    return n;
  }
  bool done() const { return at_ == values_.size(); }

 private:
  std::span<const double> values_;
  std::size_t at_ = 0;
};

}  // namespace firetrack::exec
