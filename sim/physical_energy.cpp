#include "sim/physical_energy.hpp"

#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::sim {

PhysicalEnergy::PhysicalEnergy(const Airframe& airframe, int uav_count, int sample_every)
    : batteries_(airframe.battery, uav_count),
      sample_every_(sample_every) {
  if (sample_every < 1) {
    throw std::invalid_argument("PhysicalEnergy: sample_every must be >= 1, got " + std::to_string(sample_every));
  }
  rotors_.reserve(uav_count);
  for (int i = 0; i < uav_count; ++i) rotors_.emplace_back(airframe.power, airframe.physics);
  step_energy_j_.assign(uav_count, 0.0);
  step_power_w_.assign(uav_count, 0.0);
  sample_w_.assign(uav_count, 0.0);
  steps_to_sample_.assign(uav_count, 0);
  initial_energy_j_ = energy::StoredEnergy_j(batteries_.params(), batteries_.params().initial_soc);
}

void PhysicalEnergy::OnPhysicsStep(int uav, const core::RigidBodyState& state, const core::Vec3& wind_W,
                                   double h_s) {
  if (steps_to_sample_[uav] == 0) {
    sample_w_[uav] = rotors_[uav].Update_w(state, wind_W);
    steps_to_sample_[uav] = sample_every_;
  }
  --steps_to_sample_[uav];
  step_energy_j_[uav] += sample_w_[uav] * h_s;
}

const std::vector<energy::BatteryStepResult>& PhysicalEnergy::FinishStep(double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("PhysicalEnergy: dt_s must be > 0, got " + core::FormatNumber(dt_s));
  for (std::size_t i = 0; i < step_energy_j_.size(); ++i) {
    step_power_w_[i] = step_energy_j_[i] / dt_s;
    step_energy_j_[i] = 0.0;
  }
  return batteries_.Advance(step_power_w_, dt_s);
}

double PhysicalEnergy::stored_energy_j(int uav) const {
  return energy::StoredEnergy_j(batteries_.params(), batteries_.state(uav).soc);
}

}  // namespace firetrack::sim
