#pragma once
// Portable random numbers: std::mt19937_64 is specified bit-for-bit by the standard, the
// standard distributions are not, so every distribution used here is written out.

#include <cmath>
#include <cstdint>
#include <random>

namespace firetrack::core {

/// SplitMix64's output for state x (Steele, Lea and Flood 2014): x + 0x9E3779B97F4A7C15,
/// mixed. Successive states x, x + 0x9E3779B97F4A7C15, ... give a seeding sequence; one call
/// turns a structured seed (an index) into well-spread bits.
std::uint64_t SplitMix64(std::uint64_t x);

namespace detail {
/// The ziggurat's layers for f(x) = exp(-x^2 / 2) (Marsaglia and Tsang 2000, 128 layers):
/// layer i has right edge x[i] (x[0] the bottom layer's width V / f(R), which holds the tail
/// beyond R; x[1] = R; x[128] = 0), every layer of area V.
struct ZigguratLayers {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;       // start of the tail
  static constexpr double kV = 9.91256303526217e-3;  // area of each layer
  double x[kLayers + 1];
  double ratio[kLayers];  // x[i + 1] / x[i]: inside this share of layer i, a point is under f
  ZigguratLayers();
};
const ZigguratLayers& Ziggurat();
}  // namespace detail

/// A seeded generator with portable uniform and normal draws (docs/design.md section 4).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform01();
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  /// Normal(mean, sd) by Box-Muller; every call consumes exactly two engine outputs.
  double Normal(double mean, double sd);
  /// Normal(mean, sd) redrawn until inside [lo, hi]; requires lo <= hi.
  double TruncatedNormal(double mean, double sd, double lo, double hi);

 private:
  std::mt19937_64 engine_;
};

/// A small, fast seeded stream for per-vehicle noise (one per UAV: 32 bytes of state where
/// the Mersenne Twister has 2.5 KB): xoshiro256++ (Blackman and Vigna 2018), its state filled
/// by SplitMix64 from the seed; standard normals by the ziggurat method (Marsaglia and Tsang
/// 2000, 128 layers, with Doornik's 2005 independent layer bits). Portable: integer
/// arithmetic and the ziggurat's tables.
class StreamRng {
 public:
  explicit StreamRng(std::uint64_t seed);

  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// A standard normal: one output 99 % of the time.
  double StandardNormal() {
    const detail::ZigguratLayers& z = detail::Ziggurat();
    for (;;) {
      const std::uint64_t bits = Next();
      const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;  // top 53 bits
      const int i = static_cast<int>(bits & 0x7F);                                 // low 7 bits
      if (std::abs(u) < z.ratio[i]) return u * z.x[i];
      const double x = SlowNormal(bits);
      if (!std::isnan(x)) return x;
    }
  }

 private:
  // The ziggurat's rare branch (the tail, a wedge; about 1 % of draws), for `bits` that did
  // not land inside their layer's rectangle: a normal, or NaN to draw again.
  double SlowNormal(std::uint64_t bits);

  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace firetrack::core
