#pragma once
// The FARSITE-grade fire (docs/design.md section 22): Rothermel spread on the landscape
// (fire/landscape_spread.hpp), Richards' perimeter growth (fire/fire_fronts.hpp) from the
// scenario's ignitions under its wind (constant, a schedule, or a gridded wind per landscape
// cell), rasterised on the fire influence map's grid as each cell's arrival time and coverage
// weight.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/types.hpp"
#include "fire/fire_history.hpp"
#include "fire/fire_params.hpp"

namespace firetrack::fire {

/// What the perimeter did over the run.
struct FarsiteReport {
  int substeps = 0;               // perimeter sub-steps
  int crossings = 0;              // crossings resolved (loops clipped, fronts merged)
  std::size_t max_vertices = 0;   // most vertices at once
  std::size_t burnt_cells = 0;    // fire influence map cells burnt by the end
  double burnt_area_m2 = 0.0;     // the perimeter's area inside the AOI at the end
};

/// The fire `params` describes (model farsite, its inputs loaded by config/) on the grid of
/// params.cell_m cells over `aoi`, burnt for steps x dt_s seconds: per cell its arrival time
/// (the end of the perimeter sub-step that first covered its centre; +inf: not within the run,
/// or a cell whose fuel does not burn) and its value, by params.farsite.coverage_weight:
/// Byram's fireline intensity H_A x the front's normal spread rate there [kW/m] (the rate from
/// the arrival times' gradient direction in the cell's ellipse), or 1. Throws
/// std::invalid_argument when the inputs are not loaded.
/// Per cell of the same grid, 1 where the FARSITE-grade fire cannot burn at any wind: no fuel
/// or elevation data, a non-burnable fuel model, or fuel at or above its moisture of
/// extinction (for figures).
std::vector<std::uint8_t> UnburnableCells(const FireParams& params, const core::Aoi& aoi);

BurnRaster BurnFarsite(const FireParams& params, const core::Aoi& aoi, int steps, double dt_s,
                       FarsiteReport* report = nullptr);

}  // namespace firetrack::fire
