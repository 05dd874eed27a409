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

void Rng::StandardNormalPair(double& a, double& b) {
  double x = 0.0, y = 0.0, r2 = 0.0;
  do {
    x = 2.0 * Uniform01() - 1.0;
    y = 2.0 * Uniform01() - 1.0;
    r2 = x * x + y * y;
  } while (r2 >= 1.0 || r2 == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(r2) / r2);
  a = x * scale;
  b = y * scale;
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

double Rng::StandardNormal() {
  const detail::ZigguratLayers& z = detail::Ziggurat();
  for (;;) {
    const std::uint64_t bits = engine_();
    const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;  // [-1, 1), top 53 bits
    const int i = static_cast<int>(bits & 0x7F);                                 // the layer, low 7 bits
    if (std::abs(u) < z.ratio[i]) return u * z.x[i];
    const double x = detail::ZigguratSlowPath(bits, [this] { return Uniform01(); });
    if (!std::isnan(x)) return x;
  }
}

StreamRng::StreamRng(std::uint64_t seed) {
  for (std::uint64_t& word : s_) {  // SplitMix64
    seed += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = seed;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    word = z ^ (z >> 31);
  }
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

}  // namespace firetrack::core
