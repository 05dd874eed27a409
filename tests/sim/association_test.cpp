#include "sim/association.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace firetrack::sim {
namespace {

core::UavState Uav(double x, double y, double z) {
  core::UavState u;
  u.p_WB = core::Vec3(x, y, z);
  return u;
}

// The association written plainly from docs/design.md section 6, all pairs, for comparison bit for
// bit: squared horizontal distances dx^2 + dy^2 of the widened float coordinates; each point
// to its nearest live UAV (lowest index on ties); a UAV's targets the m nearest of its points
// (equal distances in boundary order), or of all points when it has none; in centroid mode the
// mean of those (sums in boundary order, resp. nearest first); nI the sum, in boundary order,
// of the values within the UAV's altitude; neighbours the other live UAVs within range.
struct Reference {
  std::vector<std::vector<core::BoundaryPoint>> targets;
  std::vector<double> covered;
  std::vector<int> associated;
  std::vector<std::vector<int>> neighbours;
};

double Distance2(const core::BoundaryPoint& p, const core::UavState& u) {
  const double dx = static_cast<double>(p.x_m) - u.p_WB.x(), dy = static_cast<double>(p.y_m) - u.p_WB.y();
  return dx * dx + dy * dy;
}

Reference AllPairsAssociation(const std::vector<core::BoundaryPoint>& b, const std::vector<core::UavState>& uavs,
                              const control::PotentialFieldParams& params) {
  const int n = static_cast<int>(uavs.size()), m = params.boundary_points;
  const bool centroid = params.boundary_target == control::BoundaryTarget::kCentroid;
  Reference r{std::vector<std::vector<core::BoundaryPoint>>(n), std::vector<double>(n, 0.0), std::vector<int>(n, 0),
              std::vector<std::vector<int>>(n)};
  std::vector<std::vector<int>> points_of(n);
  for (std::size_t i = 0; i < b.size(); ++i) {
    int nearest = -1;
    for (int k = 0; k < n; ++k) {
      if (!uavs[k].crashed && (nearest < 0 || Distance2(b[i], uavs[k]) < Distance2(b[i], uavs[nearest]))) nearest = k;
    }
    if (nearest >= 0) points_of[nearest].push_back(static_cast<int>(i));
  }
  for (int k = 0; k < n; ++k) {
    if (uavs[k].crashed) continue;
    const core::UavState& u = uavs[k];
    r.associated[k] = static_cast<int>(points_of[k].size());
    for (const core::BoundaryPoint& p : b) {
      if (Distance2(p, u) <= u.p_WB.z() * u.p_WB.z()) r.covered[k] += p.fim_value;
    }
    for (int c = 0; c < n; ++c) {
      const double dx = uavs[c].p_WB.x() - u.p_WB.x(), dy = uavs[c].p_WB.y() - u.p_WB.y();
      if (c != k && !uavs[c].crashed && dx * dx + dy * dy <= params.neighbour_range_m * params.neighbour_range_m) {
        r.neighbours[k].push_back(c);
      }
    }
    std::vector<int> pool = points_of[k];
    if (pool.empty()) {
      for (std::size_t i = 0; i < b.size(); ++i) pool.push_back(static_cast<int>(i));
    }
    if (pool.empty()) continue;
    std::vector<int> nearest = pool;
    std::stable_sort(nearest.begin(), nearest.end(),
                     [&](int a, int c) { return Distance2(b[a], u) < Distance2(b[c], u); });
    nearest.resize(std::min<std::size_t>(nearest.size(), m));
    if (!centroid) {
      for (int i : nearest) r.targets[k].push_back(b[i]);
      continue;
    }
    const std::vector<int>& members = points_of[k].empty() ? nearest : points_of[k];
    double cx = 0.0, cy = 0.0, cv = 0.0;
    for (int i : members) {
      cx += b[i].x_m;
      cy += b[i].y_m;
      cv += b[i].fim_value;
    }
    const double w = static_cast<double>(members.size());
    r.targets[k].push_back({static_cast<float>(cx / w), static_cast<float>(cy / w), cv / w});
  }
  return r;
}

void ExpectSameAsAllPairs(const std::vector<core::BoundaryPoint>& b, const std::vector<core::UavState>& uavs,
                          const control::PotentialFieldParams& params, const std::string& what) {
  Association a;
  a.Compute(b, uavs, params);
  const Reference r = AllPairsAssociation(b, uavs, params);
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    const int uav = static_cast<int>(k);
    ASSERT_EQ(a.associated_count(uav), r.associated[k]) << what << ", UAV " << k;
    ASSERT_EQ(a.covered_intensity(uav), r.covered[k]) << what << ", UAV " << k;
    const std::vector<int> neighbours(a.neighbours(uav).begin(), a.neighbours(uav).end());
    ASSERT_EQ(neighbours, r.neighbours[k]) << what << ", UAV " << k;
    ASSERT_EQ(a.targets(uav).size(), r.targets[k].size()) << what << ", UAV " << k;
    for (std::size_t t = 0; t < r.targets[k].size(); ++t) {
      ASSERT_EQ(a.targets(uav)[t].x_m, r.targets[k][t].x_m) << what << ", UAV " << k << ", target " << t;
      ASSERT_EQ(a.targets(uav)[t].y_m, r.targets[k][t].y_m) << what << ", UAV " << k << ", target " << t;
      ASSERT_EQ(a.targets(uav)[t].fim_value, r.targets[k][t].fim_value) << what << ", UAV " << k << ", target " << t;
    }
  }
}

