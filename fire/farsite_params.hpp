#pragma once
// Parameters of the FARSITE-grade fire (docs/design.md section 22): the scenario file's fire
// keys that apply when `fire.model` is farsite. Keys, units and ranges: FarsiteParamTable()
// (docs/configuration.md); the wind is the paper model's `fire.wind_speed_mps` and
// `fire.wind_direction_deg`, taken as the wind 20 ft (6.1 m) above the vegetation, or the
// gridded wind of `fire.landscape.wind_speed` and `fire.landscape.wind_direction`.

#include <memory>
#include <string>
#include <vector>

#include "core/param_table_fwd.hpp"

namespace firetrack::fire {

struct Landscape;
class FuelCatalog;

/// Which fire a scenario burns.
enum class FireModel {
  kPaper,    // the paper's drifting heat sources (section 4)
  kFarsite,  // Rothermel spread rates on a landscape, Richards' elliptical perimeter growth
};

/// What a boundary point of the FARSITE-grade fire weighs in coverage (`fim_value`).
enum class CoverageWeight {
  kIntensity,  // Byram's fireline intensity where the front crossed the cell [kW/m]
  kUniform,    // 1 for every burnt cell: FC becomes the share of boundary cells covered
};

/// One ignition: a point, or a line from it.
struct IgnitionSpec {
  double x_m = 0.0;                 // world x [m], inside the AOI
  double y_m = 0.0;                 // world y [m], inside the AOI
  double line_length_m = 0.0;       // 0: a point; else a line this long [m], [0, 1e5]
  double line_direction_rad = 0.0;  // the line's direction from (x, y), CCW from +x [rad]
  double time_s = 0.0;              // when it ignites [s], [0, 1e7]
};

/// A change of the wind at a time (a weather stream): from start_s on, until the next entry.
struct WindPeriod {
  double start_s = 0.0;              // [s], [0, 1e7]; entries in ascending order
  double speed_mps = 0.0;            // wind 20 ft above the vegetation [m/s], [0, 30]
  double direction_rad = 0.0;        // direction it blows towards, CCW from +x [rad]
};

/// Dead and live fuel moistures [% of dry weight].
struct FuelMoisturePct {
  double dead_1h = 6.0;      // 1-h dead fuel [%], [1, 60]; behave's test cases: 6
  double dead_10h = 7.0;     // 10-h dead fuel [%], [1, 60]; 7
  double dead_100h = 8.0;    // 100-h dead fuel [%], [1, 60]; 8
  double live_herb = 60.0;   // live herbaceous [%], [30, 300]; 60
  double live_woody = 90.0;  // live woody [%], [30, 300]; 90
};

/// What config/ loads from the files the keys name: the landscape (in W) and the fuel
/// catalogue. Shared read-only by every copy of the scenario (jobs, batches, ranks each
/// read their own).
struct FarsiteInputs {
  std::shared_ptr<const Landscape> landscape;
  std::shared_ptr<const FuelCatalog> fuels;
};

struct FarsiteParams {
  std::string elevation;              // fire.landscape.elevation: raster file [m]; needed
  std::string fuel;                   // fire.landscape.fuel: raster of fuel model numbers; needed
  std::string canopy_cover;           // fire.landscape.canopy_cover: raster [%]; "" none
  std::string wind_speed;             // fire.landscape.wind_speed: raster of the 20-ft wind [m/s]; "" none
  std::string wind_direction;         // fire.landscape.wind_direction: raster [deg] CW from north, blowing from; "" none
  std::string fuels = "standard";     // the fuel catalogue (models/fuels/) or a YAML file
  FuelMoisturePct moisture;
  double wind_adjustment_factor = 0.0;  // midflame / 20-ft wind [-], (0, 1]; 0 (not given): per cell
  double canopy_height_m = 15.0;      // with a canopy layer: the stand's height [m], (0, 100]
  double crown_ratio = 0.5;           // with a canopy layer: crown length over tree height [-], (0, 1]
  bool wind_limit = false;            // Rothermel's effective wind limit (Andrews et al. 2013): off
  double perimeter_resolution_m = 10.0;  // largest vertex spacing [m], [0.5, 1000]
  double distance_resolution_m = 2.5;    // farthest a vertex moves in one sub-step [m], [0.1, 500], at most half the above
  double max_time_step_s = 60.0;         // longest sub-step [s], [0.1, 3600]
  CoverageWeight coverage_weight = CoverageWeight::kIntensity;
  std::vector<IgnitionSpec> ignitions;   // empty: a point at fire.ignition_center_m at t = 0
  std::vector<WindPeriod> wind_schedule; // empty: fire.wind_* all along (or the wind rasters)
  FarsiteInputs inputs;                  // loaded by config/ (not keys)
};

/// The keys of one entry of fire.ignitions and of fire.wind_schedule (fire/farsite_params.cpp).
const core::ParamTable<IgnitionSpec>& IgnitionParamTable();
const core::ParamTable<WindPeriod>& WindPeriodParamTable();
/// The fuel moisture keys (section fire.moisture).
const core::ParamTable<FuelMoisturePct>& FuelMoistureParamTable();
/// The FARSITE-grade fire's keys, in section "" of the fire table (embedded there).
const core::ParamTable<FarsiteParams>& FarsiteParamTable();

}  // namespace firetrack::fire
