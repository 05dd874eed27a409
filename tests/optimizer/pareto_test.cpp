#include "optimizer/pareto.hpp"

#include <gtest/gtest.h>

namespace firetrack::optimizer {
namespace {

TEST(ParetoTest, NonDominatedKeepsTheFrontInAscendingCoverage) {
  const std::vector<CoverageEnergy> p = {{0.5, 0.9}, {0.9, 0.5}, {0.4, 0.4}, {0.7, 0.7}, {0.7, 0.6}, {0.9, 0.5}};
  const std::vector<std::size_t> front = NonDominated(p);
  EXPECT_EQ(front, (std::vector<std::size_t>{0, 3, 1, 5}));  // duplicates (0.9, 0.5) both kept
}

TEST(ParetoTest, HypervolumeOfOnePointIsItsRectangle) {
  EXPECT_NEAR(Hypervolume({{0.5, 0.4}}), 0.2, 1e-12);
  // Two points: union of two rectangles, 0.5 * 0.4 + 0.8 * 0.2 - 0.5 * 0.2.
  EXPECT_NEAR(Hypervolume({{0.5, 0.4}, {0.8, 0.2}}), 0.26, 1e-12);
  EXPECT_EQ(Hypervolume({{0.0, 0.4}, {0.3, 0.0}}), 0.0);
  EXPECT_EQ(Hypervolume({}), 0.0);
}

TEST(ParetoTest, BalancedIsTheMostEnergyAmongFullCoverage) {
  const std::vector<CoverageEnergy> front = {{0.95, 0.9}, {0.99, 0.6}, {0.995, 0.5}, {1.0, 0.4}};
  EXPECT_EQ(BalancedIndex(front), 1);
  EXPECT_EQ(BalancedIndex(front, 0.999), 3);
}

TEST(ParetoTest, BalancedFallsBackToTheMostCoverage) {
  const std::vector<CoverageEnergy> front = {{0.5, 0.9}, {0.97, 0.3}, {0.97, 0.35}, {0.8, 0.5}};
  EXPECT_EQ(BalancedIndex(front), 2);  // highest FC, tie broken by RE
  EXPECT_EQ(BalancedIndex({}), -1);
}

TEST(ParetoTest, BalancedTiesGoToTheHigherCoverageThenTheLowerIndex) {
  const std::vector<CoverageEnergy> front = {{0.99, 0.5}, {1.0, 0.5}, {1.0, 0.5}};
  EXPECT_EQ(BalancedIndex(front), 1);
}

}  // namespace
}  // namespace firetrack::optimizer
