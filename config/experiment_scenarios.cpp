#include "config/config_reader.hpp"
#include "config/experiment_config.hpp"

namespace firetrack::config {

sim::Scenario ReadExperimentScenario(const std::string& name_or_path, const ExperimentConfig& e) {
  sim::Scenario s = ReadScenario(name_or_path);
  s.fleet.uav_count = e.uav_count;
  s.steps = e.steps;
  s.dt_s = e.dt_s;
  if (const auto field_mode = ExperimentFieldMode(e)) s.control.field_mode = *field_mode;
  return s;
}

std::optional<control::FieldMode> ExperimentFieldMode(const ExperimentConfig& e) {
  switch (e.field_mode) {
    case ExperimentConfig::FieldMode::kPaper: return control::FieldMode::kPaper;
    case ExperimentConfig::FieldMode::kSmooth: return control::FieldMode::kSmooth;
    case ExperimentConfig::FieldMode::kScenario: break;
  }
  return std::nullopt;
}

}  // namespace firetrack::config
