#include "fire/spread_model.hpp"

#include <gtest/gtest.h>

namespace firetrack::fire {
namespace {

// docs/design.md section 4 check values at U = 5 m/s, R = 25 m/min.
TEST(SpreadModelTest, MatchesTheDesignCheckValuesAtFiveMetresPerSecond) {
  EXPECT_NEAR(LengthToBreadth(5.0), 3.192166, 1e-6);
  EXPECT_NEAR(HeadToBack(LengthToBreadth(5.0)), 38.733884, 1e-6);
  EXPECT_NEAR(CentreDriftRate_m_per_min(25.0, 5.0), 12.177285, 1e-6);
}

TEST(SpreadModelTest, NoWindGivesACircleThatDoesNotDrift) {
  EXPECT_NEAR(LengthToBreadth(0.0), 1.0, 1e-12);
  EXPECT_NEAR(HeadToBack(1.0), 1.0, 1e-12);
  EXPECT_NEAR(CentreDriftRate_m_per_min(25.0, 0.0), 0.0, 1e-9);
}

TEST(SpreadModelTest, DriftGrowsWithWindAndStaysBelowHalfTheSpreadRate) {
  double previous = 0.0;
  for (double u = 0.5; u <= 30.0; u += 0.5) {
    const double c = CentreDriftRate_m_per_min(25.0, u);
    EXPECT_GT(c, previous) << "U = " << u;
    EXPECT_LT(c, 12.5) << "U = " << u;  // c = R (1 - 1/HB) / 2 < R / 2
    previous = c;
  }
}

TEST(SpreadModelTest, RejectsADegenerateLengthToBreadthRatio) {
  EXPECT_THROW(HeadToBack(0.5), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::fire
