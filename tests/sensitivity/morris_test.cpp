// The Morris method (docs/design.md section 17): the trajectory layout on the p-level grid, seeded
// designs, and the indices of functions whose elementary effects are known in closed form.

#include "sensitivity/morris.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "sensitivity/factor.hpp"

namespace firetrack::sensitivity {
namespace {

constexpr double kStepTolerance = 1e-15;  // [-], a step against Delta (an ulp or two of rounding)

// For each trajectory of `u` (k + 1 rows each), the factor that moves between rows s and s + 1.
std::vector<std::vector<int>> MovedFactors(const Eigen::MatrixXd& u) {
  const Eigen::Index k = u.cols();
  std::vector<std::vector<int>> moved;
  for (Eigen::Index t = 0; t < u.rows() / (k + 1); ++t) {
    moved.emplace_back();
    for (Eigen::Index s = 0; s < k; ++s) {
      const Eigen::Index a = t * (k + 1) + s;
      int changed = 0, which = -1;
      for (Eigen::Index i = 0; i < k; ++i) {
        if (u(a + 1, i) != u(a, i)) ++changed, which = static_cast<int>(i);
      }
      EXPECT_EQ(changed, 1) << "trajectory " << t << " step " << s;
      moved.back().push_back(which);
    }
  }
  return moved;
}

void ExpectMorrisLayout(int k, int r, int p, double delta) {
  const Eigen::MatrixXd u = MorrisSample(k, {.trajectories = r, .levels = p}, 42);
  ASSERT_EQ(u.rows(), r * (k + 1));
  ASSERT_EQ(u.cols(), k);
  const std::vector<std::vector<int>> moved = MovedFactors(u);
  for (int t = 0; t < r; ++t) {
    // Every factor moves exactly once, by +Delta or -Delta.
    EXPECT_EQ(std::set<int>(moved[t].begin(), moved[t].end()).size(), static_cast<std::size_t>(k)) << t;
    for (int s = 0; s < k; ++s) {
      const int i = moved[t][s];
      if (i < 0) continue;
      const Eigen::Index a = t * (k + 1) + s;
      EXPECT_NEAR(std::abs(u(a + 1, i) - u(a, i)), delta, kStepTolerance) << t << " " << s;
    }
  }
  // Every coordinate is a level j / (p - 1) in [0, 1].
  for (Eigen::Index r0 = 0; r0 < u.rows(); ++r0) {
    for (Eigen::Index i = 0; i < k; ++i) {
      const double level = u(r0, i) * (p - 1);
      EXPECT_NEAR(level, std::round(level), 1e-12);
      EXPECT_GE(u(r0, i), 0.0);
      EXPECT_LE(u(r0, i), 1.0);
    }
  }
}

TEST(MorrisSampleTest, TrajectoriesStepOneFactorAtATimeByDeltaOnTheGrid) {
  // Oracles: Delta = p / (2 (p - 1)) by hand: 2/3 for p = 4, 3/5 for p = 6, 1 for p = 2.
  ExpectMorrisLayout(5, 20, 4, 2.0 / 3.0);
  ExpectMorrisLayout(3, 10, 6, 0.6);
  ExpectMorrisLayout(4, 10, 2, 1.0);
  EXPECT_EQ(MorrisDelta(4), 2.0 / 3.0);
  EXPECT_EQ(MorrisDelta(6), 0.6);
}

TEST(MorrisSampleTest, OrdersDirectionsAndBaseLevelsVaryAcrossTrajectories) {
  constexpr int kR = 200, kK = 4;
  const Eigen::MatrixXd u = MorrisSample(kK, {.trajectories = kR, .levels = 4}, 5);
  const std::vector<std::vector<int>> moved = MovedFactors(u);
  std::set<int> first_moved;
  int up = 0, down = 0;
  std::set<double> start_values;
  for (int t = 0; t < kR; ++t) {
    first_moved.insert(moved[t][0]);
    const Eigen::Index a = t * (kK + 1);
    (u(a + 1, moved[t][0]) > u(a, moved[t][0]) ? up : down)++;
    for (int i = 0; i < kK; ++i) start_values.insert(u(a, i));
  }
  // Each factor moves first about 50 times in 200, each direction about 100 times: these
  // bounds are more than 5 binomial standard deviations wide.
  EXPECT_EQ(first_moved.size(), static_cast<std::size_t>(kK));
  EXPECT_GT(up, 60);
  EXPECT_GT(down, 60);
  // With p = 4 a start coordinate is x* in {0, 1/3} or x* + Delta in {2/3, 1}: all four occur.
  EXPECT_EQ(start_values.size(), 4u);
}

TEST(MorrisSampleTest, TheSameSeedGivesTheSameDesignAndAnotherSeedAnother) {
  const MorrisSettings settings{.trajectories = 10, .levels = 4};
  EXPECT_EQ(MorrisSample(6, settings, 17), MorrisSample(6, settings, 17));
  EXPECT_NE(MorrisSample(6, settings, 17), MorrisSample(6, settings, 18));
}

TEST(MorrisSampleTest, SettingsOutsideTheirRangesAreRefused) {
  EXPECT_THROW(ValidateMorris({.trajectories = 1}), std::invalid_argument);
  EXPECT_THROW(ValidateMorris({.levels = 5}), std::invalid_argument);
  EXPECT_THROW(ValidateMorris({.levels = 0}), std::invalid_argument);
  EXPECT_THROW(ValidateMorris({.levels = 1002}), std::invalid_argument);
  EXPECT_THROW(MorrisSample(0, {}, 1), std::invalid_argument);
  EXPECT_THROW(MorrisDelta(3), std::invalid_argument);
}

// y = sum c_i x_i on physical bounds: every elementary effect of factor i in unit
// coordinates is c_i (hi_i - lo_i).
TEST(MorrisAnalysisTest, LinearFunctionHasConstantEffectsCTimesTheRange) {
  const std::vector<Factor> factors = {{.name = "a", .lo = 0.0, .hi = 10.0},
                                       {.name = "b", .lo = -5.0, .hi = 5.0},
                                       {.name = "c", .lo = 100.0, .hi = 101.5}};
  const double c[] = {2.0, -3.0, 0.5};
  const Eigen::MatrixXd u = MorrisSample(3, {.trajectories = 30, .levels = 4}, 3);
  const Eigen::MatrixXd x = ToPhysical(factors, u);
  std::vector<double> y;
  for (Eigen::Index r = 0; r < x.rows(); ++r) y.push_back(c[0] * x(r, 0) + c[1] * x(r, 1) + c[2] * x(r, 2));
  const MorrisIndices m = AnalyzeMorris(u, y, {}, 11);
  for (int i = 0; i < 3; ++i) {
    const double effect = c[i] * (factors[i].hi - factors[i].lo);  // 20, -30, 0.75
    const double tolerance = 1e-12 * std::abs(effect);
    EXPECT_NEAR(m.mu[i], effect, tolerance) << i;
    EXPECT_NEAR(m.mu_star[i], std::abs(effect), tolerance) << i;
    EXPECT_NEAR(m.sigma[i], 0.0, tolerance) << i;
    EXPECT_NEAR(m.mu_star_conf[i], 0.0, tolerance) << i;
  }
  EXPECT_LT(m.mu[1], 0.0);
  EXPECT_NEAR(m.mu[1], -m.mu_star[1], 1e-12 * m.mu_star[1]);
}

TEST(MorrisAnalysisTest, AProductTermHasSpreadEffectsAndAnAbsentFactorNone) {
  // y = x1 x2 on [0, 1]^3: EE_1 = x2 and EE_2 = x1 at the step, so both vary over the levels;
  // x3 does not enter y.
  const Eigen::MatrixXd u = MorrisSample(3, {.trajectories = 40, .levels = 4}, 8);
  std::vector<double> y;
  for (Eigen::Index r = 0; r < u.rows(); ++r) y.push_back(u(r, 0) * u(r, 1));
  const MorrisIndices m = AnalyzeMorris(u, y, {}, 12);
  // x2 at a step of x1 is one of the levels {0, 1/3, 2/3, 1}, not all equal in 40
  // trajectories: a standard deviation of a few tenths.
  EXPECT_GT(m.sigma[0], 0.1);
  EXPECT_GT(m.sigma[1], 0.1);
  EXPECT_GT(m.mu_star[0], 0.1);
  EXPECT_EQ(m.mu_star[2], 0.0);
  EXPECT_EQ(m.sigma[2], 0.0);
  EXPECT_EQ(m.mu_star_conf[2], 0.0);
}

TEST(MorrisAnalysisTest, EffectsUseTheSignedUnitStep) {
  // Two hand-made trajectories in one factor: up from 0 to 2/3 and down from 1 to 1/3, with
  // y = 3 u: both effects are 3.
  Eigen::MatrixXd u(4, 1);
  u << 0.0, 2.0 / 3.0, 1.0, 1.0 / 3.0;
  const std::vector<double> y = {0.0, 2.0, 3.0, 1.0};
  const std::vector<std::vector<double>> ee = MorrisElementaryEffects(u, y);
  ASSERT_EQ(ee.size(), 1u);
  ASSERT_EQ(ee[0].size(), 2u);
  EXPECT_DOUBLE_EQ(ee[0][0], 3.0);
  EXPECT_DOUBLE_EQ(ee[0][1], 3.0);
}

TEST(MorrisAnalysisTest, ABrokenDesignOrAMismatchedOutputIsRefused) {
  Eigen::MatrixXd u = MorrisSample(2, {.trajectories = 3, .levels = 4}, 1);
  const std::vector<double> y(static_cast<std::size_t>(u.rows()), 1.0);
  EXPECT_THROW(MorrisElementaryEffects(u, std::vector<double>(y.size() - 1, 1.0)), std::invalid_argument);
  EXPECT_THROW(MorrisElementaryEffects(u.topRows(5), std::vector<double>(5, 1.0)), std::invalid_argument);
  Eigen::MatrixXd two_moves = u;
  two_moves.row(1) = two_moves.row(0).array() + 0.25;  // row 1 differs from row 0 in both factors
  EXPECT_THROW(MorrisElementaryEffects(two_moves, y), std::invalid_argument);
  Eigen::MatrixXd standing = u;
  standing.row(1) = standing.row(0);
  EXPECT_THROW(MorrisElementaryEffects(standing, y), std::invalid_argument);
  Eigen::MatrixXd twice(3, 2);
  twice << 0.0, 0.0, 2.0 / 3.0, 0.0, 0.0, 0.0;  // factor 0 moves up and back, factor 1 never
  EXPECT_THROW(MorrisElementaryEffects(twice, std::vector<double>(3, 1.0)), std::invalid_argument);
  EXPECT_THROW(AnalyzeMorris(u, y, {.resamples = 5}, 1), std::invalid_argument);
}

TEST(MorrisAnalysisTest, TheSameSeedGivesTheSameIntervalsAndAnotherSeedOthers) {
  const Eigen::MatrixXd u = MorrisSample(2, {.trajectories = 20, .levels = 4}, 2);
  std::vector<double> y;
  for (Eigen::Index r = 0; r < u.rows(); ++r) y.push_back(std::sin(6.0 * u(r, 0)) * u(r, 1) + u(r, 1));
  const MorrisIndices a = AnalyzeMorris(u, y, {}, 5), b = AnalyzeMorris(u, y, {}, 5), c = AnalyzeMorris(u, y, {}, 6);
  EXPECT_EQ(a.mu_star_conf, b.mu_star_conf);
  EXPECT_NE(a.mu_star_conf, c.mu_star_conf);
  EXPECT_EQ(a.mu_star, c.mu_star);  // the indices themselves do not depend on the seed
}

}  // namespace
}  // namespace firetrack::sensitivity
