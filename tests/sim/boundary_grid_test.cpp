#include "sim/boundary_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace firetrack::sim {
namespace {

// The all-pairs reference: every point's squared distance written out (dx^2 + dy^2, as the
// association passes compute it), ordered by distance with equal distances in boundary order
// (a stable sort), the first m.
std::vector<PointCandidate> AllPairsNearest(const std::vector<double>& x, const std::vector<double>& y,
                                            double ux, double uy, int m) {
  std::vector<PointCandidate> all;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - ux, dy = y[i] - uy;
    all.push_back({dx * dx + dy * dy, static_cast<int>(i)});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const PointCandidate& a, const PointCandidate& b) { return a.d2 < b.d2; });
  all.resize(std::min(all.size(), static_cast<std::size_t>(m)));
  return all;
}

// Asserts that the grid over (x, y), and the scan, answer the query exactly as the reference
// does: the same points, in the same order, with the same distance bits.
void ExpectSameAsAllPairs(const BoundaryGrid& grid, const std::vector<double>& x, const std::vector<double>& y,
                          double ux, double uy, int m, const std::string& what) {
  const std::vector<PointCandidate> want = AllPairsNearest(x, y, ux, uy, m);
  for (const bool by_grid : {true, false}) {
    std::vector<PointCandidate> best(static_cast<std::size_t>(m), PointCandidate{-1.0, -1});
    const int count = by_grid ? grid.Nearest(ux, uy, m, best.data()) : NearestByScan(x, y, ux, uy, m, best.data());
    const std::string how = what + (by_grid ? ", grid" : ", scan");
    ASSERT_EQ(count, static_cast<int>(want.size())) << how << " at (" << ux << ", " << uy << ") m " << m;
    for (int t = 0; t < count; ++t) {
      ASSERT_EQ(best[t].index, want[t].index) << how << " at (" << ux << ", " << uy << ") m " << m << " rank " << t;
      ASSERT_EQ(best[t].d2, want[t].d2) << how << " rank " << t;
    }
  }
}

// Queries at random positions in and around the points' box and at every point itself.
void CheckQueries(const std::vector<double>& x, const std::vector<double>& y, core::Rng& rng, const std::string& what) {
  BoundaryGrid grid;
  grid.Build(x, y);
  ASSERT_EQ(grid.size(), x.size());
  double lo = 0.0, hi = 1.0;
  if (!x.empty()) {
    lo = std::min(*std::min_element(x.begin(), x.end()), *std::min_element(y.begin(), y.end()));
    hi = std::max(*std::max_element(x.begin(), x.end()), *std::max_element(y.begin(), y.end()));
  }
  const double margin = 0.5 * (hi - lo) + 10.0;
  for (int q = 0; q < 40; ++q) {
    const int m = 1 + q % 8;
    ExpectSameAsAllPairs(grid, x, y, rng.Uniform(lo - margin, hi + margin), rng.Uniform(lo - margin, hi + margin), m,
                         what);
  }
  for (std::size_t i = 0; i < x.size(); i += 1 + x.size() / 20) ExpectSameAsAllPairs(grid, x, y, x[i], y[i], 5, what);
}

// Cell centres of a 5 m fire grid, as the boundary has them (floats, widened).
double CellCentre(int cell) { return static_cast<double>(static_cast<float>(cell * 5.0 + 2.5)); }

TEST(BoundaryGridTest, EquidistantPointsComeInBoundaryOrder) {
  // Four corners of a 10 m square around (5, 5): each at squared distance 50 exactly.
  const std::vector<double> x = {10, 0, 10, 0, 5}, y = {10, 10, 0, 0, 40};
  BoundaryGrid grid;
  grid.Build(x, y);
  PointCandidate best[4];
  ASSERT_EQ(grid.Nearest(5, 5, 4, best), 4);
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(best[t].index, t);
    EXPECT_EQ(best[t].d2, 50.0);
  }
  // The fifth point is 35 m away: 1225 m^2.
  PointCandidate all[5];
  ASSERT_EQ(grid.Nearest(5, 5, 5, all), 5);
  EXPECT_EQ(all[4].index, 4);
  EXPECT_EQ(all[4].d2, 1225.0);
}

