#include "fire/fire_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <string>

#include "fire/spread_model.hpp"

namespace firetrack::fire {
namespace {

FireParams LoneSource(double x, double y, double direction_deg) {
  FireParams p;
  p.wind_direction_rad = direction_deg * std::numbers::pi / 180.0;
  p.sources = {{x, y, 5.0}};
  return p;
}

TEST(FireHistoryTest, ALoneSourceDriftsCTimesTInTheWindDirection) {
  const FireParams params = LoneSource(503.0, 611.0, 30.0);
  const int steps = 1800;
  FireHistory history(params, core::Aoi{}, steps, 1.0);
  const double c_mps = CentreDriftRate_m_per_min(25.0, 5.0) / 60.0;
  const core::Vec2 dir(std::cos(std::numbers::pi / 6), std::sin(std::numbers::pi / 6));
  EXPECT_NEAR((history.drift_per_step_m() - c_mps * dir).norm(), 0.0, 1e-12);

  // Every burnt cell lies on the path from ignition to ignition + c t dir, and the far end is
  // burnt: measured along the direction, the farthest cell centre is within a cell of c t.
  const FireInfluenceMap& map = history.final_map();
  const core::Vec2 p0(503.0, 611.0);
  double farthest = -1.0;
  for (int iy = 0; iy < map.ny(); ++iy) {
    for (int ix = 0; ix < map.nx(); ++ix) {
      if (map.value(ix, iy) <= 0.0) continue;
      const core::Vec2 r = map.CellCentre(ix, iy) - p0;
      const double along = r.dot(dir);
      const double across = std::abs(r.x() * dir.y() - r.y() * dir.x());
      EXPECT_LE(across, 5.0 * std::sqrt(0.5) + 1e-9);
      farthest = std::max(farthest, along);
    }
  }
  EXPECT_NEAR(farthest, c_mps * steps, 5.0);
}

TEST(FireHistoryTest, BoundaryValuesOnlyGrowAndTheLastMatchesTheFinalMap) {
  FireParams params;  // 33 drawn sources, default wind
  params.seed = 7;
  FireHistory history(params, core::Aoi{}, 400, 1.0);
  std::map<std::pair<float, float>, double> last_seen;
  for (int k = 0; k < history.steps(); ++k) {
    for (const core::BoundaryPoint& p : history.Boundary(k)) {
      auto [it, fresh] = last_seen.try_emplace({p.x_m, p.y_m}, p.fim_value);
      if (!fresh) {
        EXPECT_GE(p.fim_value, it->second) << "step " << k;
        it->second = p.fim_value;
      }
      EXPECT_GT(p.fim_value, 0.0);
    }
  }
  const FireInfluenceMap& map = history.final_map();
  for (const core::BoundaryPoint& p : history.Boundary(history.steps() - 1)) {
    EXPECT_DOUBLE_EQ(p.fim_value, map.value(static_cast<int>(p.x_m / 5.0f), static_cast<int>(p.y_m / 5.0f)));
  }
}

TEST(FireHistoryTest, AFastSourceLeavesNoGaps) {
  FireParams params = LoneSource(200.0, 300.0, 37.0);
  params.wind_speed_mps = 30.0;
  params.spread_rate_m_per_min = 200.0;
  // dt = 60 s: about 100 m (20 cells) per step.
  FireHistory history(params, core::Aoi{}, 12, 60.0);
  ASSERT_GT(history.drift_per_step_m().norm(), 90.0);
  const FireInfluenceMap& map = history.final_map();
  // Walk the burnt cells from the ignition cell: each has a burnt 4-neighbour further along,
  // up to the cell of the final position.
  const core::Vec2 end = core::Vec2(200.0, 300.0) + 12.0 * history.drift_per_step_m();
  int ix = 40, iy = 60;
  const int end_ix = static_cast<int>(end.x() / 5.0), end_iy = static_cast<int>(end.y() / 5.0);
  int walked = 0;
  while (ix != end_ix || iy != end_iy) {
    ASSERT_GT(map.value(ix, iy), 0.0) << "gap at " << ix << "," << iy;
    if (ix < end_ix && map.value(ix + 1, iy) > 0.0) {
      ++ix;
    } else if (iy < end_iy && map.value(ix, iy + 1) > 0.0) {
      ++iy;
    } else {
      FAIL() << "no burnt neighbour onward from " << ix << "," << iy;
    }
    ++walked;
  }
  EXPECT_EQ(walked, (end_ix - 40) + (end_iy - 60));
}

TEST(FireHistoryTest, SameSeedGivesTheSameFireAndAnotherSeedAnother) {
  FireParams a;
  a.seed = 11;
  FireParams b = a;
  FireParams c = a;
  c.seed = 12;
  const std::vector<HeatSource> sa = MakeHeatSources(a), sb = MakeHeatSources(b), sc = MakeHeatSources(c);
  ASSERT_EQ(sa.size(), 33u);
  bool differs = false;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].p_W, sb[i].p_W);
    EXPECT_EQ(sa[i].intensity_kw_per_m, sb[i].intensity_kw_per_m);
    EXPECT_GE(sa[i].intensity_kw_per_m, 2.0);
    EXPECT_LE(sa[i].intensity_kw_per_m, 10.0);
    differs = differs || sa[i].p_W != sc[i].p_W;
  }
  EXPECT_TRUE(differs);
}

