#include "sim/parameter_paths.hpp"

namespace firetrack::sim {

double ScenarioValue(const Scenario& scenario, std::string_view path) {
  return ScenarioSchema().Get(scenario, path);
}

void SetScenarioValue(Scenario& scenario, std::string_view path, double value) {
  ScenarioSchema().Set(scenario, path, value);
}

core::ParamKeyInfo ScenarioKeyInfo(std::string_view path) { return ScenarioSchema().Info(path); }

double AirframeValue(const Airframe& airframe, std::string_view path) {
  return AirframeSchema().Get(airframe, path);
}

void SetAirframeValue(Airframe& airframe, std::string_view path, double value) {
  AirframeSchema().Set(airframe, path, value);
}

core::ParamKeyInfo AirframeKeyInfo(std::string_view path) { return AirframeSchema().Info(path); }

}  // namespace firetrack::sim
