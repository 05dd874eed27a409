#include "sim/energy_ledger.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "energy/idealised_energy.hpp"

namespace firetrack::sim {

EnergyLedger::EnergyLedger(const energy::IdealisedEnergyParams& params, int uav_count, PhysicalEnergy* physical,
                           int steps)
    : params_(params), physical_(physical) {
  if (physical != nullptr && physical->uav_count() != uav_count) {
    throw std::invalid_argument("EnergyLedger: physical energy for " + std::to_string(physical->uav_count()) +
                                " UAVs, the run has " + std::to_string(uav_count));
  }
  initial_j_ = physical != nullptr ? physical->initial_energy_j() : params.initial_energy_j;
  ideal_j_.assign(uav_count, params.initial_energy_j);
  power_sum_w_.assign(uav_count, 0.0);
  paid_steps_.assign(uav_count, 0);
  step_power_w_.assign(uav_count, 0.0);
  empty_cause_.assign(uav_count, energy::BatteryEmptyCause::kNone);
  for (std::vector<double>* v : {&series_.energy_j, &series_.energy_idealised_j, &series_.power_w,
                                 &series_.power_idealised_w}) {
    v->reserve(steps);
  }
}

void EnergyLedger::PayStep(double dt_s, std::span<const char> was_live, std::span<const core::Vec3> dp_W,
                           std::span<core::UavState> uavs) {
  // The batteries pay for the physics steps flown, a crash within the step included.
  const std::vector<energy::BatteryStepResult>* battery = physical_ != nullptr ? &physical_->FinishStep(dt_s) : nullptr;
  double fleet_energy = 0.0, fleet_ideal = 0.0, fleet_power = 0.0, fleet_power_ideal = 0.0;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    core::UavState& u = uavs[i];
    double power_w = 0.0;
    if (was_live[i]) {
      const bool crashed_in_flight = u.crashed;  // by the dynamics, during this step
      const double ideal_step_j = crashed_in_flight ? 0.0 : energy::StepEnergy_j(params_, dp_W[i]);
      ideal_j_[i] = std::max(0.0, ideal_j_[i] - ideal_step_j);
      fleet_power_ideal += ideal_step_j / dt_s;
      bool empty = false;
      if (physical_ != nullptr) {
        u.energy_j = physical_->stored_energy_j(static_cast<int>(i));
        power_w = physical_->step_power_w(static_cast<int>(i));
        empty = (*battery)[i].became_empty;
        if (empty) empty_cause_[i] = (*battery)[i].cause;
      } else {
        u.energy_j = ideal_j_[i];
        power_w = ideal_step_j / dt_s;
        empty = !crashed_in_flight && ideal_j_[i] <= 0.0;
      }
      power_sum_w_[i] += power_w;
      ++paid_steps_[i];
      if (empty && !u.crashed) {
        // Out of energy: it lands below where it is and takes no further part.
        u.crashed = true;
        u.crash_cause = core::CrashCause::kEnergy;
        u.p_WB.z() = 0.0;
        u.v_WB.setZero();
      }
    }
    step_power_w_[i] = power_w;
    fleet_energy += u.energy_j;
    fleet_ideal += ideal_j_[i];
    fleet_power += power_w;
  }
  series_.energy_j.push_back(fleet_energy);
  series_.energy_idealised_j.push_back(fleet_ideal);
  series_.power_w.push_back(fleet_power);
  series_.power_idealised_w.push_back(fleet_power_ideal);
}

double EnergyLedger::soc(int i) const {
  if (physical_ != nullptr) return physical_->soc(i);
  return params_.initial_energy_j > 0.0 ? ideal_j_[i] / params_.initial_energy_j : 0.0;
}

double EnergyLedger::voltage_v(int i) const {
  return physical_ != nullptr ? physical_->terminal_voltage_v(i) : std::numeric_limits<double>::quiet_NaN();
}

void EnergyLedger::Finish(std::span<const core::UavState> uavs, RunMetrics& m) const {
  const int n = static_cast<int>(uavs.size());
  double remaining = 0.0, uncrashed = 0.0, initial = 0.0, ideal_remaining = 0.0, power_sum = 0.0;
  long power_samples = 0;
  for (int i = 0; i < n; ++i) {
    UavSummary& s = m.per_uav[i];
    ideal_remaining += ideal_j_[i];
    s.mean_power_w = paid_steps_[i] > 0 ? power_sum_w_[i] / paid_steps_[i] : 0.0;
    s.unsteady_power_w = s.mean_power_w - s.steady_power_w;  // NaN when steady power was not measured
    power_sum += power_sum_w_[i];
    power_samples += paid_steps_[i];
    if (physical_ != nullptr) {
      s.soc_final = physical_->soc(i);
      s.battery_losses_j = physical_->losses_j(i);
      s.battery_empty_cause = empty_cause_[i];
    }
    s.energy_initial_j = initial_j_;
    s.energy_remaining_j = uavs[i].energy_j;
    remaining += uavs[i].energy_j;
    uncrashed += uavs[i].crashed ? 0.0 : uavs[i].energy_j;
    initial += initial_j_;
  }
  m.energy_remaining = initial > 0.0 ? remaining / initial : 0.0;
  m.energy_remaining_uncrashed = initial > 0.0 ? uncrashed / initial : 0.0;
  m.energy_remaining_idealised =
      params_.initial_energy_j > 0.0 && n > 0 ? ideal_remaining / (params_.initial_energy_j * n) : 0.0;
  m.energy_remaining_physical =
      physical_ != nullptr ? m.energy_remaining : std::numeric_limits<double>::quiet_NaN();
  m.mean_power_w = power_samples > 0 ? power_sum / static_cast<double>(power_samples) : 0.0;
  m.unsteady_power_w = m.mean_power_w - m.steady_power_w;  // the same UAV-steps; NaN without a curve
}

}  // namespace firetrack::sim
