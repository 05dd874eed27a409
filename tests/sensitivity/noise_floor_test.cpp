// The noise floors (sensitivity/noise_floor.hpp) against a second computation: Morris
// designs whose outputs are pure noise of a known standard error, analysed as a study would.

#include "sensitivity/noise_floor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "sensitivity/morris.hpp"

namespace firetrack::sensitivity {
namespace {

// Issue 25: the floor was that of one elementary effect, 2 sqrt(2) SE / Delta, while mu_star
// averages r of them. Oracle: 1000 pure-noise studies (each point's output N(0, SE^2)),
// mu_star = mean |EE| computed here from the elementary effects. The new floor is exceeded by
// pure noise a few percent of the time (its "mean + 2 sd" of a nearly normal mean); the old
// one almost never at r = 10, so it hid real effects below it.
TEST(NoiseFloorTest, MorrisFloorIsTheLevelOfMuStarOfPureNoiseForRTrajectories) {
  constexpr double kSe = 0.01;
  constexpr int kFactors = 2, kTrials = 1000;
  for (const int r : {2, 4, 10, 40}) {
    const MorrisSettings settings{.trajectories = r, .levels = 4};
    const double delta = MorrisDelta(settings.levels);
    const double floor = MorrisNoiseFloor(kSe, delta, r);
    core::Rng noise(99);
    int below = 0, below_single = 0, values = 0;
    double sum = 0.0;
    for (int t = 0; t < kTrials; ++t) {
      const Eigen::MatrixXd u = MorrisSample(kFactors, settings, static_cast<std::uint64_t>(t) + 1);
      std::vector<double> y;
      for (Eigen::Index row = 0; row < u.rows(); ++row) y.push_back(noise.Normal(0.0, kSe));
      for (const std::vector<double>& ee : MorrisElementaryEffects(u, y)) {
        double mu_star = 0.0;
        for (const double e : ee) mu_star += std::abs(e) / static_cast<double>(ee.size());
        below += mu_star < floor ? 1 : 0;
        below_single += mu_star < 2.0 * std::numbers::sqrt2 * kSe / delta ? 1 : 0;
        sum += mu_star;
        ++values;
      }
    }
    const double share = static_cast<double>(below) / values;
    // E mu_star = E|EE| = sqrt(2/pi) sqrt(2) SE / Delta for any r.
    EXPECT_NEAR(sum / values, std::sqrt(2.0 / std::numbers::pi) * std::numbers::sqrt2 * kSe / delta,
                0.03 * std::numbers::sqrt2 * kSe / delta) << "r = " << r;
    EXPECT_GT(share, 0.94) << "r = " << r;
    EXPECT_LT(share, 0.995) << "r = " << r;
    if (r >= 10) {
      EXPECT_GT(static_cast<double>(below_single) / values, 0.999) << "r = " << r;
    }
    RecordProperty("below_floor_r" + std::to_string(r), std::to_string(share));
  }
  // r = 1: the level of one |EE|, about the former 2 sqrt(2) SE / Delta.
  const double single = 2.0 * std::numbers::sqrt2 * kSe / (2.0 / 3.0);
  EXPECT_NEAR(MorrisNoiseFloor(kSe, 2.0 / 3.0, 1), single, 0.003 * single);
}

}  // namespace
}  // namespace firetrack::sensitivity
