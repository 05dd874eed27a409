#include "fire/farsite_params.hpp"

#include <numbers>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::fire {
namespace {

constexpr double kDegPerTurn = 360.0;                    // [deg]
constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // [rad/deg]
constexpr double kMaxTime_s = 1e7;                       // ignitions, wind periods (116 days)
constexpr std::size_t kMaxIgnitions = 1000;
constexpr std::size_t kMaxWindPeriods = 10000;
constexpr const char* kRasterFile = "raster file, relative to the scenario's directory";

// Every entry of a list inside its table's ranges, and at most `max` of them.
template <class T>
core::Verdict ListRanges(const std::vector<T>& list, const core::ParamTable<T>& table, const std::string& key,
                         std::size_t max) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (core::Verdict v = table.CheckRanges(list[i], key + "[" + std::to_string(i) + "]."))
      return v;
  }
  if (list.size() > max) {
    return core::ParamVerdict{{key}, key + " must have at most " + std::to_string(max) + " entries, got " +
                                         std::to_string(list.size())};
  }
  return std::nullopt;
}

// The wind schedule's periods start in ascending order.
core::Verdict ScheduleOrder(const FarsiteParams& f) {
  if (core::Verdict v = ListRanges(f.wind_schedule, WindPeriodParamTable(), "fire.wind_schedule", kMaxWindPeriods))
    return v;
  for (std::size_t i = 1; i < f.wind_schedule.size(); ++i) {
    if (!(f.wind_schedule[i].start_s > f.wind_schedule[i - 1].start_s)) {
      const std::string key = "fire.wind_schedule[" + std::to_string(i) + "].start_s";
      return core::ParamVerdict{{key}, key + " must be later than the entry before it, got " +
                                           core::FormatNumber(f.wind_schedule[i].start_s) + " after " +
                                           core::FormatNumber(f.wind_schedule[i - 1].start_s)};
    }
  }
  return std::nullopt;
}

// The perimeter's edges may be no shorter than the distance a vertex moves in one sub-step
// (fire/farsite_fire.cpp's PerimeterSettings), and a cut edge must not fall below that: the
// longest edge is at least twice the sub-step's move.
core::Verdict ResolutionOrder(const FarsiteParams& f) {
  if (f.perimeter_resolution_m >= 2.0 * f.distance_resolution_m) return std::nullopt;
  return core::ParamVerdict{{"fire.perimeter_resolution_m", "fire.distance_resolution_m"},
                            "fire.perimeter_resolution_m must be at least twice fire.distance_resolution_m, got " +
                                core::FormatNumber(f.perimeter_resolution_m) + " and " +
                                core::FormatNumber(f.distance_resolution_m)};
}

// The wind rasters come as a pair, and a gridded wind is constant in time: no schedule.
core::Verdict WindRasters(const FarsiteParams& f) {
  const std::string speed = "fire.landscape.wind_speed", direction = "fire.landscape.wind_direction";
  if (f.wind_speed.empty() != f.wind_direction.empty()) {
    const std::string& given = f.wind_speed.empty() ? direction : speed;
    const std::string& missing = f.wind_speed.empty() ? speed : direction;
    std::string m = given;
    m += " needs ";
    m += missing;
    m += ": the wind rasters come as a pair (both or neither)";
    return core::ParamVerdict{{given}, m};
  }
  if (f.wind_speed.empty() || f.wind_schedule.empty()) return std::nullopt;
  return core::ParamVerdict{{speed, direction, "fire.wind_schedule"},
                            "fire.wind_schedule cannot be combined with the wind rasters fire.landscape.wind_speed "
                            "and fire.landscape.wind_direction: a gridded wind is constant in time; give one or the "
                            "other"};
}

}  // namespace

const core::ParamTable<IgnitionSpec>& IgnitionParamTable() {
  static const core::ParamTable<IgnitionSpec> table = [] {
    using core::Closed;
    using I = IgnitionSpec;
    core::ParamTable<I> t;
    t.Real("x_m", &I::x_m, "m", core::kAnyFinite, "ignition point x (inside the AOI)").Required();
    t.Real("y_m", &I::y_m, "m", core::kAnyFinite, "ignition point y (inside the AOI)").Required();
    t.Real("line_length_m", &I::line_length_m, "m", Closed(0, 1e5),
           "0: a point; else a line of this length from (x_m, y_m), its far end inside the AOI too");
    t.Real("line_direction_deg", &I::line_direction_rad, "deg", core::kAnyFinite,
           "the line's direction from (x_m, y_m), counter-clockwise from +x (east)")
        .Wrapped(kDegPerTurn)
        .Scaled(kRadPerDeg);
    t.Real("time_s", &I::time_s, "s", Closed(0, kMaxTime_s), "when it ignites");
    return t;
  }();
  return table;
}

const core::ParamTable<WindPeriod>& WindPeriodParamTable() {
  static const core::ParamTable<WindPeriod> table = [] {
    using core::Closed;
    using W = WindPeriod;
    core::ParamTable<W> t;
    t.Real("start_s", &W::start_s, "s", Closed(0, kMaxTime_s), "this wind blows from this time on").Required();
    t.Real("speed_mps", &W::speed_mps, "m/s", Closed(0, 30), "wind 20 ft (6.1 m) above the vegetation").Required();
    t.Real("direction_deg", &W::direction_rad, "deg", core::kAnyFinite,
           "direction it blows *towards*, counter-clockwise from +x (east)")
        .Wrapped(kDegPerTurn)
        .Scaled(kRadPerDeg)
        .Required();
    return t;
  }();
  return table;
}

