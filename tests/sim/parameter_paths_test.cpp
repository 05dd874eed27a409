// Parameter paths (sim/parameter_paths): a scenario's and an airframe's numbers by YAML key
// path, in the key's unit; out-of-range values, unknown paths and keys that are not
// numbers are std::invalid_argument naming path, range and value.

#include "sim/parameter_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/job.hpp"
#include "sim/pack_mass.hpp"

namespace firetrack::sim {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // the readers' degrees -> radians

/// The message of the std::invalid_argument `f` throws; "no exception" if none.
std::string Rejection(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

void ExpectMentions(const std::string& message, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << message << "' lacks '" << part << "'";
  }
}

TEST(ScenarioPathsTest, SetValuesLandInTheirFieldsAndReadBack) {
  Scenario s;
  SetScenarioValue(s, "fire.wind_speed_mps", 7.25);
  EXPECT_EQ(s.fire.wind_speed_mps, 7.25);
  EXPECT_EQ(ScenarioValue(s, "fire.wind_speed_mps"), 7.25);
  SetScenarioValue(s, "fleet.uav_count", 8);
  EXPECT_EQ(s.fleet.uav_count, 8);
  SetScenarioValue(s, "seed", 42);
  EXPECT_EQ(s.fire.seed, 42u);
  SetScenarioValue(s, "dt_s", 0.5);
  EXPECT_EQ(s.dt_s, 0.5);
  SetScenarioValue(s, "rigid_body.wind_on_uav_scale", 0.0);
  EXPECT_EQ(s.rigid_body.wind_on_uav_scale, 0.0);
  SetScenarioValue(s, "aoi.size_y_m", 1500);
  EXPECT_EQ(s.aoi.size_y_m, 1500.0);
}

TEST(ScenarioPathsTest, DegreesAreStoredAsTheReaderStoresThemAndNormalised) {
  Scenario s;
  SetScenarioValue(s, "fire.wind_direction_deg", 30.0);
  EXPECT_EQ(s.fire.wind_direction_rad, 30.0 * kRadPerDeg);  // the same bits as the reader's product
  EXPECT_NEAR(ScenarioValue(s, "fire.wind_direction_deg"), 30.0, 1e-12);
  SetScenarioValue(s, "fire.wind_direction_deg", -330.0);  // one turn less: the same direction
  EXPECT_EQ(s.fire.wind_direction_rad, 30.0 * kRadPerDeg);
  SetScenarioValue(s, "fire.wind_direction_deg", 720.0);
  EXPECT_EQ(s.fire.wind_direction_rad, 0.0);
}

TEST(ScenarioPathsTest, AChoiceIsItsIndexAndAPointItsElements) {
  Scenario s;
  EXPECT_EQ(ScenarioValue(s, "control.boundary_target"), 0.0);  // nearest
  SetScenarioValue(s, "control.boundary_target", 1);
  EXPECT_EQ(s.control.boundary_target, control::BoundaryTarget::kCentroid);
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "control.boundary_target", 2); }),
                 {"control.boundary_target", "0 nearest, 1 centroid", "got 2"});
  EXPECT_NE(Rejection([&] { SetScenarioValue(s, "control.boundary_target", 0.5); }), "no exception");
  // Giving the launch centre stops the launch at the ignition centre, as in a file.
  ASSERT_TRUE(s.fleet.launch_at_ignition);
  SetScenarioValue(s, "fleet.launch_center_m[1]", 600.0);
  EXPECT_EQ(s.fleet.launch_center_m.y(), 600.0);
  EXPECT_FALSE(s.fleet.launch_at_ignition);
  EXPECT_EQ(ScenarioValue(s, "fire.ignition_center_m[0]"), 1000.0);
}

