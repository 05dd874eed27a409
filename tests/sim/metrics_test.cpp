#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace firetrack::sim {
namespace {

core::UavState Uav(double x, double y, double z) {
  core::UavState u;
  u.p_WB = core::Vec3(x, y, z);
  return u;
}

TEST(MetricsTest, CoverageIsIntensityWeightedAndOverlapCountsOnce) {
  // Two overlapping circles of radius 100 at x = 0 and x = 150; a point at x = 75 lies in both.
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100), Uav(150, 0, 100)};
  const std::vector<core::BoundaryPoint> b = {{75, 0, 10}, {0, 100, 2}, {400, 0, 8}};
  const CoverageSample s = MeasureCoverage(b, uavs);
  EXPECT_DOUBLE_EQ(s.total_value, 20.0);
  EXPECT_DOUBLE_EQ(s.covered_value, 12.0);  // 10 once, 2 on the rim (inclusive)
  EXPECT_DOUBLE_EQ(s.weighted(), 0.6);
  EXPECT_EQ(s.covered_points, 2u);
  EXPECT_DOUBLE_EQ(s.points(), 2.0 / 3.0);
}

TEST(MetricsTest, CoverageRadiusIsTheAltitudeAndCrashedUavsCoverNothing) {
  std::vector<core::UavState> uavs = {Uav(0, 0, 150)};
  const std::vector<core::BoundaryPoint> b = {{120, 80, 1}};  // 144.2 m away
  EXPECT_DOUBLE_EQ(MeasureCoverage(b, uavs).weighted(), 1.0);
  uavs[0].p_WB.z() = 140;
  EXPECT_DOUBLE_EQ(MeasureCoverage(b, uavs).weighted(), 0.0);
  uavs[0].p_WB.z() = 150;
  uavs[0].crashed = true;
  EXPECT_DOUBLE_EQ(MeasureCoverage(b, uavs).weighted(), 0.0);
}

TEST(MetricsTest, AnEmptyBoundaryCountsAsCovered) {
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100)};
  const CoverageSample s = MeasureCoverage({}, uavs);
  EXPECT_DOUBLE_EQ(s.weighted(), 1.0);
  EXPECT_DOUBLE_EQ(s.points(), 1.0);
}

}  // namespace
}  // namespace firetrack::sim
