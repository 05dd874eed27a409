#pragma once
// Parameter paths: a scenario's or an airframe's numbers by their YAML key path, relative to
// the file: "fire.wind_speed_mps", "fleet.uav_count", "control.boundary_target" (a choice:
// the value is the choice's index), "body.mass_kg", "controller.rate_p[0]" (an element of
// a list of numbers). Values are in the key's unit (degrees for *_deg keys); the struct
// holds them exactly as the reader would have stored them. Integers (a seed included) are
// doubles here, exact up to 2^53. The schemas behind them:
// sim::ScenarioSchema, sim::AirframeSchema (docs/configuration.md).
//
// Unknown paths, keys that are not numbers (names, lists with their own reader) and values
// outside the key's range throw std::invalid_argument naming the path, the range and the
// value. Setting one value checks that key alone; ScenarioVerdict / AirframeVerdict check
// the checks between keys.

#include <string>
#include <string_view>

#include "core/param_table.hpp"
#include "sim/airframe.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

double ScenarioValue(const Scenario& scenario, std::string_view path);
void SetScenarioValue(Scenario& scenario, std::string_view path, double value);
/// The key's unit, range (in that unit), meaning, kind, choices.
core::ParamKeyInfo ScenarioKeyInfo(std::string_view path);

/// A choice key's value by name ("nearest", "centroid" for "control.boundary_target"), and
/// the index a name stands for. Throws std::invalid_argument for a key that is no choice or
/// a name it does not list (the message lists them).
std::string ScenarioChoice(const Scenario& scenario, std::string_view path);
void SetScenarioChoice(Scenario& scenario, std::string_view path, std::string_view name);
double ScenarioChoiceIndex(std::string_view path, std::string_view name);

double AirframeValue(const Airframe& airframe, std::string_view path);
/// Sets one airframe value, then recomputes what derives from it: with body.dry_mass_kg
/// given, the take-off mass body.mass_kg follows every change of the dry mass or the pack
/// (battery.capacity_ah, battery.specific_energy_wh_per_kg, ...; sim::ResolvePackMass), and
/// body.mass_kg itself is refused (AirframePathProblem).
void SetAirframeValue(Airframe& airframe, std::string_view path, double value);
core::ParamKeyInfo AirframeKeyInfo(std::string_view path);
/// Why SetAirframeValue refuses `path` on this airframe whatever the value ("" when it does
/// not): body.mass_kg while body.dry_mass_kg is given.
std::string AirframePathProblem(const Airframe& airframe, std::string_view path);

}  // namespace firetrack::sim
