#include "sim/airframe.hpp"

#include <algorithm>
#include <array>
#include <utility>

#include "core/param_table.hpp"
#include "sim/pack_mass.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::sim {
namespace {

// calibration.free's names before they were key paths: hints for old files.
constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kOldCalibrationNames{{
    {"mass_kg", "body.mass_kg"},
    {"rotor_radius_m", "rotors.radius_m"},
    {"drag_area_side_m2", "body.drag_area_side_m2"},
    {"climb_rate_mps", "calibration.climb_rate_mps"},
}};

core::Verdict ClimbWithinTheAscentLimit(const Airframe& a) {
  if (a.calibration.climb_rate_mps <= a.controller.max_ascent_rate_mps) return std::nullopt;
  return core::ParamVerdict{{"calibration.climb_rate_mps", "controller.max_ascent_rate_mps"},
                            "need calibration.climb_rate_mps <= controller.max_ascent_rate_mps, got " +
                                core::FormatNumber(a.calibration.climb_rate_mps) + " and " +
                                core::FormatNumber(a.controller.max_ascent_rate_mps)};
}

core::Verdict FreeParameters(const Airframe& a) {
  const std::vector<std::string>& free = a.calibration.free;
  if (free.size() > static_cast<std::size_t>(kCalibrationRegimes)) {
    return core::ParamVerdict{{"calibration.free"}, "calibration.free may list at most " +
                                                        std::to_string(kCalibrationRegimes) + " keys, got " +
                                                        std::to_string(free.size())};
  }
  for (std::size_t j = 0; j < free.size(); ++j) {
    if (const std::string problem = CalibrationParameterProblem(free[j]); !problem.empty()) {
      return core::ParamVerdict{{"calibration.free"}, "calibration.free[" + std::to_string(j) + "]: " + problem};
    }
    if (std::find(free.begin(), free.begin() + static_cast<std::ptrdiff_t>(j), free[j]) !=
        free.begin() + static_cast<std::ptrdiff_t>(j)) {
      return core::ParamVerdict{{"calibration.free"}, "calibration.free lists '" + free[j] + "' twice"};
    }
  }
  return std::nullopt;
}

}  // namespace

const core::ParamTable<CalibrationSettings>& CalibrationParamTable() {
  static const core::ParamTable<CalibrationSettings> table = [] {
    using core::Closed;
    using C = CalibrationSettings;
    core::ParamTable<C> t("calibration");
    t.Real("hover_target_w", &C::hover_target_w, "W", Closed(1, 1e5),
           "target of the hover regime (paper Table I, per 1 s step)");
    t.Real("climb_target_w", &C::climb_target_w, "W", Closed(1, 1e5), "target of the climb regime");
    t.Real("level_target_w", &C::level_target_w, "W", Closed(1, 1e5), "target of the level-flight regime");
    t.Real("climb_rate_mps", &C::climb_rate_mps, "m/s", Closed(0.1, 10),
           "climb rate of the climb regime; calibrated")
        .Note("at most `controller.max_ascent_rate_mps`");
    t.Real("level_speed_mps", &C::level_speed_mps, "m/s", Closed(0.1, 30), "speed of the level-flight regime");
    t.Custom("free", "-",
             "list of distinct real-valued airframe key paths, at most " + std::to_string(kCalibrationRegimes),
             "the keys `firetrack calibrate` fits, each kept inside its range and the checks between keys",
             [](const C& c) { return core::FormatList(c.free); });
    return t;
  }();
  return table;
}

const core::ParamTable<Airframe>& AirframeSchema() {
  static const core::ParamTable<Airframe> table = [] {
    core::ParamTable<Airframe> t;
    t.Text("name", &Airframe::name, "label used in outputs (`airframe` in metrics.json)").Required();
    t.IgnoredText("description", "free text, not used by the program");
    // The take-off mass of a dry mass and a pack is derived, and checked before the checks
    // that weigh the airframe (sim/pack_mass.hpp).
    t.Derive(ResolvePackMass);
    t.AddCheck(PackMassVerdict);
    t.Embed(core::AirframeParamTable(), &Airframe::physics);
    t.Embed(control::CascadeParamTable(), &Airframe::controller);
    t.Embed(energy::RotorPowerParamTable(), &Airframe::power);
    t.Embed(energy::BatteryParamTable(), &Airframe::battery);
    t.Embed(CalibrationParamTable(), &Airframe::calibration);
    t.AddCheck([](const Airframe& a) { return control::CascadeParamsVerdict(a.controller, a.physics); });
    t.AddCheck(ClimbWithinTheAscentLimit);
    t.AddCheck(FreeParameters);
    return t;
  }();
  return table;
}

core::Verdict AirframeVerdict(const Airframe& airframe) { return AirframeSchema().CheckAll(airframe); }

std::string CalibrationParameterProblem(std::string_view name) {
  for (const auto& [from, to] : kOldCalibrationNames) {
    if (name != from) continue;
    std::string hint = "'";
    hint += from;
    hint += "' is now '";
    hint += to;
    hint += "'";
    return hint;
  }
  const auto* entry = AirframeSchema().Find(name);
  if (entry == nullptr) {
    return "unknown calibration parameter '" + std::string(name) +
           "': calibration.free lists airframe key paths such as body.mass_kg";
  }
  if (entry->kind != core::ParamKind::kReal) {
    return "calibration parameter '" + std::string(name) + "' is not a real-valued key";
  }
  return "";
}

}  // namespace firetrack::sim
