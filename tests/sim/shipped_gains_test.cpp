// The shipped gains files do what their headers claim on the shipped scenarios
// (15 UAVs, 6000 steps, kinematic dynamics, Table I energy).

#include <gtest/gtest.h>

#include <string>

#include "config/config_reader.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {
namespace {

class ShippedGainsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedGainsTest, HandTunedAndPaperBalancedCoverTheBoundary) {
  const Scenario s = config::ReadScenario(GetParam());
  ASSERT_EQ(s.fleet.uav_count, 15);
  ASSERT_EQ(s.steps, 6000);
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  // Issue 2 asks >= 0.9 of the hand-tuned gains (their lowest is 0.9898, on test-1),
  // issue 3 >= 0.99 of the evolved ones.
  const RunMetrics hand = Fly(s, config::ReadGains("hand-tuned"), history, FlightModel{}).metrics;
  EXPECT_GE(hand.coverage_final, 0.98);
  const RunMetrics evolved = Fly(s, config::ReadGains("paper-balanced"), history, FlightModel{}).metrics;
  EXPECT_GE(evolved.coverage_final, 0.99);
  // Under Table I no run of 6000 steps keeps more than 1 - 6000 x 109.44 J / 1 MJ.
  EXPECT_LE(evolved.energy_remaining, 1.0 - 6000 * 109.44 / 1e6 + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(SixScenarios, ShippedGainsTest,
                         ::testing::Values("train-1", "train-2", "train-3", "test-1", "test-2", "test-3"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace firetrack::sim