TEST(ScenarioPathsTest, OutOfRangeValuesAreRejectedNamingPathRangeAndValueAndChangeNothing) {
  Scenario s;
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "fire.wind_speed_mps", 31.0); }),
                 {"fire.wind_speed_mps", "[0, 30]", "31"});
  EXPECT_EQ(s.fire.wind_speed_mps, 5.0);
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "fleet.uav_count", 201); }), {"fleet.uav_count", "[1, 200]", "201"});
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "fleet.uav_count", 7.5); }), {"integer", "7.5"});
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "dt_s", 0.0); }), {"dt_s", "[0.01, 60]", "got 0"});
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "energy.hover_energy_j", std::nan("")); }),
                 {"energy.hover_energy_j", "nan"});
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "seed", -1); }), {"seed", "2^64 - 1"});
  EXPECT_EQ(s.fleet.uav_count, 15);
  EXPECT_EQ(s.dt_s, 1.0);
}

TEST(ScenarioPathsTest, UnknownPathsAndKeysThatAreNotNumbersAreRejected) {
  Scenario s;
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "fire.wind", 1.0); }), {"fire.wind", "unknown"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "scenario.fire.wind_speed_mps"); }), {"unknown"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "name"); }), {"'name'", "not a number"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "fire.sources"); }), {"fire.sources", "not a number"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "fleet.launch_center_m"); }), {"fleet.launch_center_m[0]"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "fleet.launch_center_m[2]"); }), {"[0, 1]"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "fleet.uav_count[0]"); }), {"one number"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "fleet.launch_center_m[x]"); }), {"malformed"});
  EXPECT_THROW(ScenarioKeyInfo("fire.windspeed"), std::invalid_argument);
}

TEST(ScenarioPathsTest, KeyInfoGivesUnitRangeAndMeaning) {
  const core::ParamKeyInfo wind = ScenarioKeyInfo("fire.wind_speed_mps");
  EXPECT_EQ(wind.unit, "m/s");
  EXPECT_EQ(wind.range.lo, 0.0);
  EXPECT_EQ(wind.range.hi, 30.0);
  EXPECT_FALSE(wind.range.lo_open);
  EXPECT_FALSE(wind.range.hi_open);
  EXPECT_FALSE(wind.meaning.empty());
  EXPECT_TRUE(wind.Accepts(30.0));
  EXPECT_FALSE(wind.Accepts(30.5));
  const core::ParamKeyInfo target = ScenarioKeyInfo("control.boundary_target");
  EXPECT_EQ(target.kind, core::ParamKind::kChoice);
  EXPECT_EQ(target.choices, (std::vector<std::string>{"nearest", "centroid"}));
  EXPECT_EQ(ScenarioKeyInfo("fire.wind_direction_deg").unit, "deg");
}

TEST(ScenarioPathsTest, NestedWindKeysAreReachedByTheirWholePath) {
  Scenario s;
  SetScenarioValue(s, "rigid_body.turbulence.w20_mps", 7.5);
  EXPECT_EQ(s.rigid_body.turbulence.w20_mps, 7.5);
  EXPECT_EQ(ScenarioValue(s, "rigid_body.turbulence.w20_mps"), 7.5);
  SetScenarioChoice(s, "rigid_body.shear.law", "power");
  EXPECT_EQ(s.rigid_body.shear.law, wind::ShearLaw::kPower);
  SetScenarioValue(s, "rigid_body.shear.reference_height_m", 30.0);
  SetScenarioValue(s, "rigid_body.shear.exponent", 0.25);
  EXPECT_EQ(s.rigid_body.shear.reference_height_m, 30.0);
  EXPECT_EQ(s.rigid_body.shear.exponent, 0.25);
  SetScenarioValue(s, "rigid_body.wind_sample_hz", 400.0);
  EXPECT_EQ(s.rigid_body.wind_sample_hz, 400.0);
  EXPECT_FALSE(ScenarioVerdict(s).has_value());
  EXPECT_EQ(ScenarioKeyInfo("rigid_body.turbulence.w20_mps").unit, "m/s");
  EXPECT_EQ(ScenarioKeyInfo("rigid_body.turbulence.level").choices,
            (std::vector<std::string>{"off", "light", "moderate", "severe"}));
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "rigid_body.turbulence.w20_mps", -1.0); }),
                 {"rigid_body.turbulence.w20_mps", "[0, 100]", "-1"});
  EXPECT_EQ(s.rigid_body.turbulence.w20_mps, 7.5);  // unchanged
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "turbulence.w20_mps", 1.0); }), {"unknown"});
  ExpectMentions(Rejection([&] { ScenarioValue(s, "rigid_body.gusts"); }), {"rigid_body.gusts", "not a number"});
  // A law without its height is the verdict's, naming the nested keys.
  Scenario bare;
  SetScenarioChoice(bare, "rigid_body.shear.law", "log");
  ASSERT_TRUE(ScenarioVerdict(bare).has_value());
  ExpectMentions(ScenarioVerdict(bare)->message, {"rigid_body.shear.reference_height_m"});
}

