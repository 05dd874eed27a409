#include "fire/boundary_tracker.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <utility>

namespace firetrack::fire {
namespace {

using CellSet = std::set<std::pair<int, int>>;

// Burns every cell for which `inside` holds and returns (map, tracker) results.
CellSet ExtractedBoundary(int n, const std::function<bool(int, int)>& inside,
                          std::vector<core::BoundaryPoint>* points_out = nullptr) {
  const double cell = 5.0;
  FireInfluenceMap map(core::Aoi{n * cell, n * cell}, cell);
  BoundaryTracker tracker(n, n);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      if (!inside(ix, iy)) continue;
      const core::Vec2 c = map.CellCentre(ix, iy);
      map.AddSegment(c, c, 1.0 + ix + 100.0 * iy, [&](Cell cl) { tracker.OnIgnite(cl); });
    }
  }
  std::vector<core::BoundaryPoint> points;
  tracker.Extract(map, points);
  CellSet cells;
  for (const core::BoundaryPoint& p : points) {
    cells.emplace(static_cast<int>(p.x_m / cell), static_cast<int>(p.y_m / cell));
  }
  EXPECT_EQ(cells.size(), points.size()) << "duplicates in the boundary";
  if (points_out) *points_out = points;
  return cells;
}

// Burnt cells with an unburnt (or off-grid) 4-neighbour: the outline of a shape.
CellSet Outline(int n, const std::function<bool(int, int)>& inside) {
  CellSet out;
  auto burnt = [&](int ix, int iy) { return ix >= 0 && iy >= 0 && ix < n && iy < n && inside(ix, iy); };
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix)
      if (burnt(ix, iy) && (!burnt(ix - 1, iy) || !burnt(ix + 1, iy) || !burnt(ix, iy - 1) ||
                            !burnt(ix, iy + 1)))
        out.emplace(ix, iy);
  return out;
}

TEST(BoundaryTrackerTest, BoundaryOfAFilledRectangleIsExactlyItsOutline) {
  auto rect = [](int ix, int iy) { return ix >= 10 && ix <= 30 && iy >= 5 && iy <= 17; };
  const CellSet b = ExtractedBoundary(40, rect);
  EXPECT_EQ(b, Outline(40, rect));
  EXPECT_EQ(b.size(), static_cast<std::size_t>(2 * 21 + 2 * 13 - 4));
}

TEST(BoundaryTrackerTest, BoundaryOfAFilledEllipseIsExactlyItsOutline) {
  auto ellipse = [](int ix, int iy) {
    const double dx = (ix - 31.3) / 22.0, dy = (iy - 27.8) / 11.5;
    return dx * dx + dy * dy <= 1.0;
  };
  EXPECT_EQ(ExtractedBoundary(64, ellipse), Outline(64, ellipse));
}

TEST(BoundaryTrackerTest, OrderIsRowsFirstThenColumnsAndValuesComeFromTheMap) {
  auto rect = [](int ix, int iy) { return ix >= 2 && ix <= 4 && iy >= 1 && iy <= 3; };
  std::vector<core::BoundaryPoint> points;
  ExtractedBoundary(8, rect, &points);
  // Row 1: (2,1) (4,1); row 2: (2,2) (4,2); row 3: (2,3) (4,3); columns add (3,1), (3,3).
  const std::vector<std::pair<int, int>> expected = {{2, 1}, {4, 1}, {2, 2}, {4, 2},
                                                     {2, 3}, {4, 3}, {3, 1}, {3, 3}};
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_FLOAT_EQ(points[i].x_m, expected[i].first * 5.0f + 2.5f) << i;
    EXPECT_FLOAT_EQ(points[i].y_m, expected[i].second * 5.0f + 2.5f) << i;
    EXPECT_DOUBLE_EQ(points[i].fim_value, 1.0 + expected[i].first + 100.0 * expected[i].second);
  }
}

}  // namespace
}  // namespace firetrack::fire
