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
