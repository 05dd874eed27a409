#pragma once
// The energy side of a run (docs/design.md section 9): the paper's per-step rule, always applied to
// the flown path, and under physical energy the batteries, which then pay. The ledger keeps
// what each UAV has left and has drawn, lands a UAV whose energy runs out, and records the
// fleet's energy and power per step.

#include <span>
#include <vector>

#include "core/uav_state.hpp"
#include "energy/idealised_energy_params.hpp"
#include "sim/metrics.hpp"
#include "sim/physical_energy.hpp"

namespace firetrack::sim {

/// Per step, summed over the fleet (energy.png): the energy left as the run's model counts
/// it, the same under the paper's per-step rule applied to the same path, and the mean power
/// drawn over the step under each.
struct FleetEnergySeries {
  std::vector<double> energy_j;            // [J]
  std::vector<double> energy_idealised_j;  // [J]
  std::vector<double> power_w;             // [W]
  std::vector<double> power_idealised_w;   // [W]
};

class EnergyLedger {
 public:
  /// `uav_count` UAVs, full; physical energy pays when `physical` is not null (it must have
  /// one battery per UAV). `steps` sizes the series. Throws std::invalid_argument for a
  /// physical model of another fleet size.
  EnergyLedger(const energy::IdealisedEnergyParams& params, int uav_count, PhysicalEnergy* physical, int steps);

  /// Energy a UAV starts with under the run's model [J].
  double initial_energy_j() const { return initial_j_; }

  /// Pays for one step of dt_s. `was_live[i]`: UAV i was live at the step's start; `dp_W[i]`:
  /// its motion over the step [m]; `uavs` as the dynamics left them (a UAV that crashed in
  /// the step is not charged by the rule). Sets each UAV's energy_j; a UAV whose energy ran
  /// out lands below where it is and counts as crashed, cause kEnergy.
  void PayStep(double dt_s, std::span<const char> was_live, std::span<const core::Vec3> dp_W,
               std::span<core::UavState> uavs);

  /// UAV i's energy left under the paper's per-step rule [J] (the run's own under idealised energy).
  double idealised_energy_j(int i) const { return ideal_j_[i]; }
  /// UAV i's mean power over the last step [W] (0 once it has stopped).
  double step_power_w(int i) const { return step_power_w_[i]; }
  /// UAV i's state of charge: the battery's, or under the rule energy left / initial [-].
  double soc(int i) const;
  /// UAV i's battery terminal voltage [V]; NaN under idealised energy.
  double voltage_v(int i) const;

  /// Writes the energy fields of `m` (RE under both models, mean power, and the unsteady
  /// power from the steady_power_w MetricsAccumulator::Finish left) and of its per-UAV
  /// summaries, which must exist, from the finished run's `uavs`.
  void Finish(std::span<const core::UavState> uavs, RunMetrics& m) const;

  const FleetEnergySeries& series() const { return series_; }
  FleetEnergySeries TakeSeries() { return std::move(series_); }

 private:
  energy::IdealisedEnergyParams params_;
  PhysicalEnergy* physical_;
  double initial_j_ = 0.0;
  std::vector<double> ideal_j_;       // per UAV: energy left under the rule [J]
  std::vector<double> power_sum_w_;   // per UAV: sum of its step powers [W]
  std::vector<int> paid_steps_;       // per UAV: steps it was paid for
  std::vector<double> step_power_w_;  // per UAV: the last step's power [W]
  std::vector<energy::BatteryEmptyCause> empty_cause_;  // per UAV: why its battery emptied
  FleetEnergySeries series_;
};

}  // namespace firetrack::sim
