// Bootstrap half-widths and the normal quantile behind them (SALib's convention): published
// quantiles, the clamp of the resample index, and the coverage of Morris' mu_star interval
// on effects drawn from a known distribution.

#include "sensitivity/bootstrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/rng.hpp"
#include "sensitivity/morris.hpp"

namespace firetrack::sensitivity {
namespace {

TEST(BootstrapTest, NormalQuantileMatchesPublishedValues) {
  // Oracles: the tabulated quantiles (as scipy.stats.norm.ppf prints them), to 1e-12.
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.995), 2.5758293035489004, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.9), 1.2815515655446004, 1e-12);
  EXPECT_NEAR(NormalQuantile(0.84134474606854293), 1.0, 1e-12);  // Phi(1)
  EXPECT_EQ(NormalQuantile(0.5), 0.0);
}

TEST(BootstrapTest, NormalQuantileIsSymmetricAndInvertsPhiIntoTheTails) {
  EXPECT_NEAR(NormalQuantile(0.025), -1.959963984540054, 1e-12);
  for (const double p : {1e-12, 1e-5, 0.01, 0.02425, 0.1, 0.3, 0.49}) {
    EXPECT_EQ(NormalQuantile(1.0 - p), -NormalQuantile(1.0 - (1.0 - p))) << p;
  }
  for (const double p : {1e-300, 1e-100, 1e-12, 1e-5, 0.01, 0.02425, 0.1, 0.3, 0.49, 0.7, 0.99}) {
    // Oracle: Phi(x) = erfc(-x / sqrt 2) / 2 gives p back. Phi's relative condition number
    // at x is about 1 + x^2, so the tolerance is 8 ulps of x through it.
    const double x = NormalQuantile(p);
    const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * (1.0 + x * x);
    EXPECT_NEAR(0.5 * std::erfc(-x / std::numbers::sqrt2) / p, 1.0, tolerance) << p;
  }
  EXPECT_THROW(NormalQuantile(0.0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(1.0), std::invalid_argument);
  EXPECT_THROW(NormalQuantile(std::nan("")), std::invalid_argument);
}

TEST(BootstrapTest, ResampleIndexIsFloorOfUTimesNClampedBelowN) {
  EXPECT_EQ(ResampleIndex(0.0, 7), 0u);
  EXPECT_EQ(ResampleIndex(0.5, 7), 3u);
  EXPECT_EQ(ResampleIndex(6.0 / 7.0, 7), 6u);
  // The largest draw below 1 picks the last index (the product rounds down, never up to n),
  // and u = 1 itself is clamped to it.
  for (const std::uint64_t n : {std::uint64_t{7}, std::uint64_t{1000003}, std::uint64_t{1} << 53}) {
    EXPECT_EQ(ResampleIndex(std::nextafter(1.0, 0.0), n), n - 1) << n;
  }
  EXPECT_EQ(ResampleIndex(1.0, 7), 6u);
  EXPECT_THROW(ResampleIndex(0.5, 0), std::invalid_argument);
}

TEST(BootstrapTest, HalfWidthIsTheQuantileTimesTheSampleStandardDeviation) {
  // Oracle by hand: {1, 2, 3, 4} has variance (ddof 1) 5/3.
  const std::vector<double> stats = {1.0, 2.0, 3.0, 4.0};
  EXPECT_NEAR(BootstrapHalfWidth(stats, 0.95), 1.959963984540054 * std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_THROW(BootstrapHalfWidth(std::vector<double>{1.0}, 0.95), std::invalid_argument);
}

TEST(BootstrapTest, SettingsOutsideTheirRangesAreRefused) {
  EXPECT_NO_THROW(ValidateBootstrap({}));
  EXPECT_THROW(ValidateBootstrap({.resamples = 9}), std::invalid_argument);
  EXPECT_THROW(ValidateBootstrap({.resamples = 100001}), std::invalid_argument);
  EXPECT_THROW(ValidateBootstrap({.confidence = 0.0}), std::invalid_argument);
  EXPECT_THROW(ValidateBootstrap({.confidence = 1.0}), std::invalid_argument);
}

// A one-factor Morris design whose r elementary effects are iid Uniform(-1, 3): E|EE| = 1.25
// (1/4 of the mass on [-1, 0] with mean |EE| 1/2, 3/4 on [0, 3] with mean 3/2).
struct KnownEffects {
  Eigen::MatrixXd u;
  std::vector<double> y;
};
KnownEffects DrawKnownEffects(int trajectories, std::uint64_t seed) {
  KnownEffects d{MorrisSample(1, {.trajectories = trajectories, .levels = 4}, seed), {}};
  core::Rng rng(seed + 1000003);
  for (int t = 0; t < trajectories; ++t) {
    const double effect = rng.Uniform(-1.0, 3.0);
    d.y.push_back(0.0);
    d.y.push_back(effect * (d.u(2 * t + 1, 0) - d.u(2 * t, 0)));
  }
  return d;
}

TEST(BootstrapTest, MuStarIntervalCoversTheTrueMeanAbsoluteEffectAboutNineteenTimesInTwenty) {
  constexpr double kTrueMuStar = 1.25;
  constexpr int kRepeats = 200;
  constexpr int kTrajectories = 100;
  int covered = 0;
  for (int s = 0; s < kRepeats; ++s) {
    const KnownEffects d = DrawKnownEffects(kTrajectories, 7000 + s);
    const MorrisIndices m = AnalyzeMorris(d.u, d.y, {.resamples = 500, .confidence = 0.95}, 91 + s);
    if (std::abs(m.mu_star[0] - kTrueMuStar) <= m.mu_star_conf[0]) ++covered;
  }
  // A normal-theory bootstrap interval of a mean of 100 mildly skewed values covers a little
  // under 95 % (93.8 % and 94.6 % measured over two sets of 4000 seeds): about 188 of 200
  // expected, binomial standard deviation 3.4, so the window [180, 198] (90-99 %) lies 2.4
  // and 2.9 standard deviations below and above. These 200 seeds give 183.
  EXPECT_GE(covered, 180);
  EXPECT_LE(covered, 198);
  RecordProperty("covered_of_200", covered);
}

}  // namespace
}  // namespace firetrack::sensitivity
