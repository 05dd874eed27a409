#pragma once
// A landscape from its raster files (docs/landscapes.md): elevation (-> slope and upslope
// direction), fuel model numbers and an optional canopy cover, on one grid, placed in W; and
// an optional gridded wind (WindNinja's speed and direction rasters) on a grid of its own,
// sampled at the landscape's cells.

#include <optional>
#include <vector>

#include "fire/landscape.hpp"
#include "landscape/raster_reader.hpp"

namespace firetrack::landscape {

struct LandscapeFiles {
  RasterSource elevation;                   // [m]
  RasterSource fuel;                        // fuel model numbers, integers in [0, 32767]
  std::optional<RasterSource> canopy_cover; // [%] in [0, 100]
  /// The rasters' projected coordinates [m] of W's origin; nullopt: the elevation raster's
  /// south-west corner (the landscape then starts at W's origin).
  std::optional<core::Vec2> origin;
  // The 20-ft wind, both or neither: speed [m/s] in [0, 30], and the direction it blows
  // *from* [deg] clockwise from north (WindNinja's *_vel.asc and *_ang.asc), on one grid of
  // their own that holds every landscape cell's centre.
  std::optional<RasterSource> wind_speed;
  std::optional<RasterSource> wind_direction;
};

/// The largest 20-ft wind speed a wind raster may hold [m/s] (fire.wind_speed_mps's range).
inline constexpr double kMaxWindSpeed_mps = 30.0;

/// The one place where WindNinja's direction convention becomes W's: a wind blowing *from*
/// `from_deg_cw_north` (degrees clockwise from north, WindNinja's *_ang.asc) blows *towards*
/// -90 deg - from, counter-clockwise from +x (east); wrapped into [0, 360) deg before the
/// conversion to radians, as fire.wind_direction_deg is. From 225 (south-west) gives
/// towards 45 deg (north-east), pi / 4.
double WindTowardsFromWindNinja_rad(double from_deg_cw_north);

/// The rasters as one landscape in W. Throws core::InputError naming the file at fault when a
/// raster cannot be read (ReadRaster), its grid differs from the elevation raster's, a fuel
/// value is not an integer in [0, 32767] or a canopy cover is outside [0, 100] %; for the
/// wind, when only one of the pair is given, the direction lies on another grid than the
/// speed, their grid does not hold every landscape cell's centre, or a speed a landscape cell
/// takes is outside [0, 30] m/s. Each landscape cell takes the wind of the wind cell holding
/// its centre (Landscape::wind); no data stays NaN (config/ checks it against the fuels).
fire::Landscape ReadLandscape(const LandscapeFiles& files);

/// The distinct fuel model numbers of `landscape`, ascending, kNoFuel left out.
std::vector<int> DistinctFuels(const fire::Landscape& landscape);

}  // namespace firetrack::landscape