TEST(BoundaryGridTest, ATieAcrossCellsGoesToTheLowerIndexWhereverItsCellIs) {
  // (100, 100) and (0, 0) are both 5000 m^2 from (50, 50); the lower index sits in the cell
  // searched last (the top right one), and still comes first. Likewise on a ring of 8 points
  // in descending cell order around (500, 500), all 200^2 or 2 x 141.42...^2 away.
  const std::vector<double> x = {100, 0}, y = {100, 0};
  BoundaryGrid grid;
  grid.Build(x, y);
  PointCandidate best[2];
  ASSERT_EQ(grid.Nearest(50, 50, 1, best), 1);
  EXPECT_EQ(best[0].index, 0);
  EXPECT_EQ(best[0].d2, 5000.0);
  ASSERT_EQ(grid.Nearest(50, 50, 2, best), 2);
  EXPECT_EQ(best[1].index, 1);
  const std::vector<double> rx = {700, 500, 300, 700, 300, 700, 500, 300};
  const std::vector<double> ry = {700, 700, 700, 500, 500, 300, 300, 300};
  grid.Build(rx, ry);
  PointCandidate ring[8];
  ASSERT_EQ(grid.Nearest(500, 500, 8, ring), 8);
  const int order[8] = {1, 3, 4, 6, 0, 2, 5, 7};  // the four at 200 m, then the corners
  for (int t = 0; t < 8; ++t) EXPECT_EQ(ring[t].index, order[t]) << "rank " << t;
  for (int m = 1; m <= 8; ++m) ExpectSameAsAllPairs(grid, rx, ry, 500, 500, m, "ring");
}

TEST(BoundaryGridTest, AskingForMorePointsThanThereAreGivesThemAllAndAnEmptyGridNone) {
  const std::vector<double> x = {3, 1, 2}, y = {0, 0, 0};
  BoundaryGrid grid;
  grid.Build(x, y);
  PointCandidate best[6];
  ASSERT_EQ(grid.Nearest(0, 0, 6, best), 3);
  EXPECT_EQ(best[0].index, 1);
  EXPECT_EQ(best[1].index, 2);
  EXPECT_EQ(best[2].index, 0);
  grid.Build({}, {});
  EXPECT_EQ(grid.Nearest(0, 0, 6, best), 0);
  EXPECT_EQ(grid.occupied_cells(), 0u);
}

TEST(BoundaryGridTest, RandomPointsGiveTheAllPairsAnswer) {
  core::Rng rng(13);
  for (int trial = 0; trial < 60; ++trial) {
    const int np = 1 + trial * 9;
    std::vector<double> x(np), y(np);
    for (int i = 0; i < np; ++i) {
      x[i] = rng.Uniform(0.0, 2000.0);
      y[i] = rng.Uniform(0.0, 2000.0);
    }
    CheckQueries(x, y, rng, "uniform, " + std::to_string(np) + " points");
  }
}

