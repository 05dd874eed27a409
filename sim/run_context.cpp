#include "sim/run_context.hpp"

namespace firetrack::sim {

std::size_t RunContext::AddScenario(Scenario scenario, int airframe) {
  histories_.push_back(
      std::make_unique<const fire::FireHistory>(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s));
  scenarios_.push_back(std::make_unique<const Scenario>(std::move(scenario)));
  scenario_airframes_.push_back(airframe);
  return scenarios_.size() - 1;
}

std::size_t RunContext::AddAirframe(Airframe airframe) {
  airframes_.push_back(std::make_unique<const Airframe>(std::move(airframe)));
  return airframes_.size() - 1;
}

}  // namespace firetrack::sim
