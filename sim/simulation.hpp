#pragma once
// The co-simulation loop (paper Algorithm 2, DESIGN section 3).

#include <functional>
#include <vector>

#include "core/gains.hpp"
#include "core/uav_state.hpp"
#include "dynamics/fleet_model.hpp"
#include "fire/fire_history.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

class PhysicalEnergy;

struct RunOptions {
  bool record_trajectory = false;  // keep every UAV's state after every step
  bool record_tracks = false;      // keep every UAV's horizontal path (start included)
  std::function<void(int)> progress = {};  // if set, called with k + 1 after each step k
};

/// One row of trajectory.csv: a UAV's state at the end of a step.
struct TrajectorySample {
  int step;
  int uav;
  core::Vec3 p_WB;
  core::Vec3 v_WB;
  core::Vec3 v_sp_W;  // the step's velocity setpoint [m/s]
  double energy_j;    // energy left at the end of the step, as the run's energy model counts it [J]
  double power_w;     // mean power drawn over the step [W]: idealised, the step's energy / dt
  double soc;         // physical: the battery's SoC; idealised: energy_j / initial energy [-]
  double voltage_v;   // physical: the battery's terminal voltage [V]; idealised: NaN
};

/// Per step, summed over the fleet (energy.png): the energy left as the run's model counts
/// it, the same under the paper's per-step rule applied to the same path, and the mean power
/// drawn over the step under each.
struct FleetEnergySeries {
  std::vector<double> energy_j;            // [J]
  std::vector<double> energy_idealised_j;  // [J]
  std::vector<double> power_w;             // [W]
  std::vector<double> power_idealised_w;   // [W]
};

struct RunResult {
  RunMetrics metrics;
  std::vector<TrajectorySample> trajectory;      // when recorded: steps x uavs, step-major
  std::vector<std::vector<core::Vec2>> tracks;   // when recorded: per UAV
  std::vector<core::UavState> final_states;
  FleetEnergySeries fleet_energy;                // always: one value per step
};

/// The initial fleet: the hexagonal packing at the start altitude, full batteries.
std::vector<core::UavState> DeployFleet(const Scenario& scenario);

/// Runs `scenario` with `gains` against its precomputed fire `history` (which must have at
/// least scenario.steps steps) under the fleet model `fleet`. Energy: idealised (the paper's
/// per-step rule) when `physical` is nullptr; else `physical`, which must watch `fleet`
/// (sim::Fleet wires both) and have one battery per UAV. Either way the idealised rule is
/// also applied to the flown path, for comparison. A UAV whose energy runs out lands (it is
/// put on the ground below where it is) and counts as crashed, cause "energy".
/// Throws core::RunError when the potential field is not finite.
RunResult RunSimulation(const Scenario& scenario, const core::Gains& gains,
                        const fire::FireHistory& history, dynamics::FleetModel& fleet,
                        const RunOptions& options = {}, PhysicalEnergy* physical = nullptr);

}  // namespace firetrack::sim