TEST(ScenarioPathsTest, W20IsRefusedWhileALevelIsGiven) {
  Scenario s;
  SetScenarioChoice(s, "rigid_body.turbulence.level", "moderate");
  ExpectMentions(Rejection([&] { SetScenarioValue(s, "rigid_body.turbulence.w20_mps", 5.0); }),
                 {"'rigid_body.turbulence.w20_mps' cannot be set while rigid_body.turbulence.level is given"});
  EXPECT_EQ(s.rigid_body.turbulence.w20_mps, 0.0);
  // Level off gives w20_mps back.
  SetScenarioChoice(s, "rigid_body.turbulence.level", "off");
  SetScenarioValue(s, "rigid_body.turbulence.w20_mps", 5.0);
  EXPECT_EQ(wind::W20_mps(s.rigid_body.turbulence), 5.0);
}

TEST(AirframePathsTest, SetValuesLandInTheirFieldsAndReadBackBitForBit) {
  Airframe a;
  SetAirframeValue(a, "body.mass_kg", 2.1);
  EXPECT_EQ(a.physics.mass_kg, 2.1);
  EXPECT_EQ(AirframeValue(a, "body.mass_kg"), 2.1);
  SetAirframeValue(a, "rotors.radius_m", 0.17);
  EXPECT_EQ(a.physics.rotor_radius_m, 0.17);
  SetAirframeValue(a, "battery.capacity_ah", 5.2);
  EXPECT_EQ(a.battery.capacity_ah, 5.2);
  SetAirframeValue(a, "battery.series_cells", 4);
  EXPECT_EQ(a.battery.series_cells, 4);
  SetAirframeValue(a, "controller.velocity_xy_p", 2.5);
  EXPECT_EQ(a.controller.velocity_xy_p, 2.5);
  SetAirframeValue(a, "controller.rate_p[2]", 12.0);
  EXPECT_EQ(a.controller.rate_p, core::Vec3(25.0, 25.0, 12.0));
  SetAirframeValue(a, "calibration.climb_rate_mps", 1.5);
  EXPECT_EQ(a.calibration.climb_rate_mps, 1.5);
  SetAirframeValue(a, "controller.velocity_integrator_hold", 0);
  EXPECT_FALSE(a.controller.velocity_integrator_hold);
  SetAirframeValue(a, "controller.max_tilt_deg", 20.0);
  EXPECT_EQ(a.controller.max_tilt_rad, 20.0 * kRadPerDeg);
  EXPECT_NEAR(AirframeValue(a, "controller.max_tilt_deg"), 20.0, 1e-12);
}

TEST(AirframePathsTest, EveryNumberOfTheDefaultAirframeSetToItselfLeavesItUnchanged) {
  // For each numeric key (each element of a list): get, set, get again.
  const Airframe d;
  int keys = 0;
  for (const auto& e : AirframeSchema().entries()) {
    if (e.doc_only || !e.IsNumeric()) continue;
    for (int i = 0; i < e.size; ++i) {
      const std::string path = e.kind == core::ParamKind::kVector ? e.Path() + "[" + std::to_string(i) + "]" : e.Path();
      Airframe a;
      const double v = AirframeValue(a, path);
      if (e.optional && v == 0.0) {
        // Not given (body.dry_mass_kg, battery.specific_energy_wh_per_kg, the loop rates): a
        // path gives a value in range, never "not given".
        EXPECT_THROW(SetAirframeValue(a, path, v), std::invalid_argument) << path;
      } else {
        SetAirframeValue(a, path, v);
        EXPECT_EQ(AirframeValue(a, path), v) << path;
      }
      ++keys;
    }
  }
  // body, rotors, environment: 13 numbers (the dry mass among them) and 3 moments of
  // inertia; controller: 26 numbers (the two loop rates, the setpoint shaping and its four
  // limits among them) and 3 x 3 rate gains; power 5; battery 9; calibration 5.
  EXPECT_EQ(keys, (13 + 3) + (26 + 9) + 5 + 9 + 5);
}

