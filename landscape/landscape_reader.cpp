#include "landscape/landscape_reader.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"

namespace firetrack::landscape {
namespace {

constexpr double kGridTolerance_m = 1e-6;  // layers' origins and cells agree to this
constexpr double kMaxFuelNumber = 32767;   // fits the landscape's int16 fuel numbers
constexpr double kMaxCanopyPct = 100.0;
constexpr double kPercent = 100.0;
constexpr double kDegPerTurn = 360.0;                    // [deg]
constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // [rad/deg]
constexpr double kNorthCcwFromEast_deg = 90.0;           // north, counter-clockwise from +x [deg]
constexpr double kHalfTurn_deg = 180.0;                  // from -> towards [deg]

std::string Describe(const fire::GridGeometry& g) {
  std::string s = std::to_string(g.nx);
  s += " x ";
  s += std::to_string(g.ny);
  s += " cells of ";
  s += core::FormatNumber(g.cell_m);
  s += " m from (";
  s += core::FormatNumber(g.origin.x());
  s += ", ";
  s += core::FormatNumber(g.origin.y());
  s += ')';
  return s;
}

// A layer other than the elevation, read and held to the elevation's grid.
fire::RasterLayer ReadOnGrid(const RasterSource& source, const fire::GridGeometry& grid) {
  fire::RasterLayer layer = ReadRaster(source);
  if (!layer.grid.SameAs(grid, kGridTolerance_m)) {
    throw core::InputError(source.label, 0, source.key,
                           "its grid (" + Describe(layer.grid) + ") differs from the elevation raster's (" +
                               Describe(grid) + ")");
  }
  return layer;
}

std::vector<std::int16_t> FuelNumbers(const RasterSource& source, const fire::RasterLayer& layer) {
  std::vector<std::int16_t> fuel(layer.values.size(), fire::Landscape::kNoFuel);
  for (std::size_t i = 0; i < fuel.size(); ++i) {
    const double v = layer.values[i];
    if (std::isnan(v)) continue;
    if (v < 0.0 || v > kMaxFuelNumber || v != std::floor(v)) {
      const int ix = static_cast<int>(i % static_cast<std::size_t>(layer.grid.nx));
      const int iy = static_cast<int>(i / static_cast<std::size_t>(layer.grid.nx));
      throw core::InputError(source.label, 0, source.key,
                             "fuel model number " + core::FormatNumber(v) + " at column " + std::to_string(ix) +
                                 ", row " + std::to_string(layer.grid.ny - 1 - iy) +
                                 " (from the north) is not an integer in [0, 32767]");
    }
    fuel[i] = static_cast<std::int16_t>(v);
  }
  return fuel;
}

std::vector<float> CanopyFractions(const RasterSource& source, const fire::RasterLayer& layer) {
  std::vector<float> cover(layer.values.size(), 0.0F);
  for (std::size_t i = 0; i < cover.size(); ++i) {
    const double v = layer.values[i];
    if (std::isnan(v)) continue;  // no data: no canopy
    if (v < 0.0 || v > kMaxCanopyPct) {
      throw core::InputError(source.label, 0, source.key,
                             "canopy cover " + core::FormatNumber(v) + " % is outside [0, 100] %");
    }
    cover[i] = static_cast<float>(v / kPercent);
  }
  return cover;
}

// The corner-to-corner span of a grid's cell centres, for messages.
std::string Centres(const fire::GridGeometry& g) {
  std::string s = "centres from (";
  s += core::FormatNumber(g.origin.x() + 0.5 * g.cell_m);
  s += ", ";
  s += core::FormatNumber(g.origin.y() + 0.5 * g.cell_m);
  s += ") to (";
  s += core::FormatNumber(g.max_x() - 0.5 * g.cell_m);
  s += ", ";
  s += core::FormatNumber(g.max_y() - 0.5 * g.cell_m);
  s += ')';
  return s;
}

// The wind grid holds the centre of every cell of `land` (both in the rasters' frame).
void CheckWindCovers(const RasterSource& source, const fire::GridGeometry& wind, const fire::GridGeometry& land) {
  const double half = 0.5 * land.cell_m;
  if (wind.origin.x() <= land.origin.x() + half + kGridTolerance_m &&
      wind.origin.y() <= land.origin.y() + half + kGridTolerance_m &&
      wind.max_x() >= land.max_x() - half - kGridTolerance_m && wind.max_y() >= land.max_y() - half - kGridTolerance_m) {
    return;
  }
  throw core::InputError(source.label, 0, source.key,
                         "its grid (" + Describe(wind) + ") does not cover the landscape: it must hold every " +
                             "landscape cell's centre, the elevation raster's " + Centres(land) + " (" +
                             Describe(land) + ")");
}

// Each landscape cell's wind: the wind cells holding its centre, speed checked, the
// direction turned into W's convention. No data stays NaN.
std::vector<fire::OpenWind> WindOf(const LandscapeFiles& files, const fire::GridGeometry& land) {
  if (!files.wind_speed && !files.wind_direction) return {};
  if (!files.wind_speed || !files.wind_direction) {
    const RasterSource& given = files.wind_speed ? *files.wind_speed : *files.wind_direction;
    throw core::InputError(given.label, 0, given.key,
                           "a wind raster needs its pair: give both fire.landscape.wind_speed and "
                           "fire.landscape.wind_direction, or neither");
  }
  const fire::RasterLayer speed = ReadRaster(*files.wind_speed);
  const fire::RasterLayer direction = ReadRaster(*files.wind_direction);
  if (!direction.grid.SameAs(speed.grid, kGridTolerance_m)) {
    throw core::InputError(files.wind_direction->label, 0, files.wind_direction->key,
                           "its grid (" + Describe(direction.grid) + ") differs from the wind speed raster's (" +
                               Describe(speed.grid) + ")");
  }
  CheckWindCovers(*files.wind_speed, speed.grid, land);
  std::vector<fire::OpenWind> wind(land.cells());
  for (int iy = 0; iy < land.ny; ++iy) {
    for (int ix = 0; ix < land.nx; ++ix) {
      const core::Vec2 centre = land.origin + land.cell_m * core::Vec2(ix + 0.5, iy + 0.5);
      const std::size_t w = speed.grid.CellIndexAt(centre);
      const double v = speed.values[w];
      if (v < 0.0 || v > kMaxWindSpeed_mps) {
        const int wx = static_cast<int>(w % static_cast<std::size_t>(speed.grid.nx));
        const int wy = static_cast<int>(w / static_cast<std::size_t>(speed.grid.nx));
        throw core::InputError(files.wind_speed->label, 0, files.wind_speed->key,
                               "wind speed " + core::FormatNumber(v) + " m/s at column " + std::to_string(wx) +
                                   ", row " + std::to_string(speed.grid.ny - 1 - wy) +
                                   " (from the north) is outside [0, 30] m/s");
      }
      wind[land.Index(ix, iy)] = {v, WindTowardsFromWindNinja_rad(direction.values[w])};
    }
  }
  return wind;
}

}  // namespace

double WindTowardsFromWindNinja_rad(double from_deg_cw_north) {
  // Towards = from + 180 deg clockwise from north; counter-clockwise from east that is
  // 90 - (from + 180) = -90 - from. Wrapped as the param tables wrap fire.wind_direction_deg.
  double towards_deg = std::fmod(kNorthCcwFromEast_deg - kHalfTurn_deg - from_deg_cw_north, kDegPerTurn);
  if (towards_deg < 0.0) towards_deg += kDegPerTurn;
  if (towards_deg >= kDegPerTurn) towards_deg = 0.0;  // -1e-20 + 360 rounds to 360
  return towards_deg * kRadPerDeg;
}

fire::Landscape ReadLandscape(const LandscapeFiles& files) {
  const fire::RasterLayer elevation = ReadRaster(files.elevation);
  fire::Landscape l;
  l.grid = elevation.grid;
  l.elevation_m.assign(elevation.values.begin(), elevation.values.end());
  l.terrain = fire::TerrainOf(elevation);
  l.fuel = FuelNumbers(files.fuel, ReadOnGrid(files.fuel, elevation.grid));
  if (files.canopy_cover) l.canopy_cover = CanopyFractions(*files.canopy_cover, ReadOnGrid(*files.canopy_cover, elevation.grid));
  l.wind = WindOf(files, elevation.grid);  // sampled in the rasters' frame, before W's shift
  l.grid.origin = elevation.grid.origin - files.origin.value_or(elevation.grid.origin);
  return l;
}

std::vector<int> DistinctFuels(const fire::Landscape& landscape) {
  std::vector<bool> seen(static_cast<std::size_t>(kMaxFuelNumber) + 1, false);
  for (const std::int16_t f : landscape.fuel) {
    if (f >= 0) seen[static_cast<std::size_t>(f)] = true;
  }
  std::vector<int> out;
  for (std::size_t f = 0; f < seen.size(); ++f) {
    if (seen[f]) out.push_back(static_cast<int>(f));
  }
  return out;
}

}  // namespace firetrack::landscape
