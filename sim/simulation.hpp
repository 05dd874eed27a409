#pragma once
// One run of the co-simulation (paper Algorithm 2, docs/design.md section 3), split as MuJoCo splits
// mj_step over mjModel and mjData: RunModel holds what a run does not change (the scenario,
// the gains as a potential field, the fire history, the flight model, the options), RunState
// what it does (the fleet and the models that watch it, the UAVs, the step, the energy
// ledger, the metrics accumulator, the recordings), and Step(model, state) advances one
// high-level step. Fly() is the whole run: a model, a state, every step, Finish. Step is
// Associate, FieldCommands and Advance, which an environment (env/) calls apart to fly
// commands of its own.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "control/potential_field.hpp"
#include "core/gains.hpp"
#include "core/uav_state.hpp"
#include "fire/fire_history.hpp"
#include "sim/association.hpp"
#include "sim/energy_ledger.hpp"
#include "sim/flight_model.hpp"
#include "sim/metrics.hpp"
#include "sim/metrics_accumulator.hpp"
#include "sim/scenario.hpp"
#include "sim/soft_association.hpp"

namespace firetrack::sim {

struct RunOptions {
  bool record_trajectory = false;  // keep every UAV's state after every step
  bool record_tracks = false;      // keep every UAV's horizontal path (start included)
  int replicate = 0;               // > 0: the launch positions are jittered (DeployFleet)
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
  double tilt_rad;    // angle of z_B from +z_W at the end of the step [rad] (kinematic: 0)
  double energy_idealised_j;  // energy left under the paper's per-step rule on the same path [J]
  core::Vec3 wind_W = core::Vec3::Zero();  // the air velocity at the UAV in its step's last physics
                                           // step, world frame [m/s] (kinematic: 0)
  core::Vec3 v_shaped_W;  // the velocity setpoint the UAV's controller tracks at the end of the step,
                          // world frame [m/s]: with jerk-limited setpoint shaping the S-curve's
                          // velocity, otherwise v_sp_W (kinematic: v_sp_W); a crashed UAV's is zero,
                          // as its v_sp_W (dynamics::FleetModel::tracked_setpoint_W)
};

/// What a run gives back.
struct RunResult {
  RunMetrics metrics;
  std::vector<TrajectorySample> trajectory;     // when recorded: steps x uavs, step-major
  std::vector<std::vector<core::Vec2>> tracks;  // when recorded: per UAV, steps + 1 points
  FleetEnergySeries fleet_energy;               // always: one value per step
  std::string failure;  // non-empty when the run stopped with core::RunError (a batch goes on);
                        // the metrics then hold only scenario, uav_count, dynamics, energy_model
};

/// Standard deviation of the launch jitter of replicates r > 0, per horizontal axis [m].
inline constexpr double kLaunchJitterM = 1.0;

/// The initial fleet: the hexagonal packing at the start altitude, pulled inside the AOI,
/// full batteries. Replicate r > 0 moves every launch position by a Normal(0, 1 m) draw in x
/// and then y (UAV by UAV) from a generator seeded with fire.seed + r x 0x9E3779B97F4A7C15,
/// before the pull into the AOI.
std::vector<core::UavState> DeployFleet(const Scenario& scenario, int replicate = 0);

/// What a run does not change (MuJoCo's mjModel). Refers to the scenario, history and
/// airframe it was given: they must outlive it.
class RunModel {
 public:
  /// Throws std::invalid_argument if `history` has fewer steps than the scenario or if a
  /// gain is out of range, and Fleet's exceptions for a flight model the run cannot fly.
  RunModel(const Scenario& scenario, const core::Gains& gains, const fire::FireHistory& history,
           const FlightModel& flight, RunOptions options = {});

  const Scenario& scenario() const { return scenario_; }
  const fire::FireHistory& history() const { return history_; }
  const control::PotentialField& field() const { return field_; }
  const FlightModel& flight() const { return flight_; }
  const RunOptions& options() const { return options_; }
  int uav_count() const { return scenario_.fleet.uav_count; }

