#include "sim/association.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace firetrack::sim {
namespace {

core::UavState Uav(double x, double y, double z) {
  core::UavState u;
  u.p_WB = core::Vec3(x, y, z);
  return u;
}

TEST(AssociationTest, EachPointGoesToItsNearestUavAndTiesToTheLowestIndex) {
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100), Uav(200, 0, 100)};
  // The point at x = 100 is equidistant: it goes to UAV 0.
  const std::vector<core::BoundaryPoint> b = {{10, 0, 1}, {100, 0, 2}, {190, 0, 3}, {250, 0, 4}};
  control::PotentialFieldParams params;
  params.boundary_points = 5;
  Association a;
  a.Compute(b, uavs, params);
  EXPECT_EQ(a.associated_count(0), 2);
  EXPECT_EQ(a.associated_count(1), 2);
  ASSERT_EQ(a.targets(0).size(), 2u);
  EXPECT_FLOAT_EQ(a.targets(0)[0].x_m, 10.0f);  // nearest first
  EXPECT_FLOAT_EQ(a.targets(0)[1].x_m, 100.0f);
  ASSERT_EQ(a.targets(1).size(), 2u);
  EXPECT_FLOAT_EQ(a.targets(1)[0].x_m, 190.0f);
  // nI: UAV 0 covers x <= 100 (values 1 + 2), UAV 1 covers 100..300 (2 + 3 + 4).
  EXPECT_DOUBLE_EQ(a.covered_intensity(0), 3.0);
  EXPECT_DOUBLE_EQ(a.covered_intensity(1), 9.0);
}

TEST(AssociationTest, KeepsTheMNearestAndEqualDistancesKeepBoundaryOrder) {
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100)};
  const std::vector<core::BoundaryPoint> b = {{50, 0, 1}, {0, 30, 2}, {0, -30, 3}, {-20, 0, 4}, {90, 0, 5}};
  control::PotentialFieldParams params;
  params.boundary_points = 3;
  Association a;
  a.Compute(b, uavs, params);
  ASSERT_EQ(a.targets(0).size(), 3u);
  EXPECT_DOUBLE_EQ(a.targets(0)[0].fim_value, 4.0);  // 20 m
  EXPECT_DOUBLE_EQ(a.targets(0)[1].fim_value, 2.0);  // 30 m, index 1
  EXPECT_DOUBLE_EQ(a.targets(0)[2].fim_value, 3.0);  // 30 m, index 2
}

TEST(AssociationTest, AUavWithoutPointsUsesTheMNearestOverall) {
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100), Uav(1000, 0, 100)};
  const std::vector<core::BoundaryPoint> b = {{10, 0, 1}, {20, 0, 2}, {30, 0, 3}};
  control::PotentialFieldParams params;
  params.boundary_points = 2;
  Association a;
  a.Compute(b, uavs, params);
  EXPECT_EQ(a.associated_count(1), 0);
  ASSERT_EQ(a.targets(1).size(), 2u);
  EXPECT_FLOAT_EQ(a.targets(1)[0].x_m, 30.0f);
  EXPECT_FLOAT_EQ(a.targets(1)[1].x_m, 20.0f);
}

TEST(AssociationTest, CentroidModeGivesOneWeightedTargetAtTheMeanOfTheAssociatedPoints) {
  const std::vector<core::UavState> uavs = {Uav(0, 0, 100)};
  const std::vector<core::BoundaryPoint> b = {{10, 0, 1}, {20, 10, 2}, {30, 20, 6}};
  control::PotentialFieldParams params;
  params.boundary_target = control::BoundaryTarget::kCentroid;
  Association a;
  a.Compute(b, uavs, params);
  ASSERT_EQ(a.targets(0).size(), 1u);
  EXPECT_FLOAT_EQ(a.targets(0)[0].x_m, 20.0f);
  EXPECT_FLOAT_EQ(a.targets(0)[0].y_m, 10.0f);
  EXPECT_DOUBLE_EQ(a.targets(0)[0].fim_value, 3.0);
  EXPECT_DOUBLE_EQ(a.target_weight(), 5.0);
}

TEST(AssociationTest, NeighboursAreWithinRangeInclusiveAndCrashedUavsAreIgnored) {
  std::vector<core::UavState> uavs = {Uav(0, 0, 100), Uav(300, 0, 150), Uav(0, 300.001, 100),
                                      Uav(10, 10, 100)};
  uavs[3].crashed = true;
  const std::vector<core::BoundaryPoint> b = {{5, 5, 1}};
  Association a;
  a.Compute(b, uavs, control::PotentialFieldParams{});
  ASSERT_EQ(a.neighbours(0).size(), 1u);
  EXPECT_EQ(a.neighbours(0)[0], 1);
  EXPECT_TRUE(a.neighbours(3).empty());
  EXPECT_EQ(a.associated_count(3), 0);
  EXPECT_TRUE(a.targets(3).empty());
  EXPECT_EQ(a.associated_count(0), 1);
}

}  // namespace
}  // namespace firetrack::sim
