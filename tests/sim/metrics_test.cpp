#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/rng.hpp"
#include "sim/metrics_accumulator.hpp"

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

TEST(MetricsTest, DistanceOutsideTheAoiIsTheDistanceToItsNearestPoint) {
  const core::Aoi aoi{2000.0, 1000.0};
  EXPECT_EQ(DistanceOutsideAoi_m({500, 500}, aoi), 0.0);
  EXPECT_EQ(DistanceOutsideAoi_m({0, 1000}, aoi), 0.0);     // on a corner
  EXPECT_EQ(DistanceOutsideAoi_m({2100, 500}, aoi), 100.0);  // beyond the east edge
  EXPECT_EQ(DistanceOutsideAoi_m({500, -7}, aoi), 7.0);
  EXPECT_EQ(DistanceOutsideAoi_m({-30, 1040}, aoi), 50.0);   // beyond the north-west corner: 3-4-5
  EXPECT_EQ(DistanceOutsideAoi_m({2060, -80}, aoi), 100.0);  // south-east: 6-8-10
}

// A hand-made path of 6 steps of 0.5 s on a 2000 m x 1000 m AOI, worked out by hand: UAV 0
// is beyond the AOI by more than its coverage radius (its altitude, strictly) in steps 3
// and 4 only (1 s); UAV 1 in every step (3 s); UAV 2, beyond it throughout, crashes in
// step 2 and from then on counts nothing (steps 0 and 1: 1 s).
TEST(MetricsTest, TimeOutsideTheAoiCountsLiveStepsBeyondTheCoverageRadius) {
  const core::Aoi aoi{2000.0, 1000.0};
  const std::vector<std::vector<core::Vec3>> path = {
      {{1000, 500, 120}, {2500, 500, 100}, {-150, 500, 100}},   // 0: inside; 500 > 100; 150 > 100
      {{-100, 500, 120}, {2500, 500, 100}, {-150, 500, 100}},   // 1: 100 < 120
      {{-120, 500, 120}, {2500, 500, 100}, {-150, 500, 100}},   // 2: 120 = 120, not more; 2 crashes
      {{-121, 500, 120}, {2500, 500, 100}, {-150, 500, 100}},   // 3: 121 > 120
      {{-90, -90, 120}, {2500, 500, 100}, {-150, 500, 100}},    // 4: 127.3 > 120 (a corner)
      {{-90, -90, 130}, {2500, 500, 100}, {-150, 500, 100}}};   // 5: 127.3 < 130
  MetricsAccumulator acc(3);
  std::vector<core::UavState> uavs(3);
  for (std::size_t k = 0; k < path.size(); ++k) {
    for (std::size_t i = 0; i < 3; ++i) uavs[i].p_WB = path[k][i];
    uavs[2].crashed = k >= 2;
    acc.AddTimeOutside(uavs, aoi, 0.5);
  }
  const RunMetrics m = acc.Finish(static_cast<int>(path.size()), uavs);
  EXPECT_EQ(m.per_uav[0].time_outside_aoi_s, 1.0);
  EXPECT_EQ(m.per_uav[1].time_outside_aoi_s, 3.0);
  EXPECT_EQ(m.per_uav[2].time_outside_aoi_s, 1.0);
  EXPECT_EQ(m.time_outside_aoi_s, 5.0);
}

TEST(MetricsTest, MinimumSeparationIsTheSmallestEigenDistanceBetweenLiveUavs) {
  // Fleets of 2..130 with some crashed, at positions drawn at random and, for some UAVs, on a
  // 5 m lattice (many equal separations), one step each: the accumulator's minimum must be
  // exactly the smallest (p_i - p_j).norm() over live pairs as Eigen computes it. About one
  // pair in five rounds differently when the three squares are summed in another order, so
  // the many small fleets tell the orders apart.
  core::Rng rng(42);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = trial % 100 == 99 ? 130 : 2 + trial % 6;
    std::vector<core::UavState> uavs(n);
    for (int i = 0; i < n; ++i) {
      const bool lattice = (i + trial) % 4 == 0;
      uavs[i].p_WB = lattice ? core::Vec3(5.0 * static_cast<int>(rng.Uniform(0, 40)),
                                          5.0 * static_cast<int>(rng.Uniform(0, 40)), 100.0)
                             : core::Vec3(rng.Uniform(0, 2000), rng.Uniform(0, 2000), rng.Uniform(100, 150));
      uavs[i].crashed = n > 2 && (i * 5 + trial) % 9 == 0;
    }
    double want2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (!uavs[i].crashed && !uavs[j].crashed) want2 = std::min(want2, (uavs[i].p_WB - uavs[j].p_WB).squaredNorm());
      }
    }
    MetricsAccumulator acc(n);
    acc.AddStepEnd(0, std::vector<char>(n, 1), uavs, {}, 0);
    ASSERT_EQ(acc.Finish(1, uavs).min_separation_m, std::sqrt(want2)) << n << " UAVs, trial " << trial;
  }
}

TEST(MetricsTest, MinimumSeparationIsInfiniteWithFewerThanTwoLiveUavs) {
  MetricsAccumulator acc(3);
  std::vector<core::UavState> uavs = {Uav(0, 0, 100), Uav(10, 0, 100), Uav(20, 0, 100)};
  uavs[0].crashed = uavs[2].crashed = true;
  acc.AddStepEnd(0, std::vector<char>(3, 1), uavs, {}, 0);
  EXPECT_EQ(acc.Finish(1, uavs).min_separation_m, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace firetrack::sim
