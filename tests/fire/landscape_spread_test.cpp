// The landscape's spread conditions (fire/landscape_spread.hpp): BehavePlus's wind adjustment
// factors (the published unsheltered table, behave's own sheltered test case), the wind and
// slope turned between W and Rothermel's upslope frame, the front's normal rate, and a wind
// per cell (a gridded wind): the same as the uniform wind where it is uniform, each cell's own
// wind where it is not.

#include "fire/landscape_spread.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "config/config_reader.hpp"

namespace firetrack::fire {
namespace {

constexpr double kMPerFt = 0.3048;
constexpr double kPi = std::numbers::pi;

TEST(WindAdjustmentFactorTest, UnshelteredFactorsAreBehavePlussTable) {
  // BehavePlus (Andrews 2012, RMRS-GTR-266) tabulates the unsheltered WAF of Anderson's models by fuel bed
  // depth, two decimals: FM1 (1 ft) 0.36, FM3 (2.5 ft) 0.44, FM4 (6 ft) 0.55.
  EXPECT_NEAR(WindAdjustmentFactor(1.0 * kMPerFt, 0.0, 15.0, 0.5), 0.36, 0.005);
  EXPECT_NEAR(WindAdjustmentFactor(2.5 * kMPerFt, 0.0, 15.0, 0.5), 0.44, 0.005);
  EXPECT_NEAR(WindAdjustmentFactor(6.0 * kMPerFt, 0.0, 15.0, 0.5), 0.55, 0.005);
  // A crown fill of at most 5 % (cover 0.3 x ratio 0.5 / 3) leaves the fuel unsheltered.
  EXPECT_EQ(WindAdjustmentFactor(kMPerFt, 0.3, 15.0, 0.5), WindAdjustmentFactor(kMPerFt, 0.0, 15.0, 0.5));
}

TEST(WindAdjustmentFactorTest, TheShelteredFactorGivesBehavesFuelModel4UnderCanopy) {
  // behave, src/testBehave/testBehave.cpp, "Test Fuel Model 4, north oriented mode, 20 foot
  // 90 degree wind, 0 degree aspect, 40 percent canopy cover": a 5 mi/h 20-ft wind, 30 ft
  // canopy, crown ratio 0.5, 30 deg slope, wind across the slope; 46.631688 ch/h.
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  SurfaceFireInputs in;
  in.moisture = {0.06, 0.07, 0.08, 0.60, 0.90};
  in.wind_slope.midflame_wind_mps = 5.0 * 0.44704 * WindAdjustmentFactor(6.0 * kMPerFt, 0.4, 30.0 * kMPerFt, 0.5);
  in.wind_slope.wind_direction_rad = kPi / 2.0;
  in.wind_slope.slope = std::tan(kPi / 6.0);
  const double chains_per_hour = ComputeSurfaceFire(*catalogue.FindNumber(4), in).spread_rate_m_per_min / (66.0 * kMPerFt / 60.0);
  EXPECT_NEAR(chains_per_hour, 46.631688, 1e-6 * 46.631688);
}

// A 3 x 3 landscape of 10 m cells, one fuel, elevation z = gx x + gy y.
Landscape Plane(int fuel, double gx, double gy) {
  RasterLayer e;
  e.grid = GridGeometry{3, 3, 10.0, {0.0, 0.0}};
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 3; ++ix) e.values.push_back(gx * (ix + 0.5) * 10.0 + gy * (iy + 0.5) * 10.0);
  }
  Landscape l;
  l.grid = e.grid;
  l.elevation_m.assign(e.values.begin(), e.values.end());
  l.terrain = TerrainOf(e);
  l.fuel.assign(9, static_cast<std::int16_t>(fuel));
  return l;
}

TEST(LandscapeSpreadTest, OnFlatGroundTheFireHeadsWithTheWindAtBehavesRate) {
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  FarsiteParams p;
  p.wind_adjustment_factor = 0.4;
  const double towards = 2.0;  // [rad] CCW from +x: north-west-ish
  const LandscapeSpread s(Plane(102, 0.0, 0.0), catalogue, p, {5.0, towards});
  SurfaceFireInputs in;
  in.moisture = {0.06, 0.07, 0.08, 0.60, 0.90};
  in.wind_slope.midflame_wind_mps = 2.0;
  const SurfaceFire f = ComputeSurfaceFire(*catalogue.FindNumber(102), in);
  const LocalSpread e = s.At({15.0, 15.0}, 0.0);
  EXPECT_NEAR(e.head_rate_mps, f.spread_rate_m_per_min / 60.0, 1e-12);
  EXPECT_NEAR(e.length_to_breadth, f.length_to_breadth, 1e-12);
  EXPECT_NEAR(std::remainder(e.heading_rad - towards, 2.0 * kPi), 0.0, 1e-12);
  EXPECT_NEAR(s.CellAt({15.0, 15.0}).heat_per_unit_area_kj_per_m2, f.heat_per_unit_area_kj_per_m2, 1e-9);
}

