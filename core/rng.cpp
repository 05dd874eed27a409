#include "core/rng.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace firetrack::core {

double Rng::Uniform01() {
  constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(engine_() >> 11) * kTwoPow53Inv;
}

double Rng::Normal(double mean, double sd) {
  // u1 in (0, 1] so that log(u1) is finite.
  const double u1 = 1.0 - Uniform01();
  const double u2 = Uniform01();
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return mean + sd * z;
}

double Rng::TruncatedNormal(double mean, double sd, double lo, double hi) {
  if (!(lo <= hi)) throw std::invalid_argument("TruncatedNormal: need lo <= hi");
  // A draw this far from a window that contains the mean is practically impossible; the cap
  // only guards against windows placed many sigma away.
  constexpr int kMaxDraws = 1000000;
  for (int i = 0; i < kMaxDraws; ++i) {
    const double x = Normal(mean, sd);
    if (x >= lo && x <= hi) return x;
  }
  throw std::invalid_argument("TruncatedNormal: window [lo, hi] is too far from the mean");
}

namespace detail {

ZigguratLayers::ZigguratLayers() {
  double f = std::exp(-0.5 * kR * kR);
  x[0] = kV / f;
  x[1] = kR;
  x[kLayers] = 0.0;
  for (int i = 2; i < kLayers; ++i) {
    x[i] = std::sqrt(-2.0 * std::log(kV / x[i - 1] + f));
    f = std::exp(-0.5 * x[i] * x[i]);
  }
  for (int i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
}

const ZigguratLayers& Ziggurat() {
  static const ZigguratLayers z;
  return z;
}

}  // namespace detail

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

StreamRng::StreamRng(std::uint64_t seed) {
  for (std::uint64_t& word : s_) {  // SplitMix64's sequence from the seed
    word = SplitMix64(seed);
    seed += 0x9E3779B97F4A7C15ull;
  }
}

double StreamRng::SlowNormal(std::uint64_t bits) {
  const detail::ZigguratLayers& z = detail::Ziggurat();
  const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
  const int i = static_cast<int>(bits & 0x7F);
  if (i == 0) {  // the tail beyond R (Marsaglia 1964)
    double t = 0.0, y = 0.0;
    do {
      t = -std::log(1.0 - Uniform01()) / detail::ZigguratLayers::kR;
      y = -std::log(1.0 - Uniform01());
    } while (2.0 * y < t * t);
    return u < 0.0 ? -(detail::ZigguratLayers::kR + t) : detail::ZigguratLayers::kR + t;
  }
  // A wedge: under f with probability (f(x) - f(x_i)) / (f(x_{i+1}) - f(x_i)).
  const double x = u * z.x[i];
  const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - x * x));          // f(x_i) / f(x)
  const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - x * x));  // f(x_{i+1}) / f(x)
  if (f0 + Uniform01() * (f1 - f0) < 1.0) return x;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace firetrack::core