TEST(BoundaryGridTest, FireLikeBoundariesWithTiesGiveTheAllPairsAnswer) {
  // Rings of 5 m cell centres (a burnt disc's boundary), queries at cell centres and corners:
  // many points share a distance, so the order among ties decides.
  core::Rng rng(7);
  for (int radius_cells = 1; radius_cells <= 60; radius_cells += 7) {
    std::vector<double> x, y;
    for (int cy = -radius_cells; cy <= radius_cells; ++cy) {
      const int half = static_cast<int>(std::floor(std::sqrt(radius_cells * radius_cells - cy * cy)));
      x.push_back(CellCentre(200 - half));  // first and last burnt cell of the row
      y.push_back(CellCentre(200 + cy));
      x.push_back(CellCentre(200 + half));
      y.push_back(CellCentre(200 + cy));
    }
    BoundaryGrid grid;
    grid.Build(x, y);
    for (int q = 0; q < 60; ++q) {
      const double ux = CellCentre(200 + static_cast<int>(rng.Uniform(-80, 80)));
      const double uy = CellCentre(200 + static_cast<int>(rng.Uniform(-80, 80))) + (q % 2 == 0 ? 0.0 : 2.5);
      ExpectSameAsAllPairs(grid, x, y, ux, uy, 1 + q % 7, "ring " + std::to_string(radius_cells));
    }
    ExpectSameAsAllPairs(grid, x, y, CellCentre(200), CellCentre(200), 9, "ring centre");
  }
}

TEST(BoundaryGridTest, PointsAndQueriesOnCellEdgesGiveTheAllPairsAnswer) {
  // A 100 x 100 m box: the grid's cells are extent / cells-per-axis wide, and points on the
  // lattice of every spacing 100 / k for k = 1..12 lie on cell edges for the k that matches.
  core::Rng rng(5);
  for (int k = 1; k <= 12; ++k) {
    std::vector<double> x, y;
    for (int i = 0; i <= k; ++i) {
      for (int j = 0; j <= k; ++j) {
        x.push_back(100.0 * i / k);
        y.push_back(100.0 * j / k);
      }
    }
    BoundaryGrid grid;
    grid.Build(x, y);
    for (int i = 0; i <= 2 * k; ++i) {
      for (int j = 0; j <= 2 * k; j += 3) {
        ExpectSameAsAllPairs(grid, x, y, 50.0 * i / k, 50.0 * j / k, 1 + (i + j) % 6, "edges k " + std::to_string(k));
      }
    }
    CheckQueries(x, y, rng, "edges k " + std::to_string(k));
  }
}

TEST(BoundaryGridTest, ClustersFarApartLeaveEmptyCellsAndGiveTheAllPairsAnswer) {
  // Two tight clusters at opposite corners: nearly every cell between them is empty, and a
  // query in the middle finds its m nearest across them.
  core::Rng rng(3);
  std::vector<double> x, y;
  for (int i = 0; i < 150; ++i) {
    const double cx = i % 2 == 0 ? 10.0 : 1990.0;
    x.push_back(cx + rng.Uniform(-5.0, 5.0));
    y.push_back(cx + rng.Uniform(-5.0, 5.0));
  }
  CheckQueries(x, y, rng, "clusters");
  BoundaryGrid grid;
  grid.Build(x, y);
  ExpectSameAsAllPairs(grid, x, y, 1000.0, 1000.0, 8, "midway");
  ExpectSameAsAllPairs(grid, x, y, 1000.0, 1000.0, 120, "midway, most points");
}

TEST(BoundaryGridTest, OnePointAndCoincidentOrCollinearPointsGiveTheAllPairsAnswer) {
  core::Rng rng(11);
  CheckQueries({1234.5}, {678.25}, rng, "one point");
  // All points at one position: one cell of zero extent, every distance tied.
  CheckQueries(std::vector<double>(37, 500.0), std::vector<double>(37, 700.0), rng, "coincident");
  // All in one small cell-sized patch, with duplicates.
  std::vector<double> x, y;
  for (int i = 0; i < 50; ++i) {
    x.push_back(CellCentre(100 + i % 3));
    y.push_back(CellCentre(100 + (i / 3) % 2));
  }
  CheckQueries(x, y, rng, "one patch");
  // On one line (zero extent across it).
  std::vector<double> lx, ly(80, 250.0);
  for (int i = 0; i < 80; ++i) lx.push_back(CellCentre(i * (i % 5)));
  CheckQueries(lx, ly, rng, "collinear");
  CheckQueries(ly, lx, rng, "collinear, transposed");
}

}  // namespace
}  // namespace firetrack::sim