TEST(LandscapeSpreadTest, WithoutWindTheFireHeadsUpslopeAndAWindAcrossTurnsItBetween) {
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  FarsiteParams p;
  p.wind_adjustment_factor = 0.4;
  // Upslope towards the north (+y), 30 %.
  const LandscapeSpread calm(Plane(102, 0.0, 0.3), catalogue, p, {0.0, 0.0});
  EXPECT_NEAR(calm.At({15.0, 15.0}, 0.0).heading_rad, kPi / 2.0, 1e-6);
  // A wind towards the east: the head lies between east and north, and mirroring the wind
  // (towards the west) mirrors the heading about the upslope direction.
  const double east = LandscapeSpread(Plane(102, 0.0, 0.3), catalogue, p, {3.0, 0.0}).At({15.0, 15.0}, 0.0).heading_rad;
  const double west = LandscapeSpread(Plane(102, 0.0, 0.3), catalogue, p, {3.0, kPi}).At({15.0, 15.0}, 0.0).heading_rad;
  EXPECT_GT(std::remainder(east, 2.0 * kPi), 0.0);
  EXPECT_LT(std::remainder(east, 2.0 * kPi), kPi / 2.0);
  EXPECT_NEAR(std::remainder(east - kPi / 2.0, 2.0 * kPi), -std::remainder(west - kPi / 2.0, 2.0 * kPi), 1e-6);
}

TEST(LandscapeSpreadTest, NonBurnableAndMissingCellsDoNotSpread) {
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  Landscape l = Plane(102, 0.0, 0.0);
  l.fuel[4] = 91;                      // NB1 in the middle
  l.fuel[0] = Landscape::kNoFuel;      // no data in a corner
  const LandscapeSpread s(l, catalogue, FarsiteParams{}, {5.0, 0.0});
  EXPECT_EQ(s.At({15.0, 15.0}, 0.0).head_rate_mps, 0.0);
  EXPECT_EQ(s.At({5.0, 5.0}, 0.0).head_rate_mps, 0.0);
  EXPECT_GT(s.At({25.0, 25.0}, 0.0).head_rate_mps, 0.0);
  l.fuel[8] = 7;  // FM7 is not in a GR2-only catalogue
  const FuelCatalog gr2({*catalogue.FindNumber(102)});
  EXPECT_THROW(LandscapeSpread(l, gr2, FarsiteParams{}, {5.0, 0.0}), std::invalid_argument);
}

TEST(LandscapeSpreadTest, AWindPerCellEqualToTheUniformWindGivesItsCellsBitForBit) {
  // Second method: the per-cell constructor with the uniform wind in every cell, on sloped
  // ground with several fuels and the per-cell wind adjustment factor; equality of every bit.
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  Landscape l = Plane(102, 0.12, -0.31);
  l.fuel[1] = 142;
  l.fuel[5] = 161;
  l.fuel[7] = 91;
  const OpenWind wind{6.5, 0.8};
  const LandscapeSpread uniform(l, catalogue, FarsiteParams{}, wind);
  const LandscapeSpread per_cell(l, catalogue, FarsiteParams{}, std::vector<OpenWind>(l.grid.cells(), wind));
  for (std::size_t c = 0; c < l.grid.cells(); ++c) {
    EXPECT_EQ(per_cell.cells()[c].ellipse.head_rate_mps, uniform.cells()[c].ellipse.head_rate_mps) << c;
    EXPECT_EQ(per_cell.cells()[c].ellipse.length_to_breadth, uniform.cells()[c].ellipse.length_to_breadth) << c;
    EXPECT_EQ(per_cell.cells()[c].ellipse.heading_rad, uniform.cells()[c].ellipse.heading_rad) << c;
    EXPECT_EQ(per_cell.cells()[c].heat_per_unit_area_kj_per_m2, uniform.cells()[c].heat_per_unit_area_kj_per_m2) << c;
  }
  EXPECT_GT(uniform.cells()[4].ellipse.head_rate_mps, 0.0);
}