TEST(FireHistoryTest, AFireLeavingTheAoiIsClippedToIt) {
  FireParams params = LoneSource(1990.0, 1000.0, 0.0);
  FireHistory history(params, core::Aoi{}, 600, 1.0);  // drifts about 120 m east
  for (int k = 0; k < history.steps(); ++k) {
    for (const core::BoundaryPoint& p : history.Boundary(k)) {
      EXPECT_LT(p.x_m, 2000.0f);
    }
  }
  EXPECT_GT(history.final_map().value(399, 200), 0.0);
}

// The replay's raster of first-burn steps against a second construction: the map of a
// history cut short after k + 1 steps holds exactly the cells whose first-burn step is <= k.
TEST(FireHistoryTest, FirstBurnStepsMatchTheMapsOfShorterHistories) {
  FireParams params;
  params.seed = 5;
  const FireHistory full(params, core::Aoi{}, 400, 1.0);
  const std::vector<std::int32_t>& first = full.first_burn_step();
  ASSERT_EQ(first.size(), full.final_map().values().size());
  std::size_t burnt_late = 0;
  for (int k : {0, 57, 199, 399}) {
    const FireHistory cut(params, core::Aoi{}, k + 1, 1.0);
    const std::vector<double>& values = cut.final_map().values();
    for (std::size_t c = 0; c < values.size(); ++c) {
      const bool burnt = first[c] != FireHistory::kNeverBurnt && first[c] <= k;
      ASSERT_EQ(burnt, values[c] > 0.0) << "cell " << c << " after step " << k;
      if (first[c] > k) ++burnt_late;
    }
  }
  EXPECT_GT(burnt_late, 0u);  // the fire grew between the cuts, so the raster is not trivial
}

// The digest's bytes, written out here by hand: FNV-1a 64 (basis 0xcbf29ce484222325, prime
// 0x100000001b3, the published constants) over nx, ny, steps, every first-burn step (int32)
// and every final value (the double's bits), each little-endian.
class ReferenceFnv {
 public:
  void Bytes(std::uint64_t v, int n) {
    for (int b = 0; b < n; ++b) {
      h_ ^= (v >> (8 * b)) & 0xff;
      h_ *= 0x100000001b3ULL;
    }
  }
  std::string Hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

TEST(FireHistoryTest, TheDigestIsFnv1aOfTheGridTheFirstBurnStepsAndTheFinalValues) {
  FireParams params;
  params.seed = 11;
  const FireHistory history(params, core::Aoi{}, 50, 1.0);
  const FireInfluenceMap& map = history.final_map();
  ReferenceFnv want;
  for (const int n : {map.nx(), map.ny(), 50}) want.Bytes(static_cast<std::uint32_t>(n), 4);
  std::size_t burnt = 0;
  for (const std::int32_t k : history.first_burn_step()) {
    want.Bytes(static_cast<std::uint32_t>(k), 4);
    burnt += k != FireHistory::kNeverBurnt;
  }
  for (const double v : map.values()) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    want.Bytes(bits, 8);
  }
  ASSERT_GT(burnt, 0u);
  ASSERT_LT(burnt, history.first_burn_step().size());  // both kinds of cell are in the bytes
  EXPECT_EQ(FireDigest(history), "fnv1a64:" + want.Hex());

  // The same fire gives the same digest; another seed, or the same fire one step longer, another.
  EXPECT_EQ(FireDigest(FireHistory(params, core::Aoi{}, 50, 1.0)), FireDigest(history));
  EXPECT_NE(FireDigest(FireHistory(params, core::Aoi{}, 51, 1.0)), FireDigest(history));
  FireParams other = params;
  other.seed = 12;
  EXPECT_NE(FireDigest(FireHistory(other, core::Aoi{}, 50, 1.0)), FireDigest(history));
}

}  // namespace
}  // namespace firetrack::fire
