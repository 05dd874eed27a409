#include "config/evolution_settings.hpp"

#include <sstream>
#include <string>

#include "config/config_reader.hpp"
#include "config/experiment_schema.hpp"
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
  std::ostringstream problem;
  problem.precision(17);
  problem << "experiment=" << e.name << ";train=";
  for (const std::string& name : e.train_scenarios) problem << name << ",";
  problem << ";uavs=" << e.uav_count << ";steps=" << e.steps << ";dt=" << e.dt_s;
  // Kinematic, idealised runs keep the fingerprint they always had; other flights are named.
  if (e.dynamics != sim::Dynamics::kKinematic || e.energy != sim::EnergyModel::kIdealised) {
    problem << ";dynamics=" << sim::DynamicsName(e.dynamics) << ";energy=" << sim::EnergyModelName(e.energy);
  }
  // Likewise the field mode, when the experiment sets one; rigid-body runs now score a
  // crashed UAV's unspent energy as spent, which an older checkpoint did not.
  if (const auto field_mode = ExperimentFieldMode(e)) problem << ";field_mode=" << sim::FieldModeName(*field_mode);
  if (e.dynamics == sim::Dynamics::kRigidBody) problem << ";crashed_energy=spent";
  s.problem = problem.str();
  return s;
}

}  // namespace firetrack::config