TEST(AirframePathsTest, OutOfRangeValuesAndUnknownPathsAreRejected) {
  Airframe a;
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "controller.rate_roll_pitch_max_deg_s", 1001.0); }),
                 {"controller.rate_roll_pitch_max_deg_s", "[1, 1000]", "1001"});
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "body.mass_kg", 0.0); }), {"body.mass_kg", "[0.01, 1000]", "got 0"});
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "controller.rate_p[0]", 201.0); }),
                 {"controller.rate_p[0]", "[0.001, 200]", "201"});
  EXPECT_EQ(a.controller.rate_p.x(), 25.0);
  ExpectMentions(Rejection([&] { AirframeValue(a, "body.mass"); }), {"body.mass", "unknown"});
  ExpectMentions(Rejection([&] { AirframeValue(a, "mass_kg"); }), {"unknown"});
  ExpectMentions(Rejection([&] { AirframeValue(a, "battery.ocv_curve"); }), {"not a number"});
  ExpectMentions(Rejection([&] { AirframeValue(a, "calibration.free"); }), {"not a number"});
  ExpectMentions(Rejection([&] { AirframeValue(a, "controller.tilt_max_deg"); }), {"unknown"});
  EXPECT_EQ(AirframeKeyInfo("rotors.radius_m").unit, "m");
  EXPECT_FALSE(AirframeKeyInfo("rotors.radius_m").range.lo_open);
  EXPECT_EQ(AirframeKeyInfo("rotors.radius_m").range.lo, 0.005);
  EXPECT_EQ(AirframeKeyInfo("rotors.radius_m").range.hi, 5.0);
}

TEST(AirframePathsTest, ChecksBetweenKeysAreTheVerdictsNotTheSetters) {
  // Each value in range; together they break a rule, which AirframeVerdict names.
  Airframe a;
  SetAirframeValue(a, "body.mass_kg", 5.0);  // 0.9 x 4 x 3.6e-5 x 540^2 = 37.8 N < 49 N
  const core::Verdict heavy = AirframeVerdict(a);
  ASSERT_TRUE(heavy.has_value());
  ExpectMentions(heavy->message, {"cannot hover"});
  EXPECT_NE(std::find(heavy->keys.begin(), heavy->keys.end(), "body.mass_kg"), heavy->keys.end());
  a = Airframe{};
  SetAirframeValue(a, "calibration.climb_rate_mps", 6.0);  // above the 5 m/s ascent limit
  ASSERT_TRUE(AirframeVerdict(a).has_value());
  ExpectMentions(AirframeVerdict(a)->message, {"controller.max_ascent_rate_mps"});
  EXPECT_FALSE(AirframeVerdict(Airframe{}).has_value());

  Scenario s;
  SetScenarioValue(s, "fleet.start_altitude_m", 200.0);  // above the 150 m band
  ASSERT_TRUE(ScenarioVerdict(s).has_value());
  ExpectMentions(ScenarioVerdict(s)->message, {"fleet.start_altitude_m", "[100, 150]"});
  EXPECT_FALSE(ScenarioVerdict(Scenario{}).has_value());
}


