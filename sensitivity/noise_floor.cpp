#include "sensitivity/noise_floor.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace firetrack::sensitivity {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoSided95 = 2.0;  // ~1.96 standard deviations, rounded as the report says
}  // namespace

double RmsStandardError(std::span<const double> replicate_std, int replicates) {
  if (replicates < 2) return kNaN;
  double sum = 0.0;
  int n = 0;
  for (double s : replicate_std) {
    if (!std::isfinite(s)) continue;
    sum += s * s / replicates;
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : kNaN;
}

double MorrisNoiseFloor(double rms_standard_error, double delta, int trajectories) {
  const double s_ee = std::numbers::sqrt2 * rms_standard_error / delta;  // sd of one pure-noise EE
  const double half_normal_mean = std::sqrt(2.0 / std::numbers::pi);    // E|Z|, Z ~ N(0, 1)
  const double half_normal_sd = std::sqrt(1.0 - 2.0 / std::numbers::pi);  // sd |Z|
  return s_ee * (half_normal_mean + kTwoSided95 * half_normal_sd / std::sqrt(static_cast<double>(trajectories)));
}

double SobolNoiseFloor(double rms_standard_error, double output_variance) {
  return kTwoSided95 * rms_standard_error * rms_standard_error / output_variance;
}

double OatNoiseFloor(double rms_standard_error) { return kTwoSided95 * std::numbers::sqrt2 * rms_standard_error; }

}  // namespace firetrack::sensitivity
