#include "config/evolution_settings.hpp"

#include <string>

#include "config/config_reader.hpp"
#include "config/experiment_schema.hpp"
#include "core/fingerprint.hpp"
#include "core/param_table.hpp"

namespace firetrack::config {

optimizer::EvolutionSettings EvolutionSettingsOf(const ExperimentConfig& e) {
  optimizer::EvolutionSettings s;
  const OptimizerSection& o = e.optimizer;
  s.nsga2 = o.nsga2;
  s.generations = o.generations;
  for (const std::string& g : o.initial_gains) s.initial.push_back(ReadGains(g));
  s.initial_names = o.initial_gains;
  // The field-scaled warm starts follow, named NAME*SCALE in the fingerprint (docs/optimizer.md).
  for (std::size_t i = 0; i < o.initial_gains.size(); ++i) {
    for (const double scale : o.initial_field_scales) {
      s.initial.push_back(ScaleField(s.initial[i], scale));
      s.initial_names.push_back(o.initial_gains[i] + "*" + core::FormatNumber(scale));
    }
  }
  core::Fingerprint problem("experiment");
  problem.Add("name", e.name);
  for (const std::string& name : e.train_scenarios) problem.Add("train", name);
  problem.Add("uavs", e.uav_count).Add("steps", e.steps).Add("dt", e.dt_s);
  problem.Add("dynamics", sim::DynamicsName(e.dynamics)).Add("energy", sim::EnergyModelName(e.energy));
  if (const auto field_mode = ExperimentFieldMode(e)) problem.Add("field_mode", sim::FieldModeName(*field_mode));
  // Rigid-body runs score a crashed UAV's unspent energy as spent.
  if (e.dynamics == sim::Dynamics::kRigidBody) problem.Add("crashed_energy", "spent");
  s.problem = problem.text();
  return s;
}

}  // namespace firetrack::config
