#include "sim/deployment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace firetrack::sim {
namespace {

TEST(DeploymentTest, NoTwoCoverageCirclesOverlap) {
  for (int n : {1, 2, 7, 8, 15, 19, 40, 100}) {
    const double r = 100.0;
    const auto p = HexagonalPacking(n, r, core::Vec2(1000, 1000));
    ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        EXPECT_GE((p[i] - p[j]).norm(), 2.0 * r - 1e-9) << n << ": " << i << ", " << j;
  }
}

TEST(DeploymentTest, FirstRingIsTheCentreThenSixNeighboursCounterClockwiseFromEast) {
  const auto p = HexagonalPacking(7, 100.0, core::Vec2(1000, 1000));
  EXPECT_NEAR((p[0] - core::Vec2(1000, 1000)).norm(), 0.0, 1e-12);
  for (int i = 1; i < 7; ++i) {
    const core::Vec2 r = p[i] - core::Vec2(1000, 1000);
    EXPECT_NEAR(r.norm(), 200.0, 1e-9);
    const double expected_deg = 60.0 * (i - 1);
    double deg = std::atan2(r.y(), r.x()) * 180.0 / M_PI;
    if (deg < -1e-9) deg += 360.0;
    EXPECT_NEAR(deg, expected_deg, 1e-9) << i;
  }
}

TEST(DeploymentTest, NearestFirstAndDeterministic) {
  const auto a = HexagonalPacking(15, 100.0, core::Vec2(1000, 1000));
  const auto b = HexagonalPacking(15, 100.0, core::Vec2(1000, 1000));
  EXPECT_EQ(a, b);
  for (std::size_t i = 1; i < a.size(); ++i) {
    EXPECT_LE((a[i - 1] - core::Vec2(1000, 1000)).norm(), (a[i] - core::Vec2(1000, 1000)).norm() + 1e-6);
  }
  // 15 = centre + 6 at 2r + 6 at 2r sqrt 3 + 2 at 4r.
  EXPECT_NEAR((a[14] - core::Vec2(1000, 1000)).norm(), 400.0, 1e-9);
  EXPECT_NEAR((a[12] - core::Vec2(1000, 1000)).norm(), 200.0 * std::sqrt(3.0), 1e-9);
}

TEST(DeploymentTest, RejectsBadArguments) {
  EXPECT_THROW(HexagonalPacking(0, 100.0, core::Vec2(0, 0)), std::invalid_argument);
  EXPECT_THROW(HexagonalPacking(3, 0.0, core::Vec2(0, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::sim
