#pragma once
// What the jobs of a batch run against (DESIGN section 16): scenarios with their fire
// histories, each built once, and the airframes rigid-body jobs fly. Immutable once built,
// shared read-only by every job on every thread; every worker builds the same context from
// the same inputs, so a job refers to its scenario and airframe by index.

#include <cstddef>
#include <memory>
#include <vector>

#include "fire/fire_history.hpp"
#include "sim/airframe.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

class RunContext {
 public:
  RunContext() = default;
  RunContext(const RunContext&) = delete;
  RunContext& operator=(const RunContext&) = delete;
  RunContext(RunContext&&) = default;
  RunContext& operator=(RunContext&&) = default;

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

 private:
  std::vector<std::unique_ptr<const Scenario>> scenarios_;
  std::vector<std::unique_ptr<const fire::FireHistory>> histories_;
  std::vector<int> scenario_airframes_;
  std::vector<std::unique_ptr<const Airframe>> airframes_;
};

}  // namespace firetrack::sim
