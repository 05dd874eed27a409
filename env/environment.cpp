#include "env/environment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace firetrack::env {

namespace {

// The model of an episode: no gains of its own (the policy is outside; sim::Step is not called).
std::unique_ptr<sim::RunModel> ModelOf(const sim::Scenario& scenario, const fire::FireHistory& history,
                                       const sim::FlightModel& flight, const EnvOptions& options, int replicate) {
  sim::RunOptions run;
  run.record_trajectory = options.record_trajectory;
  run.replicate = replicate;
  return std::make_unique<sim::RunModel>(scenario, core::Gains{}, history, flight, std::move(run));
}

void RequireSize(std::span<const double> values, int uavs, const char* what) {
  if (values.size() != static_cast<std::size_t>(uavs) * 3) {
    throw std::invalid_argument(std::string(what) + ": expected " + std::to_string(uavs) + " x 3 values, got " +
                                std::to_string(values.size()));
  }
}

}  // namespace

Environment::Environment(const sim::Scenario& scenario, const fire::FireHistory& history, sim::FlightModel flight,
                         EnvOptions options)
    : scenario_(scenario), history_(history), flight_(std::move(flight)), options_(options) {
  if (options_.neighbour_slots < 0 || options_.neighbour_slots > 1000) {
    throw std::invalid_argument("neighbours: expected 0 .. 1000 slots, got " + std::to_string(options_.neighbour_slots));
  }
  if (!std::isfinite(options_.reward.energy_weight) || !std::isfinite(options_.reward.crash_penalty)) {
    throw std::invalid_argument("reward weights must be finite");
  }
  layout_.target_slots = scenario_.control.boundary_points;
  layout_.neighbour_slots = options_.neighbour_slots;
  model_ = ModelOf(scenario_, history_, flight_, options_, 0);  // checks the history and flight
}

Environment::~Environment() = default;

void Environment::Reset(int replicate) {
  if (replicate < 0) throw std::invalid_argument("reset: the replicate must be >= 0");
  state_.reset();
  model_ = ModelOf(scenario_, history_, flight_, options_, replicate);
  state_ = std::make_unique<sim::RunState>(*model_);
  command_W_.assign(static_cast<std::size_t>(uav_count()), core::Vec3::Zero());
  done_ = false;
  sim::Associate(*model_, *state_);
}

void Environment::RequireStarted(const char* what) const {
  if (!state_) throw std::logic_error(std::string(what) + ": reset the environment first");
}

int Environment::step() const { return state_ ? state_->step : 0; }

void Environment::FieldCommands(const control::PotentialField& field, std::span<double> command) {
  RequireStarted("field commands");
  RequireSize(command, uav_count(), "field commands");
  sim::FieldCommands(*model_, field, *state_, command_W_);
  for (std::size_t i = 0; i < command_W_.size(); ++i) {
    for (int a = 0; a < 3; ++a) command[3 * i + a] = command_W_[i][a];
  }
}

StepOutcome Environment::Step(std::span<const double> command) {
  RequireStarted("step");
  if (done_) throw std::logic_error("step: the episode has ended; reset the environment");
  RequireSize(command, uav_count(), "step");
  for (std::size_t i = 0; i < command_W_.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const double c = command[3 * i + a];
      if (!std::isfinite(c)) {
        throw std::invalid_argument("step: the command of UAV " + std::to_string(i) + " is not finite");
      }
      command_W_[i][a] = c;
    }
  }
  sim::RunState& d = *state_;
  double energy_before_j = 0.0;
  int crashed_before = 0;
  for (const core::UavState& u : d.uavs) {
    energy_before_j += u.energy_j;
    crashed_before += u.crashed ? 1 : 0;
  }
  sim::Advance(*model_, d, command_W_);
  StepOutcome out;
  double energy_after_j = 0.0;
  int crashed_after = 0;
  for (const core::UavState& u : d.uavs) {
    energy_after_j += u.energy_j;
    crashed_after += u.crashed ? 1 : 0;
  }
  const int n = uav_count();
  out.coverage = d.metrics.last_coverage().weighted();
  out.energy_spent_j = energy_before_j - energy_after_j;
  out.new_crashes = crashed_after - crashed_before;
  const double fleet_j = d.energy.initial_energy_j() * n;
  out.reward = out.coverage - options_.reward.energy_weight * (fleet_j > 0.0 ? out.energy_spent_j / fleet_j : 0.0) -
               options_.reward.crash_penalty * out.new_crashes / n;
  out.terminated = crashed_after == n;
  out.truncated = !out.terminated && d.step >= scenario_.steps;
  done_ = out.terminated || out.truncated;
  sim::Associate(*model_, d);
  return out;
}

void Environment::Observe(std::span<double> out) {
  RequireStarted("observe");
  env::Observe(*model_, *state_, layout_, out, neighbour_scratch_);
}

void Environment::Saturate(std::span<const double> command, std::span<double> setpoint) const {
  RequireStarted("saturate");
  RequireSize(command, uav_count(), "saturate");
  RequireSize(setpoint, uav_count(), "saturate");
  for (int i = 0; i < uav_count(); ++i) {
    const core::UavState& u = state_->uavs[i];
    const core::Vec3 c(command[3 * i], command[3 * i + 1], command[3 * i + 2]);
    const core::Vec3 v = u.crashed ? core::Vec3::Zero()
                                   : model_->field().Setpoint(c, u.p_WB, scenario_.aoi, scenario_.dt_s);
    for (int a = 0; a < 3; ++a) setpoint[3 * i + a] = v[a];
  }
}

sim::RunMetrics Environment::Metrics() const {
  RequireStarted("metrics");
  return sim::MetricsOf(*model_, *state_);
}

sim::RunResult Environment::Result() {
  RequireStarted("result");
  if (!done_) throw std::logic_error("result: the episode has not ended");
  return sim::Finish(*model_, *state_);
}

}  // namespace firetrack::env
