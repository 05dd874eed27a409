#pragma once
// One episode of the co-simulation stepped from outside (docs/python.md, "The environment"):
// a policy gives every UAV's velocity command each high-level step, the environment saturates
// it as the potential field's own setpoints are (sim::Advance) and flies the step, then
// reports the observation (env/observation.hpp), the reward and whether the episode ended.
// With the field's own commands (FieldCommands) as the policy, an episode is sim::Fly's run,
// bit for bit: Step is sim::Step with the commands put in from outside.

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "env/observation.hpp"
#include "sim/simulation.hpp"

namespace firetrack::env {

/// The reward of a step k (docs/python.md, "Reward"):
///   FC(k) - energy_weight x (energy the fleet spent in the step) / (its initial energy)
///         - crash_penalty x (UAVs that crashed in the step) / uav_count
/// FC(k) is the intensity-weighted coverage of B(k) at the step's end (metrics' coverage),
/// the energy that of the run's energy model (UavState::energy_j).
struct RewardWeights {
  double energy_weight = 0.0;
  double crash_penalty = 0.0;
};

struct EnvOptions {
  int neighbour_slots = 4;   // K of the observation, >= 0
  RewardWeights reward;
  bool record_trajectory = false;  // keep trajectory.csv's rows (Result)
};

/// What a step gives back beside the observation.
struct StepOutcome {
  double reward = 0.0;
  double coverage = 0.0;        // FC(k) [-]
  double energy_spent_j = 0.0;  // by the fleet in the step [J]
  int new_crashes = 0;          // UAVs that crashed in the step
  bool terminated = false;      // every UAV crashed
  bool truncated = false;       // the scenario's last step done, some UAV still flying
};

class Environment {
 public:
  /// The episode flies `scenario` against its fire `history` under `flight`, each of which must
  /// outlive the environment. Throws std::invalid_argument for options out of range and like
  /// sim::RunModel.
  Environment(const sim::Scenario& scenario, const fire::FireHistory& history, sim::FlightModel flight,
              EnvOptions options = {});
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  /// A new episode at step 0: launch positions (and rigid body, the turbulence streams) of
  /// `replicate` (0: the nominal launch, sim::DeployFleet), the association of B(0).
  void Reset(int replicate);
  bool started() const { return state_ != nullptr; }

  /// The field of `field` for the current state: each UAV's command (uav_count x 3, row-major,
  /// [m/s]) into `command`, which Step saturates (sim::FieldCommands). Changes no state.
  void FieldCommands(const control::PotentialField& field, std::span<double> command);
  /// Flies one step with `command` (uav_count x 3, row-major [m/s], finite): sim::Advance,
  /// then the association of the next step's boundary for the observation. Throws
  /// std::invalid_argument for a non-finite or mis-sized command, std::logic_error before Reset
  /// or after the episode's end.
  StepOutcome Step(std::span<const double> command);
  /// The observation now: uav_count x layout().row_size(), row-major.
  void Observe(std::span<double> out);
  /// The setpoints Step would fly for `command` (saturated, crashed UAVs 0), into `setpoint`.
  void Saturate(std::span<const double> command, std::span<double> setpoint) const;

  const ObservationLayout& layout() const { return layout_; }
  int uav_count() const { return scenario_.fleet.uav_count; }
  int step() const;
  int steps() const { return scenario_.steps; }
  bool done() const { return done_; }
  const sim::Scenario& scenario() const { return scenario_; }
  const sim::RunModel& model() const { return *model_; }
  /// The metrics of the steps flown so far (sim::MetricsOf).
  sim::RunMetrics Metrics() const;
  /// The episode's result once every step is flown or every UAV crashed (sim::Finish: moves
  /// the recordings out); std::logic_error before.
  sim::RunResult Result();

 private:
  void RequireStarted(const char* what) const;

  const sim::Scenario& scenario_;
  const fire::FireHistory& history_;
  sim::FlightModel flight_;
  EnvOptions options_;
  ObservationLayout layout_;
  std::unique_ptr<sim::RunModel> model_;
  std::unique_ptr<sim::RunState> state_;
  std::vector<core::Vec3> command_W_;                  // scratch: one step's commands
  std::vector<std::pair<double, int>> neighbour_scratch_;
  bool done_ = false;
};

}  // namespace firetrack::env
