#pragma once
// The ground a FARSITE-grade fire burns over (docs/design.md section 22): north-up grids of
// square cells over W holding elevation, the slope and upslope direction derived from it,
// fuel model numbers, an optional canopy cover and an optional gridded wind. Plain data; the
// rasters are read by landscape/ (GDAL), the spread rates computed in fire/.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace firetrack::fire {

/// A north-up grid of square cells: cell (ix, iy) covers [x0 + ix c, x0 + (ix + 1) c) x
/// [y0 + iy c, y0 + (iy + 1) c) with (x0, y0) = origin and c = cell_m; rows iy count from
/// the south, values are stored at index iy * nx + ix.
struct GridGeometry {
  int nx = 0;               // columns, along +x [-]
  int ny = 0;               // rows, along +y [-]
  double cell_m = 0.0;      // cell side [m], > 0
  core::Vec2 origin{0, 0};  // the grid's south-west corner [m] (in W, or a raster's projected frame)

  std::size_t cells() const { return static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny); }
  std::size_t Index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix);
  }
  double max_x() const { return origin.x() + nx * cell_m; }
  double max_y() const { return origin.y() + ny * cell_m; }
  /// Whether p lies in the grid's closed rectangle.
  bool Contains(const core::Vec2& p) const {
    return p.x() >= origin.x() && p.x() <= max_x() && p.y() >= origin.y() && p.y() <= max_y();
  }
  /// The cell holding p, clamped to the grid (a point on the east or north edge lies in the
  /// last column or row).
  std::size_t CellIndexAt(const core::Vec2& p) const;
  /// Same size, cell and origin to within `tolerance_m`.
  bool SameAs(const GridGeometry& other, double tolerance_m) const;
};

/// One band of a raster on its grid; NaN marks no data.
struct RasterLayer {
  GridGeometry grid;
  std::vector<double> values;  // grid.cells(), index iy * nx + ix
};

/// Slope and upslope direction of every cell of an elevation grid (Horn 1981, the 3 x 3
/// weights 1 2 1 of gdaldem): dz/dx from the columns either side, dz/dy from the rows
/// either side; at the grid's edges and next to no data it is one-sided, and it weighs only
/// the lines across whose both cells have data, so a plane is exact everywhere.
struct Terrain {
  std::vector<float> slope;        // |grad z|: rise over run [-], >= 0 (0 where the cell has no data)
  std::vector<float> upslope_rad;  // direction of grad z, CCW from +x [rad], in (-pi, pi]; 0 where flat
};
Terrain TerrainOf(const RasterLayer& elevation);

/// The wind 20 ft (6.1 m) above the vegetation.
struct OpenWind {
  double speed_mps = 0.0;      // [m/s], >= 0
  double direction_rad = 0.0;  // direction it blows towards, CCW from +x [rad]
};

/// A landscape in W: the layers on one grid (GridGeometry::origin in W).
struct Landscape {
  GridGeometry grid;
  std::vector<float> elevation_m;   // grid.cells() [m]; NaN: no data
  Terrain terrain;                  // from elevation_m
  std::vector<std::int16_t> fuel;   // fuel model number per cell; kNoFuel where the raster has none
  std::vector<float> canopy_cover;  // fraction [0, 1] per cell; empty: no canopy layer
  // Per cell, the wind of fire.landscape.wind_speed / wind_direction's cell holding the
  // cell's centre, constant in time (docs/landscapes.md "Wind rasters"); NaN where those
  // rasters have no data (config/ allows that only on cells that cannot burn). Empty: the
  // scenario's fire.wind_* and fire.wind_schedule.
  std::vector<OpenWind> wind;
  static constexpr std::int16_t kNoFuel = -1;
};

}  // namespace firetrack::fire
