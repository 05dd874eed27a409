#include "sensitivity/bootstrap.hpp"

#include "core/param_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace firetrack::sensitivity {
namespace {

constexpr int kMinResamples = 10;       // [-]
constexpr int kMaxResamples = 100000;   // [-]

// Acklam's rational approximation of Phi^-1 (relative error < 1.15e-9 before refinement).
constexpr double kA[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                         1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr double kB[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                         6.680131188771972e+01,  -1.328068155288572e+01};
constexpr double kC[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                         -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr double kD[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                         3.754408661907416e+00};
constexpr double kLowTail = 0.02425;  // [-], below it the tail formula holds

// Acklam's approximation for q in (0, 0.5] (the lower half).
double AcklamLowerHalf(double q) {
  if (q < kLowTail) {
    const double r = std::sqrt(-2.0 * std::log(q));
    return (((((kC[0] * r + kC[1]) * r + kC[2]) * r + kC[3]) * r + kC[4]) * r + kC[5]) /
           ((((kD[0] * r + kD[1]) * r + kD[2]) * r + kD[3]) * r + 1.0);
  }
  const double r = q - 0.5;
  const double s = r * r;
  return (((((kA[0] * s + kA[1]) * s + kA[2]) * s + kA[3]) * s + kA[4]) * s + kA[5]) * r /
         (((((kB[0] * s + kB[1]) * s + kB[2]) * s + kB[3]) * s + kB[4]) * s + 1.0);
}

}  // namespace

const core::ParamTable<BootstrapSettings>& BootstrapParamTable() {
  static const core::ParamTable<BootstrapSettings> table = [] {
    core::ParamTable<BootstrapSettings> t("bootstrap");
    t.Integer("resamples", &BootstrapSettings::resamples, core::Closed(kMinResamples, kMaxResamples),
              "bootstrap resamples of the confidence intervals");
    t.Real("confidence", &BootstrapSettings::confidence, "-", core::Range{0.0, 1.0, true, true},
           "confidence level of the intervals");
    return t;
  }();
  return table;
}

void ValidateBootstrap(const BootstrapSettings& settings) {
  if (settings.resamples < kMinResamples || settings.resamples > kMaxResamples) {
    throw std::invalid_argument("bootstrap: resamples must be in [10, 100000], got " +
                                std::to_string(settings.resamples));
  }
  if (!(settings.confidence > 0.0 && settings.confidence < 1.0)) {
    throw std::invalid_argument("bootstrap: confidence must be in (0, 1), got " + std::to_string(settings.confidence));
  }
}

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("NormalQuantile: p must be in (0, 1)");
  // Work in the lower half: 1 - p is exact for p >= 0.5, so the quantile is odd about 0.5.
  const bool upper = p > 0.5;
  const double q = upper ? 1.0 - p : p;
  double x = AcklamLowerHalf(q);
  // One Halley step on Phi(x) - q, with Phi from erfc (accurate in the lower tail).
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - q;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  x -= u / (1.0 + 0.5 * x * u);
  return upper ? -x : x;
}

std::uint64_t ResampleIndex(double uniform01, std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("ResampleIndex: n must be > 0");
  // For u < 1 the product never rounds up to n; the clamp keeps even u = 1 in [0, n).
  const double scaled = std::floor(uniform01 * static_cast<double>(n));
  if (!(scaled > 0.0)) return 0;
  return std::min(static_cast<std::uint64_t>(scaled), n - 1);
}

double BootstrapHalfWidth(std::span<const double> statistics, double confidence) {
  if (statistics.size() < 2) throw std::invalid_argument("BootstrapHalfWidth: need at least 2 resampled statistics");
  double mean = 0.0;
  for (const double s : statistics) mean += s;
  mean /= static_cast<double>(statistics.size());
  double sum_sq = 0.0;
  for (const double s : statistics) sum_sq += (s - mean) * (s - mean);
  const double sd = std::sqrt(sum_sq / static_cast<double>(statistics.size() - 1));
  return NormalQuantile(0.5 + 0.5 * confidence) * sd;
}

}  // namespace firetrack::sensitivity
