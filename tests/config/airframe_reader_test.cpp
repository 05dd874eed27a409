// The airframe file's body, rotors, environment and controller sections
// (config/airframe_reader.cpp): the shipped airframe, units, renamed keys, bad values and the
// checks between keys.

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/error.hpp"
#include "energy/battery_params.hpp"
#include "energy/rotor_power_params.hpp"
#include "config/config_reader.hpp"
#include "tests/config/input_error_support.hpp"

namespace firetrack::config {
namespace {

using reader_test::CatchInputError;
using reader_test::ExpectAt;
using reader_test::ScenarioError;
using reader_test::AirframeError;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(AirframeTest, TheShippedAirframeIsTheDocumentedDefault) {
  // The struct defaults and paper-quad.yaml must not drift apart: docs/configuration.md
  // lists the defaults, the file documents where each value comes from.
  const sim::Airframe a = ReadAirframe("paper-quad");
  const core::AirframeParams d;
  const control::CascadeParams c;
  EXPECT_EQ(a.name, "paper-quad");
  EXPECT_EQ(a.physics.mass_kg, d.mass_kg);
  EXPECT_EQ(a.physics.inertia_kg_m2, d.inertia_kg_m2);
  EXPECT_EQ(a.physics.arm_length_m, d.arm_length_m);
  EXPECT_EQ(a.physics.rotor_radius_m, d.rotor_radius_m);
  EXPECT_EQ(a.physics.thrust_coefficient, d.thrust_coefficient);
  EXPECT_EQ(a.physics.torque_coefficient, d.torque_coefficient);
  EXPECT_EQ(a.physics.motor_time_constant_s, d.motor_time_constant_s);
  EXPECT_EQ(a.physics.rotor_speed_min_rad_s, d.rotor_speed_min_rad_s);
  EXPECT_EQ(a.physics.rotor_speed_max_rad_s, d.rotor_speed_max_rad_s);
  EXPECT_EQ(a.physics.drag_area_side_m2, d.drag_area_side_m2);
  EXPECT_EQ(a.physics.drag_area_top_m2, d.drag_area_top_m2);
  EXPECT_EQ(a.physics.collision_radius_m, d.collision_radius_m);
  EXPECT_EQ(a.physics.air_density_kg_m3, d.air_density_kg_m3);
  EXPECT_EQ(a.controller.velocity_xy_p, c.velocity_xy_p);
  EXPECT_EQ(a.controller.velocity_xy_i, c.velocity_xy_i);
  EXPECT_EQ(a.controller.velocity_z_p, c.velocity_z_p);
  EXPECT_EQ(a.controller.velocity_z_i, c.velocity_z_i);
  EXPECT_EQ(a.controller.velocity_integrator_max_mps2, c.velocity_integrator_max_mps2);
  EXPECT_EQ(a.controller.velocity_integrator_hold, c.velocity_integrator_hold);
  EXPECT_NEAR(a.controller.max_tilt_rad, c.max_tilt_rad, 1e-15);
  EXPECT_EQ(a.controller.thrust_max_fraction, c.thrust_max_fraction);
  EXPECT_EQ(a.controller.attitude_roll_pitch_p, c.attitude_roll_pitch_p);
  EXPECT_NEAR(a.controller.rate_roll_pitch_max_rad_s, c.rate_roll_pitch_max_rad_s, 1e-15);
  EXPECT_EQ(a.controller.rate_p, c.rate_p);
  EXPECT_EQ(a.controller.rate_i, c.rate_i);
  EXPECT_EQ(a.controller.rate_d, c.rate_d);
  // Shaped as PX4's auto modes, with PX4's limits (the struct's default is `none`).
  EXPECT_EQ(a.controller.setpoint_shaping, control::SetpointShaping::kJerkLimited);
  EXPECT_EQ(a.controller.max_accel_hor_mps2, c.max_accel_hor_mps2);
  EXPECT_EQ(a.controller.max_jerk_mps3, c.max_jerk_mps3);
  EXPECT_EQ(a.controller.max_accel_up_mps2, c.max_accel_up_mps2);
  EXPECT_EQ(a.controller.max_accel_down_mps2, c.max_accel_down_mps2);
  const energy::RotorPowerParams pw;
  EXPECT_EQ(a.power.induced_power_factor, pw.induced_power_factor);
  EXPECT_EQ(a.power.profile_drag_coefficient, pw.profile_drag_coefficient);
  EXPECT_EQ(a.power.solidity, pw.solidity);
  EXPECT_EQ(a.power.electrical_efficiency, pw.electrical_efficiency);
  EXPECT_EQ(a.power.avionics_power_w, pw.avionics_power_w);
  const energy::BatteryParams b;
  EXPECT_EQ(a.battery.series_cells, b.series_cells);
  EXPECT_EQ(a.battery.capacity_ah, b.capacity_ah);
  EXPECT_EQ(a.battery.r0_ohm, b.r0_ohm);
  EXPECT_EQ(a.battery.r1_ohm, b.r1_ohm);
  EXPECT_EQ(a.battery.c1_f, b.c1_f);
  EXPECT_EQ(a.battery.cutoff_cell_v, b.cutoff_cell_v);
  EXPECT_EQ(a.battery.soc_floor, b.soc_floor);
  EXPECT_EQ(a.battery.initial_soc, b.initial_soc);
  ASSERT_EQ(a.battery.ocv_curve.size(), b.ocv_curve.size());
  for (std::size_t i = 0; i < b.ocv_curve.size(); ++i) {
    EXPECT_EQ(a.battery.ocv_curve[i].soc, b.ocv_curve[i].soc) << i;
    EXPECT_EQ(a.battery.ocv_curve[i].cell_v, b.ocv_curve[i].cell_v) << i;
  }
  const sim::CalibrationSettings cal;
  EXPECT_EQ(a.calibration.hover_target_w, cal.hover_target_w);
  EXPECT_EQ(a.calibration.climb_target_w, cal.climb_target_w);
  EXPECT_EQ(a.calibration.level_target_w, cal.level_target_w);
  EXPECT_EQ(a.calibration.climb_rate_mps, cal.climb_rate_mps);
  EXPECT_EQ(a.calibration.level_speed_mps, cal.level_speed_mps);
  EXPECT_EQ(a.calibration.free, cal.free);
  // Hover: w = sqrt(m g / (4 k_f)) = sqrt(1.82189 x 9.81 / 1.44e-4) = 352.30 rad/s.
  EXPECT_NEAR(a.physics.HoverRotorSpeed_rad_s(), 352.30, 0.01);
}

TEST(AirframeTest, ReadsDegreesAndBooleans) {
  const sim::Airframe a = ParseAirframe(
      "name: x\ncontroller:\n  max_tilt_deg: 20\n  rate_yaw_max_deg_s: 90\n  velocity_integrator_hold: false\n",
      "a.yaml");
  EXPECT_NEAR(a.controller.max_tilt_rad, 20.0 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(a.controller.rate_yaw_max_rad_s, 90.0 * kRadPerDeg, 1e-15);
  EXPECT_FALSE(a.controller.velocity_integrator_hold);
}

TEST(AirframeTest, ARenamedKeyIsAnErrorThatNamesTheNewKey) {
  // Old keys go without a deprecation period (docs/configuration.md, "Renamed keys").
  const core::InputError e = AirframeError("name: x\ncontroller:\n  velocity_xy_p: 3\n  tilt_max_deg: 30\n");
  EXPECT_EQ(std::string(e.what()), "a.yaml:4: key 'controller.tilt_max_deg': unknown key 'tilt_max_deg'; renamed 'max_tilt_deg'");
  // A key of that name elsewhere is only unknown.
  ExpectAt(AirframeError("name: x\nbody:\n  tilt_max_deg: 30\n"), "a.yaml", 3, "body.tilt_max_deg", "allowed keys");
}

TEST(AirframeTest, BadValuesNameFileLineAndKey) {
  ExpectAt(AirframeError("name: x\nbody:\n  mass_kg: -1\n"), "a.yaml", 3, "body.mass_kg", "[0.01, 1000]");
  ExpectAt(AirframeError("name: x\nrotors:\n  radius_m: .nan\n"), "a.yaml", 3, "rotors.radius_m", "");
  ExpectAt(AirframeError("name: x\nbody:\n  masss_kg: 2\n"), "a.yaml", 3, "body.masss_kg", "unknown key");
  ExpectAt(AirframeError("name: x\nbody:\n  inertia_kg_m2: [0.02, 0.02]\n"), "a.yaml", 3,
           "body.inertia_kg_m2", "3");
  ExpectAt(AirframeError("name: x\ncontroller:\n  velocity_integrator_hold: yes\n"), "a.yaml", 3,
           "controller.velocity_integrator_hold", "must be one of false, true, got 'yes'");
  ExpectAt(AirframeError("body:\n  mass_kg: 2\n"), "a.yaml", 1, "name", "missing");
}

TEST(AirframeTest, PhysicallyImpossibleAirframesAreRejected) {
  // Too heavy to hover: 0.9 x 4 x 3.6e-5 x 540^2 = 37.8 N < 5 kg x g.
  ExpectAt(AirframeError("name: x\nbody:\n  mass_kg: 5\n"), "a.yaml", 3, "body.mass_kg", "cannot hover");
  // Idle thrust 4 x 3.6e-5 x 400^2 = 23 N carries more than 1.81 kg: it could never descend.
  ExpectAt(AirframeError("name: x\nrotors:\n  speed_min_rad_s: 400\n"), "a.yaml", 3,
           "rotors.speed_min_rad_s", "cannot descend");
  ExpectAt(AirframeError("name: x\nrotors:\n  speed_min_rad_s: 600\n"), "a.yaml", 3,
           "rotors.speed_min_rad_s", "speed_min_rad_s < rotors.speed_max_rad_s");
  ExpectAt(AirframeError("name: x\nbody:\n  inertia_kg_m2: [0.01, 0.01, 0.05]\n"), "a.yaml", 3,
           "body.inertia_kg_m2", "triangle");
  ExpectAt(AirframeError("name: x\nrotors:\n  radius_m: 0.3\n"), "a.yaml", 3, "rotors.radius_m", "overlap");
  ExpectAt(AirframeError("name: x\ncontroller:\n  thrust_min_fraction: 0.95\n"), "a.yaml", 3,
           "controller.thrust_min_fraction", "thrust_min_fraction < controller.thrust_max_fraction");
}

TEST(AirframeTest, ADryMassAndASpecificEnergyGiveTheTakeOffMass) {
  // The default pack stores 1e6 J: at 160 Wh/kg it weighs 1e6 / (3600 x 160) = 1.736 kg.
  const double pack_kg = 1e6 / (3600.0 * 160.0);
  const sim::Airframe a =
      ParseAirframe("name: x\nbody:\n  dry_mass_kg: 1.2\nbattery:\n  specific_energy_wh_per_kg: 160\n", "a.yaml");
  EXPECT_EQ(a.physics.dry_mass_kg, 1.2);
  EXPECT_EQ(a.battery.specific_energy_wh_per_kg, 160.0);
  EXPECT_NEAR(a.physics.mass_kg, 1.2 + pack_kg, 1e-12);
  // In any order of the sections, and with a bigger pack a heavier airframe.
  const sim::Airframe b =
      ParseAirframe("name: x\nbattery:\n  specific_energy_wh_per_kg: 160\n  capacity_ah: 15\nbody:\n  dry_mass_kg: 1.2\n",
                    "a.yaml");
  EXPECT_NEAR(b.physics.mass_kg, 1.2 + pack_kg * 15.0 / a.battery.capacity_ah, 1e-9);
  // A specific energy alone, or no key at all, keeps body.mass_kg.
  const double paper_kg = core::AirframeParams{}.mass_kg;
  EXPECT_EQ(ParseAirframe("name: x\nbattery:\n  specific_energy_wh_per_kg: 160\n", "a.yaml").physics.mass_kg, paper_kg);
  EXPECT_EQ(ParseAirframe("name: x\n", "a.yaml").physics.dry_mass_kg, 0.0);
}

TEST(AirframeTest, ACoupledMassRefusesMassKgAndNeedsASpecificEnergy) {
  const std::string energy = "battery:\n  specific_energy_wh_per_kg: 175\n";
  // Both masses: the later one is named.
  ExpectAt(AirframeError("name: x\nbody:\n  mass_kg: 2\n  dry_mass_kg: 1.2\n" + energy), "a.yaml", 4,
           "body.dry_mass_kg", "give body.mass_kg or body.dry_mass_kg, not both");
  ExpectAt(AirframeError("name: x\nbody:\n  dry_mass_kg: 1.2\n  mass_kg: 2\n" + energy), "a.yaml", 4, "body.mass_kg",
           "not both");
  ExpectAt(AirframeError("name: x\nbody:\n  dry_mass_kg: 1.2\n"), "a.yaml", 3, "body.dry_mass_kg",
           "body.dry_mass_kg needs battery.specific_energy_wh_per_kg");
  ExpectAt(AirframeError("name: x\nbody:\n  dry_mass_kg: 0\n"), "a.yaml", 3, "body.dry_mass_kg", "[0.01, 999]");
  ExpectAt(AirframeError("name: x\nbattery:\n  specific_energy_wh_per_kg: 0.17\n"), "a.yaml", 3,
           "battery.specific_energy_wh_per_kg", "[10, 1000]");
  // The checks that weigh the airframe see the coupled mass: 3 kg + 1.59 kg of pack is
  // 45 N, more than the 37.8 N the controller's ceiling lifts.
  ExpectAt(AirframeError("name: x\nbody:\n  dry_mass_kg: 3\n" + energy), "a.yaml", 3, "body.dry_mass_kg",
           "the airframe cannot hover");
  ExpectAt(AirframeError("name: x\nbody:\n  dry_mass_kg: 999\n" + energy), "a.yaml", 5,
           "battery.specific_energy_wh_per_kg", "must be in body.mass_kg's range [0.01, 1000]");
}

TEST(AirframeTest, ScenarioRigidBodySectionIsReadAndChecked) {
  const sim::Scenario s = ParseScenario(
      "name: x\nrigid_body:\n  airframe: paper-quad\n  physics_hz: 1000\n  wind_on_uav_scale: 0.5\n", "s.yaml");
  EXPECT_EQ(s.rigid_body.airframe, "paper-quad");
  EXPECT_EQ(s.rigid_body.physics_hz, 1000.0);
  EXPECT_EQ(s.rigid_body.wind_on_uav_scale, 0.5);
  ExpectAt(ScenarioError("name: x\nrigid_body:\n  physics_hz: 10\n"), "s.yaml", 3, "rigid_body.physics_hz",
           "[50, 10000]");
}

TEST(AirframeTest, AScenarioNamingAMissingAirframeIsRefusedNamingBoth) {
  // In a kinematic run too: the scenario is read whole, and the airframe is part of it.
  ExpectAt(ScenarioError("name: x\nsteps: 5\nrigid_body:\n  airframe: no-such-quad.yaml\n"), "s.yaml", 4,
           "rigid_body.airframe", "no-such-quad.yaml: cannot open file");
}

TEST(AirframeTest, UnknownAirframeNameListsTheKnownOnes) {
  const core::InputError e = CatchInputError([] { ReadAirframe("no-such-quad"); });
  EXPECT_NE(std::string(e.what()).find("paper-quad"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace firetrack::config
