#include "io/config_reader.hpp"
#include "io/experiment_config.hpp"

namespace firetrack::io {

sim::Scenario ReadExperimentScenario(const std::string& name_or_path, const ExperimentConfig& e, int uav_count,
                                     int steps) {
  sim::Scenario s = ReadScenario(name_or_path);
  s.fleet.uav_count = uav_count > 0 ? uav_count : e.uav_count;
  s.steps = steps > 0 ? steps : e.steps;
  s.dt_s = e.dt_s;
  if (e.field_mode == ExperimentConfig::FieldMode::kPaper) s.control.field_mode = control::FieldMode::kPaper;
  if (e.field_mode == ExperimentConfig::FieldMode::kSmooth) s.control.field_mode = control::FieldMode::kSmooth;
  return s;
}

}  // namespace firetrack::io
