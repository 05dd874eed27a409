#include "sim/soft_association.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "control/potential_field.hpp"
#include "sim/association.hpp"

namespace firetrack::sim {
namespace {

core::UavState Uav(double x, double y, double z = 120.0) {
  core::UavState u;
  u.p_WB = core::Vec3(x, y, z);
  return u;
}

// A straight boundary along y = 0, a point every 5 m from x = 0 to 400 (a fire cell's pitch).
std::vector<core::BoundaryPoint> Line() {
  std::vector<core::BoundaryPoint> b;
  for (int i = 0; i <= 80; ++i) b.push_back({static_cast<float>(5.0 * i), 0.0f, 1.0 + 0.01 * i});
  return b;
}

double Sum(const std::vector<double>& w) { return std::accumulate(w.begin(), w.end(), 0.0); }

TEST(SoftAssociationTest, AnUnambiguousAssociationGivesThePapersMNearestAtWeightOne) {
  // One UAV 5 m off the line at x = 102.5 (between points 20 and 21), a second one far
  // away: UAV 0 owns every point near it outright. Its 7 nearest lie 2.5, 2.5, 7.5, 7.5, 12.5,
  // 12.5, 17.5 m along the line, at 5.59, 9.01, 13.46, 18.20 m: ranks more than the 2 m band
  // apart, except the tie at 13.46 m that m = 5 cuts in half: weights 1, 1, 1, 1, 1/2, 1/2,
  // sum 5 = m.
  const std::vector<core::BoundaryPoint> b = Line();
  const std::vector<core::UavState> uavs = {Uav(102.5, 5.0), Uav(390.0, 300.0)};
  control::PotentialFieldParams params;
  SoftAssociation soft;
  soft.Compute(b, uavs, params);
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  soft.TargetsAt(0, core::Vec2(102.5, 5.0), targets, weights);
  EXPECT_NEAR(Sum(weights), 5.0, 1e-12);
  std::vector<double> full, half;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const double along = std::abs(targets[t].x_m - 102.5);
    if (weights[t] > 0.999) full.push_back(along);
    else half.push_back(along);
    EXPECT_TRUE(weights[t] > 0.999 || std::abs(weights[t] - 0.5) < 1e-12) << "weight " << weights[t];
  }
  std::sort(full.begin(), full.end());
  EXPECT_EQ(full, (std::vector<double>{2.5, 2.5, 7.5, 7.5}));
  EXPECT_EQ(half, (std::vector<double>{12.5, 12.5}));
  // Moved to x = 104 the fifth and sixth lie 11 and 14 m along, at 12.08 and 14.87 m: more
  // than a band apart, so the paper's five nearest at weight 1.
  soft.TargetsAt(0, core::Vec2(104.0, 5.0), targets, weights);
  ASSERT_EQ(targets.size(), 5u);
  for (double w : weights) EXPECT_NEAR(w, 1.0, 1e-12);
}

TEST(SoftAssociationTest, APointOnTheVoronoiEdgeIsHalfOwnedByEachUav) {
  // Two UAVs at x = 0 and x = 100, both 40 m from the line: point x = 50 is equidistant, its
  // ownership 1/2 for each. Far from the edge (x = 0) UAV 0 owns outright, UAV 1 not at all.
  std::vector<core::BoundaryPoint> b = {{50.0f, 0.0f, 1.0}, {0.0f, 0.0f, 1.0}};
  const std::vector<core::UavState> uavs = {Uav(0.0, 40.0), Uav(100.0, 40.0)};
  control::PotentialFieldParams params;
  params.boundary_points = 5;
  SoftAssociation soft;
  soft.Compute(b, uavs, params);
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  soft.TargetsAt(1, core::Vec2(100.0, 40.0), targets, weights);
  // UAV 1 owns half a point; it makes up the rest of m = 5 from the nearest overall, at
  // most each point whole: both points once more (4.5 asked, only 2 there).
  double on_edge = 0.0, far = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) (targets[t].x_m == 50.0f ? on_edge : far) += weights[t];
  EXPECT_NEAR(on_edge, 0.5 + 1.0, 1e-12);
  EXPECT_NEAR(far, 1.0, 1e-12);
  // UAV 0 owns 1.5 points (x = 0 whole, x = 50 half), and makes up 3.5 the same way.
  soft.TargetsAt(0, core::Vec2(0.0, 40.0), targets, weights);
  on_edge = far = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) (targets[t].x_m == 50.0f ? on_edge : far) += weights[t];
  EXPECT_NEAR(on_edge, 0.5 + 1.0, 1e-12);
  EXPECT_NEAR(far, 1.0 + 1.0, 1e-12);
}

