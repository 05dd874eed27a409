#pragma once
// Portable random numbers: std::mt19937_64 is specified bit-for-bit by the standard, the
// standard distributions are not, so every distribution used here is written out.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace firetrack::core {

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
/// The ziggurat's rare branch (the tail, a wedge; about 1 % of draws), for `bits` that did
/// not land inside layer i's rectangle: a normal, or NaN to draw again. `uniform` gives
/// further uniforms in [0, 1).
template <class Uniform>
double ZigguratSlowPath(std::uint64_t bits, Uniform&& uniform) {
  const ZigguratLayers& z = Ziggurat();
  const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
  const int i = static_cast<int>(bits & 0x7F);
  if (i == 0) {  // the tail beyond R (Marsaglia 1964)
    double t = 0.0, y = 0.0;
    do {
      t = -std::log(1.0 - uniform()) / ZigguratLayers::kR;
      y = -std::log(1.0 - uniform());
    } while (2.0 * y < t * t);
    return u < 0.0 ? -(ZigguratLayers::kR + t) : ZigguratLayers::kR + t;
  }
  // A wedge: under f with probability (f(x) - f(x_i)) / (f(x_{i+1}) - f(x_i)).
  const double x = u * z.x[i];
  const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - x * x));          // f(x_i) / f(x)
  const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - x * x));  // f(x_{i+1}) / f(x)
  if (f0 + uniform() * (f1 - f0) < 1.0) return x;
  return std::numeric_limits<double>::quiet_NaN();
}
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
  /// Two independent standard normals by Marsaglia's polar method (no trigonometry: about
  /// half the cost of two Normal calls); consumes two engine outputs per try, 1.27 tries on
  /// average.
  void StandardNormalPair(double& a, double& b);
  /// One standard normal by the ziggurat method (Marsaglia and Tsang 2000, 128 layers, with
  /// Doornik's 2005 independent layer bits): one engine output 99 % of the time, a few ns.
  double StandardNormal();
  /// Normal(mean, sd) redrawn until inside [lo, hi]; requires lo <= hi.
  double TruncatedNormal(double mean, double sd, double lo, double hi);

 private:
  std::mt19937_64 engine_;
};

/// A small, fast seeded stream for per-vehicle noise (one per UAV: 32 bytes of state where
/// the Mersenne Twister has 2.5 KB): xoshiro256++ (Blackman and Vigna 2018), its state filled
/// by SplitMix64 from the seed; standard normals by the same ziggurat as Rng::StandardNormal.
/// Portable: integer arithmetic and the ziggurat's tables.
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
      const double x = detail::ZigguratSlowPath(bits, [this] { return Uniform01(); });
      if (!std::isnan(x)) return x;
    }
  }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace firetrack::core
