// Steady still-air flights in Bullet (sim/steady_flight): the shipped airframe's calibration
// and, independently of it, momentum theory at speeds and climb rates it was not fitted at.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/error.hpp"
#include "energy/rotor_power.hpp"
#include "config/config_reader.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::sim {
namespace {

const Airframe& Shipped() {
  static const Airframe airframe = config::ReadAirframe("paper-quad");
  return airframe;
}

TEST(SteadyFlightTest, TheShippedAirframeHitsThePaperPowersInBullet) {
  const std::vector<SteadyFlightResult> flights = FlyCalibrationRegimes(Shipped(), SteadyFlightSettings{});
  ASSERT_EQ(flights.size(), 3u);
  const double targets[3] = {138.24, 164.16, 109.44};  // paper Table I [J per 1 s step]
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(flights[i].mean_power_w, targets[i], 0.01 * targets[i]) << RegimeName(static_cast<CalibrationRegime>(i));
    // The calibration stopped at |residual| < 1e-5 and the file holds the fitted bits.
    EXPECT_NEAR(flights[i].mean_power_w, targets[i], 1e-5 * targets[i]) << RegimeName(static_cast<CalibrationRegime>(i));
    EXPECT_FALSE(flights[i].crashed);
  }
  // The flown velocity is the setpoint: the window starts after the trim has settled.
  EXPECT_LT((flights[0].mean_v_WB).norm(), 1e-6);
  EXPECT_NEAR(flights[1].mean_v_WB.z(), Shipped().calibration.climb_rate_mps, 1e-5);
  EXPECT_NEAR(flights[2].mean_v_WB.x(), 5.0, 1e-5);
}

TEST(SteadyFlightTest, TheMeanIsSteadyLongBeforeTheWindowStarts) {
  // Settle 40 s, average 10 s (sim/steady_flight.hpp). Averaging [60, 70] s instead
  // changes the mean by less than 1e-6 relative, and the window's halves agree to 1e-6.
  SteadyFlightSettings later;
  later.settle_s = 60.0;
  for (int i = 0; i < kCalibrationRegimes; ++i) {
    const auto regime = static_cast<CalibrationRegime>(i);
    const core::Vec3 v = RegimeSetpoint_W(Shipped(), regime);
    const SteadyFlightResult a = FlySteady(Shipped(), v, SteadyFlightSettings{});
    const SteadyFlightResult b = FlySteady(Shipped(), v, later);
    EXPECT_NEAR(b.mean_power_w, a.mean_power_w, 1e-6 * a.mean_power_w) << RegimeName(regime);
    EXPECT_NEAR(a.first_half_power_w, a.second_half_power_w, 1e-6 * a.mean_power_w) << RegimeName(regime);
    EXPECT_EQ(a.physics_steps, 50 * 400);
  }
}

TEST(SteadyFlightTest, HoverPowerIsTheClosedFormOfMomentumTheory) {
  // 4 rotors at T = m g / 4: P = 4 [(1 + k) T^1.5 / sqrt(2 rho A) + P0] / eta + avionics,
  // P0 = (delta / 8) rho s A (w R)^3 with w = sqrt(T / k_f).
  const Airframe& a = Shipped();
  const core::AirframeParams& p = a.physics;
  const energy::RotorPowerParams& q = a.power;
  const double T = p.mass_kg * core::kGravity / 4.0;
  const double A = std::numbers::pi * p.rotor_radius_m * p.rotor_radius_m;
  const double U = std::sqrt(T / p.thrust_coefficient) * p.rotor_radius_m;
  const double induced = (1.0 + q.induced_power_factor) * std::pow(T, 1.5) / std::sqrt(2.0 * p.air_density_kg_m3 * A);
  const double profile = q.profile_drag_coefficient / 8.0 * p.air_density_kg_m3 * q.solidity * A * U * U * U;
  const double expected = 4.0 * (induced + profile) / q.electrical_efficiency + q.avionics_power_w;
  const SteadyFlightResult hover = FlySteady(a, core::Vec3::Zero(), SteadyFlightSettings{});
  EXPECT_NEAR(hover.mean_power_w, expected, 1e-9 * expected);
  EXPECT_NEAR(hover.mean_rotor_speed_rad_s, p.HoverRotorSpeed_rad_s(), 1e-9 * p.HoverRotorSpeed_rad_s());
  EXPECT_LT(hover.mean_tilt_rad, 1e-9);
}

