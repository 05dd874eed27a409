#pragma once
// Physical energy of a rigid-body fleet (docs/design.md section 9): the rotor power model watches
// every physics step of every UAV, and at the end of each high-level step the mean
// electrical power over it is fed to that UAV's battery.

#include <vector>

#include "core/physics_observer.hpp"
#include "core/types.hpp"
#include "energy/battery_model.hpp"
#include "energy/rotor_power.hpp"
#include "sim/airframe.hpp"

namespace firetrack::sim {

class PhysicalEnergy final : public core::PhysicsObserver {
 public:
  /// One rotor power model and one full battery per UAV. The rotor power model is evaluated
  /// (in the air velocity the fleet reports) on the first of every `sample_every` physics
  /// steps of a UAV and its value held for the others (1: every step). Throws
  /// std::invalid_argument on a bad parameter.
  PhysicalEnergy(const Airframe& airframe, int uav_count, int sample_every = 1);

  /// Adds the step's electrical power (the latest sample) x h_s to UAV `uav`'s energy of
  /// the current step.
  void OnPhysicsStep(int uav, const core::RigidBodyState& state, const core::Vec3& wind_W, double h_s) override;

  /// Ends a high-level step of dt_s for every UAV: the energy each one's rotors and avionics
  /// drew in the physics steps since the last call, divided by dt_s, is the constant power
  /// its battery delivers over dt_s (one CVODE integration for the whole fleet). An empty
  /// battery delivers nothing more; a crashed UAV draws nothing. Returns what the step did
  /// to each battery.
  const std::vector<energy::BatteryStepResult>& FinishStep(double dt_s);

  int uav_count() const { return batteries_.size(); }
  /// Mean electrical power of UAV `uav` over its last finished step [W].
  double step_power_w(int uav) const { return step_power_w_[uav]; }
  double soc(int uav) const { return batteries_.state(uav).soc; }
  /// Terminal voltage at the end of the last finished step [V] (the OCV before the first).
  double terminal_voltage_v(int uav) const { return batteries_.state(uav).terminal_voltage_v; }
  /// Energy left in UAV `uav`'s battery: StoredEnergy_j at its SoC [J].
  double stored_energy_j(int uav) const;
  /// Energy a full battery of this airframe stores at its initial SoC [J].
  double initial_energy_j() const { return initial_energy_j_; }
  /// Resistive losses of UAV `uav`'s battery so far [J].
  double losses_j(int uav) const { return batteries_.state(uav).e_loss_j; }
  /// The rotor power model of UAV `uav` (its last samples, for diagnostics).
  const energy::RotorPowerModel& rotor_power(int uav) const { return rotors_[uav]; }

 private:
  std::vector<energy::RotorPowerModel> rotors_;
  energy::BatteryBank batteries_;
  std::vector<double> step_energy_j_;  // drawn since the last FinishStep [J]
  std::vector<double> step_power_w_;   // mean power of the last finished step [W]
  std::vector<double> sample_w_;       // the latest rotor power sample [W]
  std::vector<int> steps_to_sample_;   // physics steps until the next sample (0: this one)
  int sample_every_ = 1;
  double initial_energy_j_ = 0.0;
};

}  // namespace firetrack::sim
