#pragma once
// Bootstrap confidence half-widths with SALib's convention: resample the statistic's inputs
// with replacement `resamples` times, recompute the statistic, and report
// z(0.5 + confidence / 2) x its standard deviation (ddof 1) over the resamples.

#include <cstdint>
#include <span>

#include "core/param_table_fwd.hpp"

namespace firetrack::sensitivity {

struct BootstrapSettings {
  int resamples = 1000;     // [-], [10, 100000]
  double confidence = 0.95; // [-], (0, 1)
};

/// Its keys in a study file's `bootstrap:` section, with their ranges and meanings (the readers
/// and docs/configuration.md take them from here).
const core::ParamTable<BootstrapSettings>& BootstrapParamTable();

/// Throws std::invalid_argument unless resamples in [10, 100000] and confidence in (0, 1).
void ValidateBootstrap(const BootstrapSettings& settings);

/// The standard normal quantile Phi^-1(p) for p in (0, 1), to about 1e-15 relative
/// (Acklam's rational approximation refined by one Halley step on erfc). It works on the
/// lower half, so NormalQuantile(1 - p) == -NormalQuantile(p) whenever 1 - p is exact.
/// Throws std::invalid_argument outside (0, 1).
double NormalQuantile(double p);

/// The index in [0, n) that one uniform draw u in [0, 1) (core::Rng::Uniform01) picks:
/// floor(u n), clamped to n - 1 so that even u = 1 stays in range (for u < 1 and n <= 2^53
/// the product rounds down, never up to n). Every resampled index, and Morris' base levels
/// and Fisher-Yates swaps, are such draws. Throws std::invalid_argument for n = 0.
std::uint64_t ResampleIndex(double uniform01, std::uint64_t n);

/// NormalQuantile(0.5 + confidence / 2) x the standard deviation (ddof 1) of `statistics`,
/// the statistic recomputed on each resample. Throws std::invalid_argument for fewer than 2.
double BootstrapHalfWidth(std::span<const double> statistics, double confidence);

}  // namespace firetrack::sensitivity
