// Closed-loop flight of the Bullet quadrotor under the cascade controller (docs/design.md sections
// 7 and 8): hover, velocity steps, wind, saturation, contacts, and the whole pipeline.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "control/fleet_controller.hpp"
#include "core/uav_state.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "config/config_reader.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/short_scenario.hpp"

namespace firetrack::sim {
namespace {

constexpr double kPhysicsHz = 400.0;
constexpr double kSampleS = 0.01;  // Advance in 10 ms slices to sample the response

// One or more UAVs flown by the shipped airframe's controller in a Bullet world.
class Flight {
 public:
  explicit Flight(std::vector<core::Vec3> p_W, core::Vec3 wind_W = core::Vec3::Zero(),
                  Airframe airframe = config::ReadAirframe("paper-quad"))
      : airframe_(std::move(airframe)),
        controller_(airframe_.controller, airframe_.physics, static_cast<int>(p_W.size())),
        fleet_(dynamics::RigidBodyFleetParams{airframe_.physics, kPhysicsHz, wind_W}, controller_),
        uavs_(p_W.size()),
        v_sp_(p_W.size(), core::Vec3::Zero()) {
    for (std::size_t i = 0; i < p_W.size(); ++i) uavs_[i].p_WB = p_W[i];
    fleet_.Launch(uavs_);
  }
  void SetSetpoint(int i, const core::Vec3& v) { v_sp_[static_cast<std::size_t>(i)] = v; }
  void Advance(double dt_s) { fleet_.Advance(v_sp_, dt_s, uavs_); }
  const core::UavState& uav(int i) const { return uavs_[static_cast<std::size_t>(i)]; }
  const core::RigidBodyState& state(int i) const { return fleet_.rigid_state(i); }
  const dynamics::RigidBodyFleet& fleet() const { return fleet_; }
  const Airframe& airframe() const { return airframe_; }
  double TotalThrust_n(int i) const {
    double t = 0.0;
    for (int r = 0; r < 4; ++r) t += airframe_.physics.RotorThrust_n(state(i).w_rotor_rad_s[r]);
    return t;
  }