TEST(AirframePathsTest, ACoupledTakeOffMassFollowsTheDryMassAndThePack) {
  Airframe a;
  SetAirframeValue(a, "battery.specific_energy_wh_per_kg", 175.0);  // alone it changes no mass
  EXPECT_EQ(a.physics.mass_kg, core::AirframeParams{}.mass_kg);
  EXPECT_EQ(AirframePathProblem(a, "body.mass_kg"), "");
  SetAirframeValue(a, "body.dry_mass_kg", 1.2);
  const double pack_kg = 1e6 / (3600.0 * 175.0);  // the default pack stores 1e6 J
  EXPECT_NEAR(a.physics.mass_kg, 1.2 + pack_kg, 1e-12);
  EXPECT_EQ(a.physics.mass_kg, TakeOffMass_kg(a));
  EXPECT_FALSE(AirframeVerdict(a).has_value());
  // A study's override on a copy: twice the capacity, twice the pack's mass.
  Airframe bigger = a;
  ApplyAirframeOverride({"airframe.battery.capacity_ah", 2.0 * a.battery.capacity_ah}, bigger);
  EXPECT_NEAR(bigger.physics.mass_kg, 1.2 + 2.0 * pack_kg, 1e-12);
  ApplyAirframeOverride({"airframe.body.dry_mass_kg", 1.0}, bigger);
  EXPECT_NEAR(bigger.physics.mass_kg, 1.0 + 2.0 * pack_kg, 1e-12);
  ApplyAirframeOverride({"airframe.battery.series_cells", 3}, bigger);  // half the voltage, half the energy
  EXPECT_NEAR(bigger.physics.mass_kg, 1.0 + pack_kg, 1e-12);
  ApplyAirframeOverride({"airframe.battery.specific_energy_wh_per_kg", 350.0}, bigger);
  EXPECT_NEAR(bigger.physics.mass_kg, 1.0 + 0.5 * pack_kg, 1e-12);
  // A bigger pack costs lift, which the checks between keys see: 1.2 kg + 4 x 1.59 kg.
  Airframe heavy = a;
  SetAirframeValue(heavy, "battery.capacity_ah", 4.0 * a.battery.capacity_ah);
  ASSERT_TRUE(AirframeVerdict(heavy).has_value());
  ExpectMentions(AirframeVerdict(heavy)->message, {"cannot hover", "(body.dry_mass_kg + pack mass) x g"});
  // The take-off mass is derived: a path cannot set it, and sets nothing.
  ExpectMentions(AirframePathProblem(a, "body.mass_kg"), {"body.mass_kg", "body.dry_mass_kg"});
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "body.mass_kg", 2.0); }),
                 {"'body.mass_kg' cannot be set while body.dry_mass_kg is given"});
  ExpectMentions(Rejection([&] { ApplyAirframeOverride({"airframe.body.mass_kg", 2.0}, a); }), {"body.dry_mass_kg"});
  EXPECT_NEAR(a.physics.mass_kg, 1.2 + pack_kg, 1e-12);
  // A stale mass is caught: the struct's verdict recomputes it.
  a.physics.mass_kg = 2.0;
  ASSERT_TRUE(AirframeVerdict(a).has_value());
  ExpectMentions(AirframeVerdict(a)->message, {"body.mass_kg must be body.dry_mass_kg + pack mass"});
}

TEST(AirframePathsTest, ADryMassNeedsASpecificEnergy) {
  Airframe a;
  SetAirframeValue(a, "body.dry_mass_kg", 1.2);
  EXPECT_EQ(a.physics.mass_kg, core::AirframeParams{}.mass_kg);  // nothing to add yet
  ASSERT_TRUE(AirframeVerdict(a).has_value());
  EXPECT_EQ(AirframeVerdict(a)->keys,
            (std::vector<std::string>{"body.dry_mass_kg", "battery.specific_energy_wh_per_kg"}));
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "body.dry_mass_kg", 0.0); }), {"[0.01, 999]", "got 0"});
  ExpectMentions(Rejection([&] { SetAirframeValue(a, "battery.specific_energy_wh_per_kg", 0.17); }),
                 {"battery.specific_energy_wh_per_kg", "[10, 1000]"});
}

}  // namespace
}  // namespace firetrack::sim