const core::ParamTable<FuelMoisturePct>& FuelMoistureParamTable() {
  static const core::ParamTable<FuelMoisturePct> table = [] {
    using core::Closed;
    using M = FuelMoisturePct;
    core::ParamTable<M> t("fire.moisture");
    t.Real("dead_1h_pct", &M::dead_1h, "%", Closed(1, 60), "1-h dead fuel moisture");
    t.Real("dead_10h_pct", &M::dead_10h, "%", Closed(1, 60), "10-h dead fuel moisture");
    t.Real("dead_100h_pct", &M::dead_100h, "%", Closed(1, 60), "100-h dead fuel moisture");
    t.Real("live_herb_pct", &M::live_herb, "%", Closed(30, 300),
           "live herbaceous fuel moisture (dynamic fuel models cure below 120 %)");
    t.Real("live_woody_pct", &M::live_woody, "%", Closed(30, 300), "live woody fuel moisture");
    return t;
  }();
  return table;
}

const core::ParamTable<FarsiteParams>& FarsiteParamTable() {
  static const core::ParamTable<FarsiteParams> table = [] {
    using core::Closed, core::OpenClosed;
    using F = FarsiteParams;
    core::ParamTable<F> t("fire.landscape");
    t.Text("elevation", &F::elevation, "raster of elevation [m] (fire.model farsite; docs/landscapes.md)")
        .RangeText(kRasterFile)
        .Optional();
    t.Text("fuel", &F::fuel, "raster of fuel model numbers on the elevation's grid (fire.model farsite)")
        .RangeText(kRasterFile)
        .Optional();
    t.Text("canopy_cover", &F::canopy_cover, "raster of canopy cover [%] on the elevation's grid; none: no canopy")
        .RangeText(kRasterFile)
        .Optional();
    t.Text("wind_speed", &F::wind_speed,
           "raster of the 20-ft wind speed [m/s] in [0, 30] (WindNinja's *_vel.asc); with wind_direction it replaces "
           "fire.wind_* for the fire (docs/landscapes.md)")
        .RangeText(kRasterFile)
        .Optional();
    t.Text("wind_direction", &F::wind_direction,
           "raster of the direction the 20-ft wind blows *from* [deg], clockwise from north (WindNinja's *_ang.asc), "
           "on wind_speed's grid")
        .RangeText(kRasterFile)
        .Optional();
    t.InSection("fire");
    t.Text("fuels", &F::fuels, "fuel catalogue: a name in models/fuels/ or a YAML file (fire.model farsite)")
        .RangeText("catalogue name or file");
    t.Embed(FuelMoistureParamTable(), &F::moisture);
    t.InSection("fire");
    t.Real("wind_adjustment_factor", &F::wind_adjustment_factor, "-", OpenClosed(0, 1),
           "midflame wind over the 20-ft wind; not given: per cell from the fuel bed depth and canopy cover")
        .Optional();
    t.Real("canopy_height_m", &F::canopy_height_m, "m", OpenClosed(0, 100),
           "with fire.landscape.canopy_cover: the canopy's height, for the sheltered wind adjustment factor");
    t.Real("crown_ratio", &F::crown_ratio, "-", OpenClosed(0, 1),
           "with fire.landscape.canopy_cover: crown length over tree height (crown fill = cover x ratio / 3)");
    t.Choice("wind_limit", &F::wind_limit, {"false", "true"},
             "Rothermel's effective wind speed limit (off: Andrews et al. 2013)");
    t.Real("perimeter_resolution_m", &F::perimeter_resolution_m, "m", Closed(0.5, 1000),
           "largest spacing of the perimeter's vertices")
        .Note("at least twice `distance_resolution_m`");
    t.Real("distance_resolution_m", &F::distance_resolution_m, "m", Closed(0.1, 500),
           "farthest a vertex moves in one sub-step (the adaptive time step)")
        .Note("at most half `perimeter_resolution_m`");
    t.Real("max_time_step_s", &F::max_time_step_s, "s", Closed(0.1, 3600), "longest sub-step of the perimeter");
    t.Choice("coverage_weight", &F::coverage_weight, {"intensity", "uniform"},
             "what a boundary cell weighs in coverage: the fireline intensity where the front crossed it, or 1");
    t.Custom("ignitions", "-", "list of 1 to 1000 maps", "ignition points and lines (fire.model farsite)",
             [](const F& f) {
               return f.ignitions.empty() ? std::string("a point at fire.ignition_center_m")
                                          : std::to_string(f.ignitions.size()) + " ignitions";
             },
             [](const F& f) { return ListRanges(f.ignitions, IgnitionParamTable(), "fire.ignitions", kMaxIgnitions); });
    t.DocRows(IgnitionParamTable(), "fire.ignitions[i]");
    t.Custom("wind_schedule", "-", "list of 1 to 10000 maps, start_s ascending",
             "the wind from given times on (fire.model farsite); before the first, fire.wind_*; not with the wind rasters",
             [](const F& f) {
               return f.wind_schedule.empty() ? std::string("none (fire.wind_* all along)")
                                              : std::to_string(f.wind_schedule.size()) + " periods";
             },
             ScheduleOrder);
    t.DocRows(WindPeriodParamTable(), "fire.wind_schedule[i]");
    t.AddCheck(ResolutionOrder);
    t.AddCheck(WindRasters);
    return t;
  }();
  return table;
}

}  // namespace firetrack::fire
