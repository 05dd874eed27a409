#include "fire/fire_influence_map.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace firetrack::fire {
namespace {

using core::Vec2;

std::vector<std::pair<int, int>> Pairs(const std::vector<Cell>& cells) {
  std::vector<std::pair<int, int>> out;
  for (const Cell& c : cells) out.emplace_back(c.ix, c.iy);
  return out;
}

TEST(FireInfluenceMapTest, GridCoversTheAoiWithSquareCells) {
  FireInfluenceMap map(core::Aoi{2000.0, 1000.0}, 5.0);
  EXPECT_EQ(map.nx(), 400);
  EXPECT_EQ(map.ny(), 200);
  EXPECT_EQ(map.CellCentre(0, 0), Vec2(2.5, 2.5));
  EXPECT_EQ(map.CellCentre(399, 199), Vec2(1997.5, 997.5));
}

TEST(FireInfluenceMapTest, HorizontalSegmentVisitsEveryCellItCrosses) {
  FireInfluenceMap map(core::Aoi{100.0, 100.0}, 5.0);
  using P = std::pair<int, int>;
  EXPECT_EQ(Pairs(map.SegmentCells(Vec2(1, 1), Vec2(14, 1))),
            (std::vector<P>{{0, 0}, {1, 0}, {2, 0}}));
  // Ending exactly on a grid line does not enter the next cell: it meets only its edge.
  EXPECT_EQ(Pairs(map.SegmentCells(Vec2(1, 1), Vec2(10, 1))), (std::vector<P>{{0, 0}, {1, 0}}));
  // Backwards.
  EXPECT_EQ(Pairs(map.SegmentCells(Vec2(14, 1), Vec2(1, 1))),
            (std::vector<P>{{2, 0}, {1, 0}, {0, 0}}));
}

TEST(FireInfluenceMapTest, ExactCornerCrossingStepsInXFirst) {
  FireInfluenceMap map(core::Aoi{100.0, 100.0}, 5.0);
  using P = std::pair<int, int>;
  EXPECT_EQ(Pairs(map.SegmentCells(Vec2(2.5, 2.5), Vec2(7.5, 7.5))),
            (std::vector<P>{{0, 0}, {1, 0}, {1, 1}}));
}

TEST(FireInfluenceMapTest, DiagonalSegmentIsFourConnectedAndReachesItsEnd) {
  FireInfluenceMap map(core::Aoi{2000.0, 2000.0}, 5.0);
  const Vec2 a(101.3, 207.9), b(1733.1, 911.4);
  const std::vector<Cell> cells = map.SegmentCells(a, b);
  ASSERT_FALSE(cells.empty());
  EXPECT_EQ(cells.front().ix, 20);
  EXPECT_EQ(cells.front().iy, 41);
  EXPECT_EQ(cells.back().ix, static_cast<int>(1733.1 / 5.0));
  EXPECT_EQ(cells.back().iy, static_cast<int>(911.4 / 5.0));
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const int step = std::abs(cells[i].ix - cells[i - 1].ix) + std::abs(cells[i].iy - cells[i - 1].iy);
    EXPECT_EQ(step, 1) << "gap at cell " << i;
  }
  // A 4-connected path from (20, 41) to (346, 182) has exactly |dx| + |dy| + 1 cells.
  EXPECT_EQ(cells.size(), static_cast<std::size_t>((346 - 20) + (182 - 41) + 1));
}

TEST(FireInfluenceMapTest, OnlyThePartInsideTheAoiDraws) {
  FireInfluenceMap map(core::Aoi{100.0, 100.0}, 5.0);
  EXPECT_TRUE(map.SegmentCells(Vec2(-10, 50), Vec2(-1, 50)).empty());
  EXPECT_TRUE(map.SegmentCells(Vec2(150, 50), Vec2(120, 60)).empty());
  const std::vector<Cell> cells = map.SegmentCells(Vec2(-10, 52), Vec2(12, 52));
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells.front().ix, 0);
  EXPECT_EQ(cells.back().ix, 2);
}

TEST(FireInfluenceMapTest, EachCrossedCellGainsTheIntensityOnceAndIgnitionIsReportedOnce) {
  FireInfluenceMap map(core::Aoi{100.0, 100.0}, 5.0);
  int ignitions = 0;
  auto count = [&](Cell) { ++ignitions; };
  map.AddSegment(Vec2(1, 1), Vec2(14, 1), 6.0, count);
  map.AddSegment(Vec2(14, 1), Vec2(14, 9), 2.0, count);
  EXPECT_EQ(ignitions, 4);  // (0,0) (1,0) (2,0), then (2,1)
  EXPECT_DOUBLE_EQ(map.value(0, 0), 6.0);
  EXPECT_DOUBLE_EQ(map.value(2, 0), 8.0);
  EXPECT_DOUBLE_EQ(map.value(2, 1), 2.0);
  EXPECT_DOUBLE_EQ(map.value(3, 0), 0.0);
}

}  // namespace
}  // namespace firetrack::fire
