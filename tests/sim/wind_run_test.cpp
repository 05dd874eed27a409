// Wind in whole rigid-body runs (sim::Fleet with wind::WindField, docs/model.md "Wind"): a
// wind model that is on but adds nothing (W20 = 0, one gust of amplitude zero) flies the bits
// of the constant-wind run, which has no wind source at all; a small gust and turbulence
// each move the UAVs.

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "config/config_reader.hpp"
#include "output/metrics_json.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

struct WindRun {
  RunResult result;
  std::string metrics_json;  // every metric, wall time zeroed
};

WindRun FlyRigid(const Scenario& s) {
  static const core::Gains gains = config::ReadGains("hand-tuned");
  static const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  WindRun run{Fly(s, gains, history, {Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical},
                  RunOptions{.record_trajectory = true}),
              ""};
  RunMetrics m = run.result.metrics;
  m.wall_time_s = 0.0;
  run.metrics_json = output::MetricsJson(m, gains, {});
  return run;
}

Scenario Base() { return test::ShortScenario("train-1", 3, 40); }

Scenario WithGust(const core::Vec3& amplitude_mps) {
  Scenario s = Base();
  wind::GustParams g;
  g.start_s = 5.0;
  g.length_m = 30.0;
  g.amplitude_mps = amplitude_mps;
  s.rigid_body.gusts = {g};
  return s;
}

TEST(WindRunTest, AWindModelThatAddsNothingFliesTheConstantWindRunsBits) {
  const Scenario constant = Base();
  const Scenario silent = WithGust(core::Vec3::Zero());  // W20 = 0 (off), a gust of nothing
  ASSERT_GT(constant.fire.wind_speed_mps, 0.0);  // the constant run has a wind to keep
  // The constant run's fleet has no source; the silent one's field is not constant, so its
  // fleet samples it at rigid_body.wind_sample_hz.
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const FlightModel rigid{Dynamics::kRigidBody, &airframe, EnergyModel::kIdealised};
  EXPECT_TRUE(Fleet(constant, rigid).wind_field()->IsConstant());
  EXPECT_FALSE(Fleet(silent, rigid).wind_field()->IsConstant());

  const WindRun a = FlyRigid(constant), b = FlyRigid(silent);
  EXPECT_EQ(a.metrics_json, b.metrics_json);
  ASSERT_EQ(a.result.trajectory.size(), 3u * 40u);
  ASSERT_EQ(a.result.trajectory.size(), b.result.trajectory.size());
  for (std::size_t k = 0; k < a.result.trajectory.size(); ++k) {
    const TrajectorySample& x = a.result.trajectory[k];
    const TrajectorySample& y = b.result.trajectory[k];
    ASSERT_EQ(x.p_WB, y.p_WB) << k;
    ASSERT_EQ(x.v_WB, y.v_WB) << k;
    ASSERT_EQ(x.energy_j, y.energy_j) << k;
    ASSERT_EQ(x.power_w, y.power_w) << k;
    ASSERT_EQ(x.soc, y.soc) << k;
    ASSERT_EQ(x.tilt_rad, y.tilt_rad) << k;
    ASSERT_EQ(x.wind_W, y.wind_W) << k;
  }
  EXPECT_EQ(a.result.fleet_energy.energy_j, b.result.fleet_energy.energy_j);
  // The constant wind is the scenario's on every UAV.
  EXPECT_EQ(a.result.trajectory.back().wind_W, WindOnUavs_W(constant));
}

TEST(WindRunTest, ASmallGustAndTurbulenceEachMoveTheUavs) {
  const WindRun still = FlyRigid(Base());
  const WindRun gust = FlyRigid(WithGust(core::Vec3(0.5, 0.0, 0.0)));
  Scenario turbulent = Base();
  turbulent.rigid_body.turbulence.level = wind::TurbulenceLevel::kModerate;
  const WindRun rough = FlyRigid(turbulent);
  for (std::size_t i = 0; i < 3; ++i) {
    const core::Vec3& p = still.result.metrics.per_uav[i].final_state.p_WB;
    EXPECT_NE(p, gust.result.metrics.per_uav[i].final_state.p_WB) << i;
    EXPECT_NE(p, rough.result.metrics.per_uav[i].final_state.p_WB) << i;
  }
  // The trajectory's wind is the gust's from its start (5 s) on: 0.5 m/s along the mean wind
  // at full strength, which a UAV meets within 30 m of air past it.
  const core::Vec3 mean_W = WindOnUavs_W(Base());
  const TrajectorySample& last = gust.result.trajectory.back();
  EXPECT_NEAR((last.wind_W - mean_W).norm(), 0.5, 1e-12);
  EXPECT_NE(rough.result.trajectory.back().wind_W, mean_W);
}

}  // namespace
}  // namespace firetrack::sim
