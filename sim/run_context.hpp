#pragma once
// What the jobs of a batch run against (docs/design.md section 16): scenarios with their fire
// histories, each built once, and the airframes rigid-body jobs fly. Immutable once built,
// shared read-only by every job on every thread; every worker builds the same context from
// the same inputs, so a job refers to its scenario and airframe by index. The one thing it
// adds after being built is a memo of steady-flight power curves (SteadyPower), each a pure
// function of its key, so whichever thread or rank flies one gets the same bits.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "fire/fire_history.hpp"
#include "sim/airframe.hpp"
#include "sim/job.hpp"
#include "sim/scenario.hpp"
#include "sim/steady_power_curve.hpp"

namespace firetrack::sim {

class RunContext {
 public:
  RunContext();
  ~RunContext();
  RunContext(const RunContext&) = delete;
  RunContext& operator=(const RunContext&) = delete;
  RunContext(RunContext&&) noexcept;
  RunContext& operator=(RunContext&&) noexcept;

  /// Builds the fire history of `scenario` (for its steps) and adds both; returns its index.
  /// `airframe` (an index from AddAirframe, or -1 for none) is the one its rigid-body jobs fly
  /// when they name none themselves (Job::airframe < 0).
  std::size_t AddScenario(Scenario scenario, int airframe = -1);
  /// Adds an airframe; returns its index.
  std::size_t AddAirframe(Airframe airframe);

  std::size_t scenario_count() const { return scenarios_.size(); }
  const Scenario& scenario(std::size_t i) const { return *scenarios_.at(i); }
  const fire::FireHistory& history(std::size_t i) const { return *histories_.at(i); }
  /// The airframe scenario i's rigid-body jobs fly by default; -1 for none.
  int scenario_airframe(std::size_t i) const { return scenario_airframes_.at(i); }
  /// The airframe a job of scenario i that names `airframe` flies: that one, or if < 0 the
  /// scenario's; -1 for none.
  int airframe_for(int airframe, std::size_t i) const { return airframe >= 0 ? airframe : scenario_airframe(i); }
  std::size_t airframe_count() const { return airframes_.size(); }
  const Airframe& airframe(std::size_t i) const { return *airframes_.at(i); }

  /// The steady-flight power curve (SteadyPowerCurve::Fly) of `resolved`, which must be
  /// airframe `airframe` of this context with the job's airframe overrides `overrides`
  /// applied in order, at physics_hz up to top_mps. Flown on the first call with a key
  /// (airframe, overrides, physics_hz, top_mps) and kept for the context's life; safe to
  /// call from many threads (a second caller of the same key waits for the first).
  const SteadyPowerCurve& SteadyPower(const Airframe& resolved, int airframe, std::span<const Override> overrides,
                                      double physics_hz, double top_mps) const;

 private:
  struct SteadyPowerMemo;

  std::vector<std::unique_ptr<const Scenario>> scenarios_;
  std::vector<std::unique_ptr<const fire::FireHistory>> histories_;
  std::vector<int> scenario_airframes_;
  std::vector<std::unique_ptr<const Airframe>> airframes_;
  std::unique_ptr<SteadyPowerMemo> steady_power_;  // never null but in a moved-from context
};

}  // namespace firetrack::sim