 private:
  Airframe airframe_;
  control::FleetController controller_;
  dynamics::RigidBodyFleet fleet_;
  std::vector<core::UavState> uavs_;
  std::vector<core::Vec3> v_sp_;
};

double TiltDeg(const core::RigidBodyState& x) {
  const double c = std::clamp((x.q_WB * core::Vec3::UnitZ()).z(), -1.0, 1.0);
  return std::acos(c) * 180.0 / std::numbers::pi;
}

TEST(RigidBodyFlightTest, HoverThrustEqualsWeightAndAltitudeHoldsFor60Seconds) {
  Flight f({core::Vec3(1000.0, 1000.0, 100.0)});
  double worst_dz = 0.0;
  for (int k = 0; k < 6000; ++k) {
    f.Advance(kSampleS);
    worst_dz = std::max(worst_dz, std::abs(f.uav(0).p_WB.z() - 100.0));
  }
  EXPECT_LT(worst_dz, 0.05);  // the tolerance [m]
  const double weight = f.airframe().physics.mass_kg * core::kGravity;
  EXPECT_NEAR(f.TotalThrust_n(0), weight, 1e-6 * weight);  // settled: thrust = m g
  EXPECT_LT(f.uav(0).v_WB.norm(), 1e-6);
  EXPECT_FALSE(f.uav(0).crashed);
}

TEST(RigidBodyFlightTest, AFiveMetrePerSecondStepSettlesWithinThreeSecondsAndTenPercentOvershoot) {
  // Along x and, at a yaw-independent check, along a diagonal.
  for (const core::Vec3& dir : {core::Vec3(1.0, 0.0, 0.0), core::Vec3(-0.6, 0.8, 0.0)}) {
    Flight f({core::Vec3(1000.0, 1000.0, 120.0)});
    f.SetSetpoint(0, 5.0 * dir);
    double peak = 0.0, last_outside_s = 0.0;
    for (int k = 1; k <= 1000; ++k) {  // 10 s
      f.Advance(kSampleS);
      const double v = f.uav(0).v_WB.dot(dir);
      peak = std::max(peak, v);
      if (std::abs(v - 5.0) > 0.02 * 5.0) last_outside_s = k * kSampleS;
    }
    EXPECT_LE(last_outside_s, 3.0) << "settling time (+-2 %) along " << dir.transpose();
    EXPECT_LE(peak, 5.5) << "overshoot along " << dir.transpose();
    EXPECT_NEAR(f.uav(0).p_WB.z(), 120.0, 0.5);  // the climb loop holds height meanwhile
  }
}

TEST(RigidBodyFlightTest, AFiveMetrePerSecondCrosswindIsRejectedWithinFiveSeconds) {
  Flight f({core::Vec3(1000.0, 1000.0, 100.0)}, core::Vec3(0.0, 5.0, 0.0));
  f.Advance(5.0);
  EXPECT_LT(f.uav(0).v_WB.norm(), 0.1);
  // Leaning into the wind: the drag 0.5 rho |v| S v is carried by tilting upwind.
  const double drag = 0.5 * f.airframe().physics.air_density_kg_m3 * 25.0 * f.airframe().physics.drag_area_side_m2;
  const double tilt = std::atan(drag / (f.airframe().physics.mass_kg * core::kGravity)) * 180.0 / std::numbers::pi;
  f.Advance(10.0);
  EXPECT_LT(f.uav(0).v_WB.norm(), 0.01);
  EXPECT_NEAR(TiltDeg(f.state(0)), tilt, 0.05);
}

TEST(RigidBodyFlightTest, AnImpossibleClimbSaturatesWithoutNanFlipOrIntegratorRunaway) {
  // Lift the setpoint's climb clamp so that 50 m/s reaches the velocity loop: the thrust
  // ceiling (0.9 x full thrust) then limits the climb to where drag balances it.
  Airframe airframe = config::ReadAirframe("paper-quad");
  airframe.controller.max_ascent_rate_mps = 60.0;
  const core::AirframeParams& p = airframe.physics;
  const double ceiling = airframe.controller.thrust_max_fraction * 4.0 * p.RotorThrust_n(p.rotor_speed_max_rad_s);
  const double terminal = std::sqrt((ceiling - p.mass_kg * core::kGravity) /
                                    (0.5 * p.air_density_kg_m3 * p.drag_area_top_m2));
  Flight f({core::Vec3(1000.0, 1000.0, 100.0)}, core::Vec3::Zero(), airframe);
  f.SetSetpoint(0, core::Vec3(0.0, 0.0, 50.0));  // far beyond what the rotors can do
  double worst_tilt = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 20 s
    f.Advance(kSampleS);
    ASSERT_TRUE(f.uav(0).p_WB.allFinite() && f.uav(0).v_WB.allFinite()) << k;
    worst_tilt = std::max(worst_tilt, TiltDeg(f.state(0)));
  }
  EXPECT_LT(worst_tilt, 1.0);
  EXPECT_NEAR(f.uav(0).v_WB.z(), terminal, 0.01 * terminal);  // as hard as the ceiling allows
  // Back to hover: the integrators must not have wound up and carry it on climbing. A
  // shaped setpoint (the shipped airframe's) first comes down from the terminal climb at
  // a_down, which takes terminal / a_down + a_down / j (7.5 s) more.
  f.SetSetpoint(0, core::Vec3::Zero());
  const control::CascadeParams& c = airframe.controller;
  const bool shaped = c.setpoint_shaping == control::SetpointShaping::kJerkLimited;
  f.Advance(8.0 + (shaped ? std::ceil(terminal / c.max_accel_down_mps2 + c.max_accel_down_mps2 / c.max_jerk_mps3) : 0.0));
  EXPECT_LT(f.uav(0).v_WB.norm(), 0.1);
  EXPECT_FALSE(f.uav(0).crashed);
}

TEST(RigidBodyFlightTest, TwoUavsFlownIntoEachOtherRegisterOneCollision) {
  Flight f({core::Vec3(1000.0, 1000.0, 100.0), core::Vec3(1010.0, 1000.0, 100.0)});
  f.SetSetpoint(0, core::Vec3(3.0, 0.0, 0.0));
  f.SetSetpoint(1, core::Vec3(-3.0, 0.0, 0.0));
  int contacts = 0;
  for (int k = 0; k < 100; ++k) {  // 10 s
    f.Advance(0.1);
    for (const dynamics::UavPair& pair : f.fleet().new_contacts()) {
      EXPECT_EQ(pair, dynamics::UavPair(0, 1));
      ++contacts;
    }
    if (contacts > 0) {
      f.SetSetpoint(0, core::Vec3::Zero());
      f.SetSetpoint(1, core::Vec3::Zero());
    }
  }
  EXPECT_EQ(contacts, 1);
}

// The whole pipeline on a shortened train-1: kinematic against rigid body, and the rigid
// body at two physics rates.
Scenario ShortTrain1(int uavs, int steps) { return test::ShortScenario("train-1", uavs, steps); }

TEST(RigidBodyFlightTest, TheRigidBodyFleetCoversTheFireLikeTheKinematicOne) {
  const Scenario s = ShortTrain1(8, 1500);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunMetrics kin = Fly(s, gains, history, FlightModel{}).metrics;
  const RunMetrics rb = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &airframe}).metrics;
  EXPECT_EQ(rb.dynamics, Dynamics::kRigidBody);
  EXPECT_EQ(rb.crashed, 0);
  EXPECT_EQ(rb.collisions, 0);
  EXPECT_NEAR(rb.coverage_final, kin.coverage_final, 0.05);
  // The saturated potential field reverses its 5 m/s setpoint whenever a UAV passes its
  // boundary points, so the flown velocity lags by about a second's worth of a reversal
  // (1.25 m/s of error with the raw setpoint); the shipped airframe shapes the setpoint,
  // and a shaped 10 m/s reversal takes 10 / 3 + 3 / 4 = 4.1 s, so the lag more than doubles
  // (3.02 m/s). It must still follow (an error of 5 m/s or more would mean it does not).
  EXPECT_GT(rb.tracking_error_mps, 0.0);
  EXPECT_LT(rb.tracking_error_mps, 3.5);
  EXPECT_LT(rb.max_tilt_rad, 45.0 * std::numbers::pi / 180.0);  // the 35 deg limit plus attitude transients
}

