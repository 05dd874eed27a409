#include "sim/physical_energy.hpp"

#include <stdexcept>
#include <string>

namespace firetrack::sim {

PhysicalEnergy::PhysicalEnergy(const Airframe& airframe, const core::Vec3& wind_W, int uav_count)
    : battery_params_(airframe.battery), wind_W_(wind_W) {
  if (uav_count < 0) throw std::invalid_argument("PhysicalEnergy: uav_count must be >= 0");
  energy::ValidateBatteryParams(battery_params_);
  rotors_.reserve(uav_count);
  batteries_.reserve(uav_count);
  for (int i = 0; i < uav_count; ++i) {
    rotors_.emplace_back(airframe.power, airframe.physics);
    batteries_.emplace_back(battery_params_);
  }
  step_energy_j_.assign(uav_count, 0.0);
  step_power_w_.assign(uav_count, 0.0);
  initial_energy_j_ = energy::StoredEnergy_J(battery_params_, battery_params_.initial_soc);
}

void PhysicalEnergy::OnPhysicsStep(int uav, const core::RigidBodyState& state, double h_s) {
  step_energy_j_[uav] += rotors_[uav].Update_W(state, wind_W_) * h_s;
}

energy::BatteryModel::StepResult PhysicalEnergy::FinishStep(int uav, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("PhysicalEnergy: dt_s must be > 0, got " + std::to_string(dt_s));
  const double power_w = step_energy_j_[uav] / dt_s;
  step_energy_j_[uav] = 0.0;
  step_power_w_[uav] = power_w;
  return batteries_[uav].Advance(power_w, dt_s);
}

double PhysicalEnergy::stored_energy_j(int uav) const {
  return energy::StoredEnergy_J(battery_params_, batteries_[uav].soc());
}

}  // namespace firetrack::sim
