#pragma once
// A shipped scenario shortened for tests: fewer UAVs and steps, otherwise as shipped.

#include <string>

#include "config/config_reader.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim::test {

inline Scenario ShortScenario(const std::string& name, int uavs, int steps) {
  Scenario s = config::ReadScenario(name);
  s.fleet.uav_count = uavs;
  s.steps = steps;
  return s;
}

}  // namespace firetrack::sim::test
