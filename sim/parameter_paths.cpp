#include "sim/parameter_paths.hpp"

#include <stdexcept>

namespace firetrack::sim {

double ScenarioValue(const Scenario& scenario, std::string_view path) {
  return ScenarioSchema().Get(scenario, path);
}

void SetScenarioValue(Scenario& scenario, std::string_view path, double value) {
  ScenarioSchema().Set(scenario, path, value);
}

core::ParamKeyInfo ScenarioKeyInfo(std::string_view path) { return ScenarioSchema().Info(path); }

namespace {

core::ParamKeyInfo ChoiceInfo(std::string_view path) {
  core::ParamKeyInfo info = ScenarioKeyInfo(path);
  if (info.kind != core::ParamKind::kChoice) {
    throw std::invalid_argument(std::string(path) + " is not a choice key");
  }
  return info;
}

}  // namespace

std::string ScenarioChoice(const Scenario& scenario, std::string_view path) {
  return ChoiceInfo(path).choices.at(static_cast<std::size_t>(ScenarioValue(scenario, path)));
}

double ScenarioChoiceIndex(std::string_view path, std::string_view name) {
  const core::ParamKeyInfo info = ChoiceInfo(path);
  for (std::size_t i = 0; i < info.choices.size(); ++i) {
    if (info.choices[i] == name) return static_cast<double>(i);
  }
  throw std::invalid_argument(std::string(path) + " must be one of " + core::FormatList(info.choices) + ", got '" +
                              std::string(name) + "'");
}

void SetScenarioChoice(Scenario& scenario, std::string_view path, std::string_view name) {
  SetScenarioValue(scenario, path, ScenarioChoiceIndex(path, name));
}

double AirframeValue(const Airframe& airframe, std::string_view path) {
  return AirframeSchema().Get(airframe, path);
}

void SetAirframeValue(Airframe& airframe, std::string_view path, double value) {
  AirframeSchema().Set(airframe, path, value);
}

core::ParamKeyInfo AirframeKeyInfo(std::string_view path) { return AirframeSchema().Info(path); }

std::string AirframePathProblem(const Airframe& airframe, std::string_view path) {
  return AirframeSchema().Superseded(airframe, path);
}

}  // namespace firetrack::sim