TEST(RigidBodyFlightTest, CoverageAndEnergyDoNotDependOnThePhysicsRate) {
  Scenario s = ShortTrain1(6, 1200);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const FlightModel model{Dynamics::kRigidBody, &airframe, EnergyModel::kPhysical};
  s.rigid_body.physics_hz = 400.0;
  const RunMetrics at400 = Fly(s, gains, history, model).metrics;
  s.rigid_body.physics_hz = 1000.0;
  const RunMetrics at1000 = Fly(s, gains, history, model).metrics;
  EXPECT_NEAR(at1000.coverage_final, at400.coverage_final, 0.01 * at400.coverage_final);
  EXPECT_NEAR(at1000.coverage_mean, at400.coverage_mean, 0.01 * at400.coverage_mean);
  EXPECT_NEAR(at1000.energy_remaining, at400.energy_remaining, 0.01 * at400.energy_remaining);
  EXPECT_NEAR(at1000.energy_remaining_idealised, at400.energy_remaining_idealised,
              0.01 * at400.energy_remaining_idealised);
  EXPECT_NEAR(at1000.mean_power_w, at400.mean_power_w, 0.01 * at400.mean_power_w);
  EXPECT_NEAR(at1000.distance_flown_m, at400.distance_flown_m, 0.01 * at400.distance_flown_m);
}

TEST(RigidBodyFlightTest, TheSameInputsGiveTheSameBits) {
  const Scenario s = ShortTrain1(4, 200);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const FlightModel model{Dynamics::kRigidBody, &airframe};
  const RunResult a = Fly(s, gains, history, model);
  const RunResult b = Fly(s, gains, history, model);
  for (std::size_t i = 0; i < a.metrics.per_uav.size(); ++i) {
    EXPECT_EQ(a.metrics.per_uav[i].final_state.p_WB, b.metrics.per_uav[i].final_state.p_WB);
    EXPECT_EQ(a.metrics.per_uav[i].final_state.v_WB, b.metrics.per_uav[i].final_state.v_WB);
  }
  EXPECT_EQ(a.metrics.coverage_mean, b.metrics.coverage_mean);
}