TEST(SoftAssociationTest, AUavOwningFewerThanMPointsMakesUpTheRestFromTheNearestOverall) {
  // UAV 1 at (0, 10) owns x = 0 and 5 outright (UAV 0 at (210, 10) is ~200 m from them):
  // the paper pulls it with these two alone, a fifth less each than a UAV owning none gets
  // (which takes the m nearest overall). Smooth makes up m - 2 = 3 from the nearest overall,
  // 10, 11.2 and 200.2 m away (ranks far more than the 2 m band apart): weights 2, 2 and 1,
  // sum m. Owning m or more it takes only its own m nearest (the first test).
  std::vector<core::BoundaryPoint> b = {{0.0f, 0.0f, 1.0}, {5.0f, 0.0f, 1.0}};
  for (int i = 0; i <= 8; ++i) b.push_back({static_cast<float>(200.0 + 5.0 * i), 0.0f, 1.0});
  const std::vector<core::UavState> uavs = {Uav(210.0, 10.0), Uav(0.0, 10.0)};
  control::PotentialFieldParams params;
  SoftAssociation soft;
  soft.Compute(b, uavs, params);
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  soft.TargetsAt(1, core::Vec2(0.0, 10.0), targets, weights);
  EXPECT_NEAR(Sum(weights), 5.0, 1e-12);
  double at0 = 0.0, at5 = 0.0, at200 = 0.0, other = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    (targets[t].x_m == 0.0f ? at0 : targets[t].x_m == 5.0f ? at5 : targets[t].x_m == 200.0f ? at200 : other) += weights[t];
  }
  EXPECT_NEAR(at0, 2.0, 1e-12);
  EXPECT_NEAR(at5, 2.0, 1e-12);
  EXPECT_NEAR(at200, 1.0, 1e-12);
  EXPECT_EQ(other, 0.0);
}

TEST(SoftAssociationTest, AUavOwningNothingAttractsToTheMNearestOverall) {
  // UAV 1 sits behind UAV 0: every point is nearer to UAV 0 by more than half the band
  // (7.8 m at the line's ends, more in between), so UAV 1 owns nothing, and like the paper
  // it takes the m nearest of all points: weights summing to m = 5, on points no farther
  // than the 7th nearest (60 m away the ranks lie within the 2 m band, so the cut is soft).
  const std::vector<core::BoundaryPoint> b = Line();
  const std::vector<core::UavState> uavs = {Uav(200.0, 5.0), Uav(201.0, 60.0)};
  control::PotentialFieldParams params;
  SoftAssociation soft;
  soft.Compute(b, uavs, params);
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  soft.TargetsAt(1, core::Vec2(201.0, 60.0), targets, weights);
  EXPECT_NEAR(Sum(weights), 5.0, 1e-12);
  for (std::size_t t = 0; t < targets.size(); ++t) {
    EXPECT_GT(weights[t], 0.0);
    EXPECT_LE(weights[t], 1.0);
    EXPECT_LE(std::abs(targets[t].x_m - 201.0), 16.0);  // the 7 nearest: 200, 205, 195, 210, 190, 215, 185
  }
}

