#pragma once
// Bootstrap confidence half-widths with SALib's convention: resample the statistic's inputs
// with replacement `resamples` times, recompute the statistic, and report
// z(0.5 + confidence / 2) x its standard deviation (ddof 1) over the resamples.

#include <cstdint>

namespace firetrack::sensitivity {

struct BootstrapSettings {
  int resamples = 1000;     // [-], [10, 100000]
  double confidence = 0.95; // [-], (0, 1)
};

/// Throws std::invalid_argument unless resamples in [10, 100000] and confidence in (0, 1).
void ValidateBootstrap(const BootstrapSettings& settings);

/// The standard normal quantile Phi^-1(p) for p in (0, 1), to about 1e-15 relative
/// (Acklam's rational approximation refined by one Halley step on erfc).
double NormalQuantile(double p);

/// Uniform integer in [0, n) from a portable generator state (core::Rng draws).
/// (Used by the estimators; exposed for the tests.)
std::uint64_t ResampleIndex(double uniform01, std::uint64_t n);

}  // namespace firetrack::sensitivity