// A burnt blob's boundary on the 5 m fire grid: per row its first and last cell, then per
// column (duplicates kept: they tie exactly), values from the generator.
std::vector<core::BoundaryPoint> BlobBoundary(core::Rng& rng, int centre_cell, int radius_cells) {
  std::vector<core::BoundaryPoint> b;
  const auto centre = [](int cell) { return static_cast<float>(cell * 5.0 + 2.5); };
  for (int d = -radius_cells; d <= radius_cells; ++d) {
    const int half = static_cast<int>(std::sqrt(static_cast<double>(radius_cells * radius_cells - d * d)) *
                                      rng.Uniform(0.6, 1.0));
    for (const int side : {-half, half}) {
      b.push_back({centre(centre_cell + side), centre(centre_cell + d), rng.Uniform(1.0, 5000.0)});
      b.push_back({centre(centre_cell + d), centre(centre_cell + side), rng.Uniform(1.0, 5000.0)});
    }
  }
  return b;
}

TEST(AssociationTest, MatchesTheAllPairsAssociationBitForBitForEveryFleetSize) {
  // Fleets across the 64-UAV mask blocks, some crashed, at fire-grid cell centres (ties) and
  // at random positions, over fire-like boundaries; both boundary targets.
  core::Rng rng(2026);
  for (const int n : {1, 2, 15, 40, 63, 64, 65, 120, 130}) {
    for (int trial = 0; trial < 6; ++trial) {
      const std::vector<core::BoundaryPoint> b = BlobBoundary(rng, 200, 5 + 17 * trial);
      std::vector<core::UavState> uavs;
      for (int k = 0; k < n; ++k) {
        const bool on_grid = (k + trial) % 3 == 0;
        const double x = on_grid ? 5.0 * static_cast<int>(rng.Uniform(100, 300)) + 2.5 : rng.Uniform(300.0, 1700.0);
        const double y = on_grid ? 5.0 * static_cast<int>(rng.Uniform(100, 300)) + 2.5 : rng.Uniform(300.0, 1700.0);
        uavs.push_back(Uav(x, y, rng.Uniform(100.0, 150.0)));
        uavs.back().crashed = (k * 7 + trial) % 11 == 0;
      }
      control::PotentialFieldParams params;
      params.boundary_points = 1 + (trial + n) % 7;
      const std::string what = std::to_string(n) + " UAVs, trial " + std::to_string(trial);
      ExpectSameAsAllPairs(b, uavs, params, what);
      params.boundary_target = control::BoundaryTarget::kCentroid;
      ExpectSameAsAllPairs(b, uavs, params, what + ", centroid");
    }
  }
}

TEST(AssociationTest, MatchesTheAllPairsAssociationWithOnePointAndWithAStackedFleet) {
  core::Rng rng(9);
  const std::vector<core::BoundaryPoint> one = {{1002.5f, 997.5f, 7.0}};
  std::vector<core::UavState> spread, stacked;
  for (int k = 0; k < 70; ++k) {
    spread.push_back(Uav(rng.Uniform(0.0, 2000.0), rng.Uniform(0.0, 2000.0), 120.0));
    stacked.push_back(Uav(1000.0, 1000.0, 100.0 + k % 3));  // every distance tied
  }
  control::PotentialFieldParams params;
  ExpectSameAsAllPairs(one, spread, params, "one point");
  ExpectSameAsAllPairs(one, stacked, params, "one point, stacked");
  ExpectSameAsAllPairs(BlobBoundary(rng, 200, 30), stacked, params, "stacked");
  params.boundary_target = control::BoundaryTarget::kCentroid;
  ExpectSameAsAllPairs(one, stacked, params, "one point, stacked, centroid");
}

TEST(AssociationTest, NeighbourMagnitudesAreEachPairsAndEachNeighboursOwn) {
  // Every gain pair active; fleets with crashed UAVs, some stacked on one position: the
  // shared magnitudes equal, bit for bit, those computed for each entry from its own UAV.
  core::Rng rng(31);
  core::Gains g;
  for (int i = 0; i < core::kGainPairs; ++i) {
    g.c[i] = rng.Uniform(-5e5, 5e5);
    g.e[i] = rng.Uniform(-2.0, 2.0);
  }
  const control::PotentialField field({}, g);
  const std::vector<core::BoundaryPoint> b = BlobBoundary(rng, 200, 40);
  for (const int n : {1, 2, 15, 70, 120}) {
    std::vector<core::UavState> uavs;
    for (int k = 0; k < n; ++k) {
      uavs.push_back(k % 10 == 3 ? Uav(1000, 1000, 120) : Uav(rng.Uniform(700, 1300), rng.Uniform(700, 1300), 130));
      uavs.back().crashed = k % 9 == 4;
    }
    Association a;
    a.Compute(b, uavs, control::PotentialFieldParams{});
    a.ComputeNeighbourMagnitudes(field, uavs);
    for (int k = 0; k < n; ++k) {
      const std::span<const int> nbr = a.neighbours(k);
      ASSERT_EQ(a.neighbour_nd_magnitude(k).size(), nbr.size());
      ASSERT_EQ(a.neighbour_nI_magnitude(k).size(), nbr.size());
      for (std::size_t t = 0; t < nbr.size(); ++t) {
        ASSERT_EQ(a.neighbour_nd_magnitude(k)[t], field.NeighbourDistanceMagnitude(uavs[k].p_WB, uavs[nbr[t]].p_WB))
            << n << " UAVs, UAV " << k << ", neighbour " << nbr[t];
        ASSERT_EQ(a.neighbour_nI_magnitude(k)[t], field.NeighbourIntensityMagnitude(a.covered_intensity(nbr[t])))
            << n << " UAVs, UAV " << k << ", neighbour " << nbr[t];
      }
    }
  }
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