 private:
  const Scenario& scenario_;
  const fire::FireHistory& history_;
  control::PotentialField field_;
  FlightModel flight_;
  RunOptions options_;
};

/// What a run changes (MuJoCo's mjData). Built deployed and launched, at step 0.
struct RunState {
  explicit RunState(const RunModel& model);
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;

  Fleet fleet;                        // the fleet model, its controllers and batteries
  int step = 0;                       // the next step k
  std::vector<core::UavState> uavs;   // the fleet's state at the end of step k - 1
  std::vector<core::Vec3> v_sp_W;     // per UAV: the last step's velocity setpoint [m/s]
  std::vector<core::Vec3> p_start_W;  // per UAV: position at the last step's start [m]
  std::vector<core::Vec3> dp_W;       // per UAV: displacement over the last step [m]
  std::vector<char> was_live;         // per UAV: live at the last step's start (0 or 1)
  std::vector<core::Vec3> command_W;  // scratch: the step's field commands (Step) [m/s]
  Association association;            // of the last step's boundary
  SoftAssociation soft_association;   // field_mode smooth: the same, continuous
  std::vector<core::BoundaryPoint> soft_targets;  // scratch: one UAV's soft targets
  std::vector<double> soft_weights;               // and their weights
  EnergyLedger energy;
  MetricsAccumulator metrics;
  std::vector<TrajectorySample> trajectory;     // when recorded
  std::vector<std::vector<core::Vec2>> tracks;  // when recorded
  std::vector<core::Vec3> neighbour_p_W;        // scratch: one UAV's neighbours' positions
  std::vector<double> neighbour_nI;             // scratch: their covered intensities
};

/// Steps 1-3 of step k = state.step (docs/design.md section 3): state.association of B(k)
/// and the UAVs' positions; once the last step is done, of the last boundary.
void Associate(const RunModel& model, RunState& state);

/// Step 4 for `field` (the model's, or another gains set's over the same control keys), after
/// Associate: each UAV's velocity command [m/s] into `command_W` (one per UAV), which Advance
/// saturates into its setpoint. field_mode paper: the resultant; smooth: the filtered
/// setpoint (docs/model.md, "Field modes"); a crashed UAV, or any UAV before the fire's first
/// boundary, commands zero. Changes only scratch of `state`: a second call gives the same
/// bits. Throws core::RunError when a potential field is not finite.
void FieldCommands(const RunModel& model, const control::PotentialField& field, RunState& state,
                   std::span<core::Vec3> command_W);

/// The rest of step k after Associate: each live UAV's setpoint is its command saturated by
/// PotentialField::Setpoint (the horizontal speed, the climb rate, the altitude band and the
/// AOI over one step; a crashed UAV's is zero), then MoveAll, energy, coverage of B(k) and
/// the recordings; state.step becomes k + 1. Throws std::logic_error after the last step.
void Advance(const RunModel& model, RunState& state, std::span<const core::Vec3> command_W);

/// Advances `state` by step k = state.step: Associate, FieldCommands with the model's field,
/// Advance (docs/design.md section 3). Throws core::RunError when a potential field is not
/// finite.
void Step(const RunModel& model, RunState& state);

/// The metrics of the steps done so far (those of Finish), leaving `state` as it is.
RunMetrics MetricsOf(const RunModel& model, const RunState& state);

/// The result of a run whose every step is done; moves the recordings out of `state`.
RunResult Finish(const RunModel& model, RunState& state);

/// The whole run of `scenario` with `gains` against its precomputed fire `history` (at
/// least scenario.steps steps) under `flight`. Energy: the paper's per-step rule always, and
/// the batteries under physical energy, which then pay; a UAV whose energy runs out lands
/// and counts as crashed, cause "energy". Throws core::RunError when the potential field is
/// not finite and std::invalid_argument like RunModel.
RunResult Fly(const Scenario& scenario, const core::Gains& gains, const fire::FireHistory& history,
              const FlightModel& flight, const RunOptions& options = {});

}  // namespace firetrack::sim
