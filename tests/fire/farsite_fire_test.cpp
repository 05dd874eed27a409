// The FARSITE-grade fire end to end (fire/farsite_fire.hpp): on flat uniform ground it burns the
// point-source ellipse of Rothermel's rates (head R t, back R t / HB, half-width a t, from the
// behave-tested surface fire, not from the perimeter); the fire turns with the landscape and the
// wind; the coverage weights are Byram's intensities; the paper model is untouched; a gridded
// wind equal to the uniform wind burns the same fire bit for bit, and a split one burns each
// half under its own wind.

#include "fire/farsite_fire.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "config/config_reader.hpp"
#include "fire/fire_history.hpp"
#include "fire/landscape.hpp"
#include "fire/surface_fire.hpp"

namespace firetrack::fire {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kCell_m = 5.0;
const core::Aoi kAoi{1000.0, 1000.0};

// A landscape over the AOI of 20 m cells: elevation z(x, y), fuel f(x, y).
template <class Z, class F>
std::shared_ptr<const Landscape> MakeLandscape(Z z, F fuel) {
  RasterLayer e;
  e.grid = GridGeometry{50, 50, 20.0, {0.0, 0.0}};
  auto l = std::make_shared<Landscape>();
  l->grid = e.grid;
  for (int iy = 0; iy < 50; ++iy) {
    for (int ix = 0; ix < 50; ++ix) {
      const double x = (ix + 0.5) * 20.0, y = (iy + 0.5) * 20.0;
      e.values.push_back(z(x, y));
      l->fuel.push_back(static_cast<std::int16_t>(fuel(x, y)));
    }
  }
  l->elevation_m.assign(e.values.begin(), e.values.end());
  l->terrain = TerrainOf(e);
  return l;
}

FireParams Farsite(std::shared_ptr<const Landscape> l, double wind_mps, double towards_rad, core::Vec2 ignition) {
  FireParams p;
  p.model = FireModel::kFarsite;
  p.cell_m = kCell_m;
  p.wind_speed_mps = wind_mps;
  p.wind_direction_rad = towards_rad;
  p.ignition_center_m = ignition;
  p.farsite.wind_adjustment_factor = 0.4;
  p.farsite.inputs.landscape = std::move(l);
  p.farsite.inputs.fuels = std::make_shared<FuelCatalog>(config::ReadFuelModels("standard"));
  return p;
}

SurfaceFire FlatFire(const FireParams& p) {
  SurfaceFireInputs in;
  in.moisture = {0.06, 0.07, 0.08, 0.60, 0.90};
  in.wind_slope.midflame_wind_mps = p.farsite.wind_adjustment_factor * p.wind_speed_mps;
  return ComputeSurfaceFire(*p.farsite.inputs.fuels->FindNumber(102), in);
}

TEST(FarsiteFireTest, FlatUniformGrassBurnsThePointSourceEllipseOfRothermelsRates) {
  const double towards = 0.6;  // [rad]
  const core::Vec2 ignition(300.0, 350.0);
  const FireParams p = Farsite(MakeLandscape([](double, double) { return 500.0; }, [](double, double) { return 102; }),
                               5.0, towards, ignition);
  const int steps = 1800;  // 30 min
  const BurnRaster burn = BurnFarsite(p, kAoi, steps, 1.0);
  const SurfaceFire f = FlatFire(p);
  const double t = steps, head = f.spread_rate_m_per_min / 60.0 * t, back = f.back_rate_m_per_min / 60.0 * t;
  const double half_width = (head + back) / (2.0 * f.length_to_breadth);
  // The burnt cells' extent along the heading, against it and across it.
  const core::Vec2 u(std::cos(towards), std::sin(towards)), v(-u.y(), u.x());
  double ahead = 0.0, behind = 0.0, across = 0.0, area = 0.0;
  for (int iy = 0; iy < 200; ++iy) {
    for (int ix = 0; ix < 200; ++ix) {
      if (!std::isfinite(burn.arrival_s[static_cast<std::size_t>(iy * 200 + ix)])) continue;
      const core::Vec2 r = core::Vec2((ix + 0.5) * kCell_m, (iy + 0.5) * kCell_m) - ignition;
      ahead = std::max(ahead, r.dot(u));
      behind = std::max(behind, -r.dot(u));
      across = std::max(across, std::abs(r.dot(v)));
      area += kCell_m * kCell_m;
    }
  }
  // Within a cell diagonal (7.1 m) plus the 1 m ignition circle and the perimeter's first-order
  // error (under 1 % of the size at 10 m spacing, docs/perimeter.md).
  const double tolerance = kCell_m * std::sqrt(2.0) + 1.0 + 0.01 * head;
  EXPECT_NEAR(ahead, head, tolerance) << "head R t = " << head;
  EXPECT_NEAR(behind, back, tolerance) << "back R t / HB = " << back;
  EXPECT_NEAR(across, half_width, tolerance) << "half-width a t = " << half_width;
  const double ellipse = kPi * half_width * (head + back) / 2.0;
  EXPECT_NEAR(area / ellipse, 1.0, 0.03);
  ASSERT_GT(head, 200.0);  // the fire did grow (so that the tolerances above are tight)
}

TEST(FarsiteFireTest, TurningTheLandscapeAndTheWindByNinetyDegreesTurnsTheFire) {
  // A slope, a patch of shrub and a road; turned: (x, y) -> (1000 - y, x) about the AOI.
  const auto z = [](double x, double y) { return 0.1 * x + 0.05 * y + 30.0 * std::sin(y / 150.0); };
  const auto fuel = [](double x, double y) { return (x > 600 && y < 500) ? 142 : (std::abs(y - 700) < 10 ? 91 : 102); };
  const auto z_turned = [&](double x, double y) { return z(y, 1000.0 - x); };
  const auto fuel_turned = [&](double x, double y) { return fuel(y, 1000.0 - x); };
  const core::Vec2 ignition(420.0, 380.0), ignition_turned(1000.0 - 380.0, 420.0);
  const BurnRaster a = BurnFarsite(Farsite(MakeLandscape(z, fuel), 6.0, 0.3, ignition), kAoi, 1200, 1.0);
  const BurnRaster b = BurnFarsite(Farsite(MakeLandscape(z_turned, fuel_turned), 6.0, 0.3 + kPi / 2.0, ignition_turned),
                                   kAoi, 1200, 1.0);
  // Cell (ix, iy) turns into (199 - iy, ix).
  constexpr double kTimeTolerance_s = 0.01;
  int burnt = 0, differing = 0;
  for (int iy = 0; iy < 200; ++iy) {
    for (int ix = 0; ix < 200; ++ix) {
      const double ta = a.arrival_s[static_cast<std::size_t>(iy * 200 + ix)];
      const double tb = b.arrival_s[static_cast<std::size_t>(ix * 200 + (199 - iy))];
      burnt += std::isfinite(ta) ? 1 : 0;
      if (std::isfinite(ta) != std::isfinite(tb) || (std::isfinite(ta) && std::abs(ta - tb) > kTimeTolerance_s)) {
        ++differing;
      }
    }
  }
  ASSERT_GT(burnt, 1000);
  // The turned fire's fronts agree to about a micrometre (rounding in the turned sums, the
  // perimeter's hashed nudges of degenerate meetings; the ignition's polygon starts along the
  // wind, so its vertices turn too), so its sub-steps, about 10 s each here, end up to about
  // 1e-3 s apart: every cell burns in the same sub-step, its arrival times 0.01 s apart at most.
  EXPECT_EQ(differing, 0) << differing << " of " << burnt << " burnt cells differ";
}

TEST(FarsiteFireTest, CoverageWeightsAreByramsIntensityOrOne) {
  const double towards = 0.0;
  const core::Vec2 ignition(300.0, 500.0);
  FireParams p = Farsite(MakeLandscape([](double, double) { return 0.0; }, [](double, double) { return 102; }), 5.0,
                         towards, ignition);
  const SurfaceFire f = FlatFire(p);
  const BurnRaster intensity = BurnFarsite(p, kAoi, 1200, 1.0);
  p.farsite.coverage_weight = CoverageWeight::kUniform;
  const BurnRaster uniform = BurnFarsite(p, kAoi, 1200, 1.0);
  // The head cell (farthest east on the ignition's row) burns at Byram's head intensity, the
  // back cell at H_A x the back rate.
  const std::size_t row = static_cast<std::size_t>(500.0 / kCell_m) * 200;
  std::size_t head = row, back = row + 199;
  for (std::size_t c = row; c < row + 200; ++c) {
    if (!std::isfinite(intensity.arrival_s[c])) continue;
    head = std::max(head, c);
    back = std::min(back, c);
  }
  EXPECT_NEAR(intensity.value[head] / f.fireline_intensity_kw_per_m, 1.0, 0.05);
  EXPECT_NEAR(intensity.value[back] / (f.heat_per_unit_area_kj_per_m2 * f.back_rate_m_per_min / 60.0), 1.0, 0.1);
  for (std::size_t c = 0; c < uniform.value.size(); ++c) {
    EXPECT_EQ(std::isfinite(uniform.arrival_s[c]), std::isfinite(intensity.arrival_s[c]));
    if (std::isfinite(uniform.arrival_s[c])) {
      EXPECT_EQ(uniform.value[c], 1.0);
    }
  }
}

TEST(FarsiteFireTest, LaterIgnitionsAndAWindChangeTakeEffectAtTheirTimes) {
  FireParams p = Farsite(MakeLandscape([](double, double) { return 0.0; }, [](double, double) { return 102; }), 5.0,
                         0.0, {200.0, 200.0});
  p.farsite.ignitions = {{200.0, 200.0, 0.0, 0.0, 0.0}, {702.5, 700.0, 200.0, kPi / 2.0, 600.0}};
  p.farsite.wind_schedule = {{300.0, 5.0, kPi / 2.0}};  // from 300 s on, towards the north
  const BurnRaster burn = BurnFarsite(p, kAoi, 1200, 1.0);
  const auto arrival = [&](double x, double y) {
    return burn.arrival_s[static_cast<std::size_t>(y / kCell_m) * 200 + static_cast<std::size_t>(x / kCell_m)];
  };
  // The line from (702.5, 700) to (702.5, 900), through cell centres, burns at 600 s (the
  // raster's first update after the ignition), not before.
  EXPECT_GE(arrival(702.0, 800.0), 600.0);
  EXPECT_EQ(arrival(702.0, 800.0), 600.0);
  // Before 300 s the fire ran east, after it north: it reaches farther north of the ignition
  // than a fire under the first wind all along would have (its back and flank only).
  BurnRaster east_only;
  {
    FireParams q = p;
    q.farsite.wind_schedule.clear();
    q.farsite.ignitions.resize(1);
    east_only = BurnFarsite(q, kAoi, 1200, 1.0);
  }
  double north = 0.0, north_east_only = 0.0;
  for (int iy = 0; iy < 200; ++iy) {
    const std::size_t c = static_cast<std::size_t>(iy) * 200 + 40;  // the column x = 202.5 m
    if (std::isfinite(burn.arrival_s[c])) north = (iy + 0.5) * kCell_m;
    if (std::isfinite(east_only.arrival_s[c])) north_east_only = (iy + 0.5) * kCell_m;
  }
  EXPECT_GT(north, north_east_only + 50.0);
}

TEST(FarsiteFireTest, AGriddedWindEqualToTheUniformWindBurnsTheSameFireBitForBit) {
  // Second method: Landscape::wind holding fire.wind_* in every cell against the uniform run,
  // over slopes, shrub and a road, a point ignition (its 16-gon starts along the cell's wind)
  // and a line; every arrival time, every coverage weight and the history's digest equal.
  const auto z = [](double x, double y) { return 0.1 * x + 0.05 * y + 30.0 * std::sin(y / 150.0); };
  const auto fuel = [](double x, double y) { return (x > 600 && y < 500) ? 142 : (std::abs(y - 700) < 10 ? 91 : 102); };
  FireParams uniform = Farsite(MakeLandscape(z, fuel), 6.0, 0.3, {420.0, 380.0});
  uniform.farsite.ignitions = {{420.0, 380.0, 0.0, 0.0, 0.0}, {200.0, 800.0, 150.0, -0.4, 100.0}};
  FireParams gridded = uniform;
  {
    auto l = std::make_shared<Landscape>(*uniform.farsite.inputs.landscape);
    l->wind.assign(l->grid.cells(), OpenWind{uniform.wind_speed_mps, uniform.wind_direction_rad});
    gridded.farsite.inputs.landscape = std::move(l);
  }
  gridded.wind_speed_mps = 1.0;  // ignored for the fire under a gridded wind
  gridded.wind_direction_rad = 2.5;
  const BurnRaster a = BurnFarsite(uniform, kAoi, 900, 1.0);
  const BurnRaster b = BurnFarsite(gridded, kAoi, 900, 1.0);
  ASSERT_EQ(a.arrival_s.size(), b.arrival_s.size());
  int burnt = 0;
  for (std::size_t c = 0; c < a.arrival_s.size(); ++c) {
    burnt += std::isfinite(a.arrival_s[c]) ? 1 : 0;
    EXPECT_EQ(a.arrival_s[c], b.arrival_s[c]) << c;
    EXPECT_EQ(a.value[c], b.value[c]) << c;
  }
  ASSERT_GT(burnt, 1000);
  EXPECT_EQ(FireDigest(FireHistory(uniform, kAoi, 300, 3.0)), FireDigest(FireHistory(gridded, kAoi, 300, 3.0)));
}

TEST(FarsiteFireTest, AGriddedWindSplitInTwoDrivesEachHalfsHeadAtItsOwnRate) {
  // Flat grass; west of x = 500 m a 2 m/s wind towards the east, east of it 8 m/s towards the
  // east. Two ignitions on the ignition row, one in each half, 400 s: each head runs
  // R t of its half's wind (FlatFire's behave-tested rate), to a cell diagonal plus the 1 m
  // ignition circle and 1 % (the tolerances of the point-source test above).
  FireParams p = Farsite(MakeLandscape([](double, double) { return 0.0; }, [](double, double) { return 102; }), 2.0, 0.0,
                         {100.0, 500.0});
  auto l = std::make_shared<Landscape>(*p.farsite.inputs.landscape);
  l->wind.resize(l->grid.cells());
  for (int iy = 0; iy < 50; ++iy) {
    for (int ix = 0; ix < 50; ++ix) l->wind[l->grid.Index(ix, iy)] = {(ix + 0.5) * 20.0 < 500.0 ? 2.0 : 8.0, 0.0};
  }
  p.farsite.inputs.landscape = l;
  p.farsite.ignitions = {{100.0, 500.0, 0.0, 0.0, 0.0}, {560.0, 500.0, 0.0, 0.0, 0.0}};
  const int steps = 400;
  const BurnRaster burn = BurnFarsite(p, kAoi, steps, 1.0);
  FireParams slow = p, fast = p;
  fast.wind_speed_mps = 8.0;
  const double head_slow = FlatFire(slow).spread_rate_m_per_min / 60.0 * steps;
  const double head_fast = FlatFire(fast).spread_rate_m_per_min / 60.0 * steps;
  // The farthest burnt cell east of each ignition on its row (the western fire stays west of 500 m).
  const std::size_t row = static_cast<std::size_t>(500.0 / kCell_m) * 200;
  double reach_west = 0.0, reach_east = 0.0;
  for (std::size_t ix = 0; ix < 200; ++ix) {
    if (!std::isfinite(burn.arrival_s[row + ix])) continue;
    const double x = (static_cast<double>(ix) + 0.5) * kCell_m;
    if (x < 500.0) reach_west = std::max(reach_west, x - 100.0);
    else reach_east = std::max(reach_east, x - 560.0);
  }
  ASSERT_LT(100.0 + head_slow, 480.0);  // the western head stays in its half
  EXPECT_NEAR(reach_west, head_slow, kCell_m * std::sqrt(2.0) + 1.0 + 0.01 * head_slow);
  EXPECT_NEAR(reach_east, head_fast, kCell_m * std::sqrt(2.0) + 1.0 + 0.01 * head_fast);
  EXPECT_GT(head_fast, 2.0 * head_slow);
}

TEST(FarsiteFireTest, ThePaperModelIgnoresTheFarsiteKeys) {
  FireParams paper;
  paper.seed = 7;
  FireParams with_keys = paper;
  with_keys.farsite.moisture.dead_1h = 20.0;
  with_keys.farsite.perimeter_resolution_m = 50.0;
  EXPECT_EQ(FireDigest(FireHistory(paper, core::Aoi{}, 300, 1.0)), FireDigest(FireHistory(with_keys, core::Aoi{}, 300, 1.0)));
}

}  // namespace
}  // namespace firetrack::fire
