#pragma once
// Portable random numbers: std::mt19937_64 is specified bit-for-bit by the standard, the
// standard distributions are not, so every distribution used here is written out.

#include <cstdint>
#include <random>

namespace firetrack::core {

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

}  // namespace firetrack::core
