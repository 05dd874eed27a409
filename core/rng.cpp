#include "core/rng.hpp"

#include <cmath>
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

namespace {

// The ziggurat's layers for f(x) = exp(-x^2 / 2): layer i has right edge x[i] (x[0] the bottom
// layer's width V / f(R), which holds the tail beyond R; x[1] = R; x[128] = 0), each of area V.
struct Ziggurat {
  static constexpr int kLayers = 128;
  static constexpr double kR = 3.442619855899;          // start of the tail
  static constexpr double kV = 9.91256303526217e-3;     // area of each layer
  double x[kLayers + 1];
  double ratio[kLayers];  // x[i + 1] / x[i]: inside this share of layer i, a point is under f

  Ziggurat() {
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
};

const Ziggurat& Layers() {
  static const Ziggurat z;
  return z;
}

}  // namespace

double Rng::StandardNormal() {
  constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;  // 2^-53
  const Ziggurat& z = Layers();
  for (;;) {
    const std::uint64_t bits = engine_();
    const double u = 2.0 * (static_cast<double>(bits >> 11) * kTwoPow53Inv) - 1.0;  // [-1, 1), top 53 bits
    const int i = static_cast<int>(bits & 0x7F);                                    // the layer, low 7 bits
    if (std::abs(u) < z.ratio[i]) return u * z.x[i];
    if (i == 0) {  // the tail beyond R (Marsaglia 1964)
      double t = 0.0, y = 0.0;
      do {
        t = -std::log(1.0 - Uniform01()) / Ziggurat::kR;
        y = -std::log(1.0 - Uniform01());
      } while (2.0 * y < t * t);
      return u < 0.0 ? -(Ziggurat::kR + t) : Ziggurat::kR + t;
    }
    // A wedge: under f with probability (f(x) - f(x_i)) / (f(x_{i+1}) - f(x_i)).
    const double x = u * z.x[i];
    const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - x * x));          // f(x_i) / f(x)
    const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - x * x));  // f(x_{i+1}) / f(x)
    if (f0 + Uniform01() * (f1 - f0) < 1.0) return x;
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