TEST(LandscapeSpreadTest, EachHalfOfASplitWindBurnsAtTheSurfaceFireOfItsOwnWind) {
  // The 3 x 3 plane rising 20 % towards the north; the west column under a 2 m/s wind towards
  // 0.3 rad, the rest under 7 m/s towards 2.0 rad. Oracle: fire::ComputeSurfaceFire for the
  // cell's own wind (midflame = 0.4 x 20-ft wind, clockwise from the cell's upslope), to 1e-12
  // relative.
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  const Landscape l = Plane(102, 0.0, 0.2);
  FarsiteParams p;
  p.wind_adjustment_factor = 0.4;
  const OpenWind west{2.0, 0.3}, east{7.0, 2.0};
  std::vector<OpenWind> wind(l.grid.cells());
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 3; ++ix) wind[l.grid.Index(ix, iy)] = ix == 0 ? west : east;
  }
  const LandscapeSpread s(l, catalogue, p, wind);
  for (std::size_t c = 0; c < l.grid.cells(); ++c) {
    const OpenWind& w = wind[c];
    SurfaceFireInputs in;
    in.moisture = {0.06, 0.07, 0.08, 0.60, 0.90};
    in.wind_slope.midflame_wind_mps = 0.4 * w.speed_mps;
    in.wind_slope.wind_direction_rad = l.terrain.upslope_rad[c] - w.direction_rad;
    in.wind_slope.slope = l.terrain.slope[c];
    const SurfaceFire f = ComputeSurfaceFire(*catalogue.FindNumber(102), in);
    const double head = f.spread_rate_m_per_min / 60.0;
    EXPECT_NEAR(s.cells()[c].ellipse.head_rate_mps, head, 1e-12 * head) << c;
    EXPECT_NEAR(s.cells()[c].ellipse.length_to_breadth, f.length_to_breadth, 1e-12 * f.length_to_breadth) << c;
  }
  // The halves differ (7 m/s drives a faster head than 2 m/s): the test can fail.
  EXPECT_GT(s.At({25.0, 15.0}, 0.0).head_rate_mps, 2.0 * s.At({5.0, 15.0}, 0.0).head_rate_mps);
}

TEST(LandscapeSpreadTest, AWindPerCellNeedsOneWindPerCellAndAFiniteWindWhereItBurns) {
  const FuelCatalog catalogue = config::ReadFuelModels("standard");
  Landscape l = Plane(102, 0.0, 0.0);
  EXPECT_THROW(LandscapeSpread(l, catalogue, FarsiteParams{}, std::vector<OpenWind>(8)), std::invalid_argument);
  std::vector<OpenWind> wind(9, OpenWind{3.0, 0.0});
  wind[4] = {std::nan(""), std::nan("")};
  EXPECT_THROW(LandscapeSpread(l, catalogue, FarsiteParams{}, wind), std::invalid_argument);
  l.fuel[4] = 91;  // NB1 does not burn: its wind does not matter
  EXPECT_EQ(LandscapeSpread(l, catalogue, FarsiteParams{}, wind).cells()[4].ellipse.head_rate_mps, 0.0);
}

TEST(NormalSpreadRateTest, IsTheHeadAlongTheHeadingTheBackAgainstItAndTheFlankRateAcross) {
  // R 2 m/s, LB 3: HB = (3 + sqrt 8)^2, b = (R + R / HB) / 2, a = b / 3, c = b - R / HB.
  const LocalSpread e{2.0, 3.0, 0.5};
  const double hb = std::pow(3.0 + std::sqrt(8.0), 2.0), b = (2.0 + 2.0 / hb) / 2.0;
  const core::Vec2 u(std::cos(0.5), std::sin(0.5)), v(-u.y(), u.x());
  EXPECT_NEAR(NormalSpreadRate_mps(e, u), 2.0, 1e-12);
  EXPECT_NEAR(NormalSpreadRate_mps(e, -u), 2.0 / hb, 1e-12);
  EXPECT_NEAR(NormalSpreadRate_mps(e, v), b / 3.0, 1e-12);
}

}  // namespace
}  // namespace firetrack::fire