// A gale (issue 11, item 7): 30 m/s of fire wind felt twice over carries the rigid bodies of
// a shortened test-2 out of the AOI. Before the second saturation the AOI clamp asked for
// setpoints of thousands of m/s; now every setpoint is within the limits, and the time
// spent beyond the AOI shows that the gale won.
TEST(RigidBodyFlightTest, InAGaleEverySetpointStaysWithinTheLimitsAndTheTimeOutsideIsReported) {
  Scenario s = test::ShortScenario("test-2", 3, 200);
  s.fire.wind_speed_mps = 30.0;
  s.rigid_body.wind_on_uav_scale = 2.0;
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &airframe},
                          RunOptions{.record_trajectory = true});
  const double max_speed = s.control.max_speed_mps, max_climb = s.control.max_climb_rate_mps;
  std::vector<double> outside_s(3, 0.0);  // counted here from the trajectory, per UAV
  double farthest_m = 0.0;
  for (const TrajectorySample& t : r.trajectory) {
    EXPECT_LE(t.v_sp_W.head<2>().norm(), max_speed + 1e-12) << "step " << t.step << " uav " << t.uav;
    EXPECT_LE(std::abs(t.v_sp_W.z()), max_climb + 1e-12) << "step " << t.step << " uav " << t.uav;
    const double dx = std::max({0.0, -t.p_WB.x(), t.p_WB.x() - s.aoi.size_x_m});
    const double dy = std::max({0.0, -t.p_WB.y(), t.p_WB.y() - s.aoi.size_y_m});
    const double outside_m = std::sqrt(dx * dx + dy * dy);
    farthest_m = std::max(farthest_m, outside_m);
    const UavSummary& u = r.metrics.per_uav[static_cast<std::size_t>(t.uav)];
    const bool live = !u.crashed || t.step < u.crashed_step;
    if (live && outside_m > t.p_WB.z()) outside_s[static_cast<std::size_t>(t.uav)] += s.dt_s;
  }
  EXPECT_GT(farthest_m, 500.0);  // the gale did carry them out
  double sum_s = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.metrics.per_uav[i].time_outside_aoi_s, outside_s[i]) << "uav " << i;
    sum_s += r.metrics.per_uav[i].time_outside_aoi_s;
  }
  EXPECT_GT(r.metrics.time_outside_aoi_s, 0.0);
  EXPECT_EQ(r.metrics.time_outside_aoi_s, sum_s);
}

// The replay's per-step tilt and Table I energy (trajectory.csv tilt_deg, energy_idealised_j)
// against the run's own summaries: a step-end tilt never exceeds the largest tilt of any
// physics step, the largest of them is a sizeable part of it, and the last rows' Table I
// energy is the run's idealised RE.
TEST(RigidBodyFlightTest, TrajectoryTiltAndTableOneEnergyAgreeWithTheSummaries) {
  const Scenario s = test::ShortScenario("train-1", 3, 120);
  const core::Gains gains = config::ReadGains("hand-tuned");
  const Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const RunResult r = Fly(s, gains, history, FlightModel{Dynamics::kRigidBody, &airframe},
                          RunOptions{.record_trajectory = true});
  std::vector<double> largest(3, 0.0);
  double ideal_left_j = 0.0, initial_j = 0.0;
  for (const TrajectorySample& t : r.trajectory) {
    const std::size_t i = static_cast<std::size_t>(t.uav);
    EXPECT_LE(t.tilt_rad, r.metrics.per_uav[i].max_tilt_rad + 1e-12) << "step " << t.step << " uav " << t.uav;
    EXPECT_GE(t.tilt_rad, 0.0);
    largest[i] = std::max(largest[i], t.tilt_rad);
    if (t.step == s.steps - 1) ideal_left_j += t.energy_idealised_j;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    // Sampled once a second out of 400 physics steps, the step ends still see most of it.
    EXPECT_GT(largest[i], 0.3 * r.metrics.per_uav[i].max_tilt_rad) << "uav " << i;
    initial_j += r.metrics.per_uav[i].energy_initial_j;
  }
  ASSERT_GT(initial_j, 0.0);
  // energy_initial_j is the battery's; Table I's rule starts from initial_energy_j.
  EXPECT_NEAR(ideal_left_j / (3.0 * s.energy.initial_energy_j), r.metrics.energy_remaining_idealised, 1e-12);
}

}  // namespace
}  // namespace firetrack::sim