// The largest change of the targets' resultant between positions `step_m` apart along a
// 20 m sweep of UAV 0 across a Voronoi edge and through rank swaps.
double LargestJump(bool soft_mode, double step_m) {
  const std::vector<core::BoundaryPoint> b = Line();
  const std::vector<core::UavState> uavs = {Uav(150.0, 45.0), Uav(220.0, 45.0)};
  core::Gains g;
  g.c[4] = 0.5;  // paper-balanced's boundary attraction, 0.5 d towards each point
  g.e[4] = 1.0;
  control::PotentialFieldParams params;
  const control::PotentialField field(params, g);
  SoftAssociation soft;
  Association hard;
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  double largest = 0.0;
  core::Vec3 last = core::Vec3::Zero();
  for (double x = 175.0; x <= 195.0 + 1e-9; x += step_m) {
    std::vector<core::UavState> moved = uavs;
    moved[0].p_WB.x() = x;
    control::PotentialFieldInput in;
    in.p_WB = moved[0].p_WB;
    if (soft_mode) {
      soft.Compute(b, moved, params);
      soft.TargetsAt(0, in.p_WB.head<2>(), targets, weights);
      in.targets = targets;
      in.target_weights = weights;
    } else {
      hard.Compute(b, moved, params);
      in.targets = hard.targets(0);
    }
    const core::Vec3 f = field.Resultant(in);
    if (x > 175.0) largest = std::max(largest, (f - last).norm());
    last = f;
  }
  return largest;
}

TEST(SoftAssociationTest, TheTargetsResultantIsContinuousWhereThePapersJumps) {
  // Continuity, checked by refinement: halving the sweep's step halves the largest change
  // between neighbouring positions (a Lipschitz field: within 10 % of half), while the
  // paper's association keeps a jump of the same size (the field is discontinuous there:
  // each swap moves a 0.5 d pull from one point to another 5 m away, 2.5 m/s at least).
  const double soft_coarse = LargestJump(true, 0.02), soft_fine = LargestJump(true, 0.01);
  const double hard_coarse = LargestJump(false, 0.02), hard_fine = LargestJump(false, 0.01);
  EXPECT_NEAR(soft_fine / soft_coarse, 0.5, 0.05);
  EXPECT_GT(hard_fine, 2.5);
  EXPECT_NEAR(hard_fine / hard_coarse, 1.0, 0.05);
  EXPECT_LT(soft_coarse, 0.1 * hard_coarse);
}

TEST(SoftAssociationTest, SmoothFieldStepOfALinearPullIsTheBackwardEulerStep) {
  // One UAV owning a straight boundary outright, pulled by 0.5 d towards its five nearest
  // (ranks more than a band apart, also 0.25 m to either side: weights 1 and their slopes 0,
  // so F = -2.5 (p - centroid) and J = -2.5 I): the step is F / (1 + 2.5 dt) for dt = 1 s.
  const std::vector<core::BoundaryPoint> b = Line();
  const std::vector<core::UavState> uavs = {Uav(104.0, 5.0), Uav(390.0, 300.0)};
  core::Gains g;
  g.c[4] = 0.5;
  g.e[4] = 1.0;
  control::PotentialFieldParams params;
  params.field_mode = control::FieldMode::kSmooth;
  const control::PotentialField field(params, g);
  SoftAssociation soft;
  soft.Compute(b, uavs, params);
  std::vector<core::BoundaryPoint> targets;
  std::vector<double> weights;
  control::PotentialFieldInput in;
  in.p_WB = uavs[0].p_WB;
  const core::Vec3 step = SmoothFieldStep(field, soft, 0, in, 1.0, core::Aoi{}, targets, weights);
  // The five nearest: x = 105, 100, 110, 95, 115 (centroid 105), all at y = 0.
  const core::Vec2 f(2.5 * (105.0 - 104.0), 2.5 * (0.0 - 5.0));
  EXPECT_NEAR(step.x(), f.x() / 3.5, 1e-9);
  EXPECT_NEAR(step.y(), f.y() / 3.5, 1e-9);
}

}  // namespace
}  // namespace firetrack::sim