// Level flight and climbs the fit never saw: Bullet under the controller against the
// analytic steady-flight model (energy::SolveSteadyFlight: thrust = weight + body drag,
// Glauert inflow through the tilted discs). DESIGN's prototype agreed within 0.35 W; once
// settled (40 s) this one agrees within 1e-3 W: the gaps measured are 4e-7 W (1 m/s climb)
// to 2.7e-5 W (10 m/s level), with the flown velocity within 1.5e-5 m/s of the setpoint.
class OffCalibrationTest : public ::testing::TestWithParam<core::Vec3> {};

TEST_P(OffCalibrationTest, BulletPowerFollowsMomentumTheory) {
  const core::Vec3 v = GetParam();  // (forward, 0, climb) [m/s]
  const SteadyFlightResult flight = FlySteady(Shipped(), v, SteadyFlightSettings{});
  const energy::SteadyFlight model = energy::SolveSteadyFlight(Shipped().power, Shipped().physics, v.z(), v.x());
  EXPECT_NEAR(flight.mean_power_w, model.electrical_power_w, 1e-3) << v.transpose();
  EXPECT_NEAR(flight.mean_tilt_rad, model.tilt_rad, 1e-6) << v.transpose();
  EXPECT_NEAR(flight.mean_rotor_speed_rad_s, model.rotor_speed_rad_s, 1e-6 * model.rotor_speed_rad_s) << v.transpose();
  EXPECT_NEAR((flight.mean_v_WB - v).norm(), 0.0, 1e-4) << v.transpose();
}

INSTANTIATE_TEST_SUITE_P(LevelAndClimb, OffCalibrationTest,
                         ::testing::Values(core::Vec3(2.0, 0.0, 0.0), core::Vec3(8.0, 0.0, 0.0),
                                           core::Vec3(10.0, 0.0, 0.0), core::Vec3(14.0, 0.0, 0.0), core::Vec3(0.0, 0.0, 1.0),
                                           core::Vec3(0.0, 0.0, 3.0), core::Vec3(5.0, 0.0, 1.0)));

TEST(SteadyFlightTest, LevelPowerHasTheMomentumTheoryBucket) {
  // Translational lift first lowers the power, body drag (V^3) and profile power raise it
  // again: the analytic model's minimum lies near 9.5 m/s (93.6 W at 10 m/s), and at
  // 14 m/s it is back to 111.6 W.
  const auto power = [](double speed) {
    return FlySteady(Shipped(), core::Vec3(speed, 0.0, 0.0), SteadyFlightSettings{}).mean_power_w;
  };
  const double p0 = power(0.0), p2 = power(2.0), p5 = power(5.0), p10 = power(10.0), p14 = power(14.0);
  EXPECT_GT(p0, p2);
  EXPECT_GT(p2, p5);
  EXPECT_GT(p5, p10);
  EXPECT_GT(p14, p10);
}

TEST(SteadyFlightTest, TheSameFlightGivesTheSameBits) {
  const core::Vec3 v(5.0, 0.0, 0.0);
  const SteadyFlightResult a = FlySteady(Shipped(), v, SteadyFlightSettings{});
  const SteadyFlightResult b = FlySteady(Shipped(), v, SteadyFlightSettings{});
  EXPECT_EQ(a.mean_power_w, b.mean_power_w);
  EXPECT_EQ(a.mean_v_WB, b.mean_v_WB);
}

TEST(SteadyFlightTest, BadSettingsAreRejected) {
  SteadyFlightSettings s;
  s.window_s = 0.5;
  EXPECT_THROW(FlySteady(Shipped(), core::Vec3::Zero(), s), std::invalid_argument);
  s = SteadyFlightSettings{};
  s.settle_s = 2.5;
  EXPECT_THROW(FlySteady(Shipped(), core::Vec3::Zero(), s), std::invalid_argument);
  s = SteadyFlightSettings{};
  s.physics_hz = 10.0;
  EXPECT_THROW(FlySteady(Shipped(), core::Vec3::Zero(), s), std::invalid_argument);
}

TEST(SteadyFlightTest, ACrashIsARunError) {
  // Launched 2 m up and sinking at the 3 m/s descent limit for 30 s: it reaches the ground.
  SteadyFlightSettings s;
  s.start_altitude_m = 2.0;
  EXPECT_THROW(FlySteady(Shipped(), core::Vec3(0.0, 0.0, -3.0), s), core::RunError);
}

}  // namespace
}  // namespace firetrack::sim
