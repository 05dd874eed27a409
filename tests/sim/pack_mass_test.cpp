// The pack-mass coupling (sim/pack_mass.hpp): the implied pack mass against a hand
// computation, the shipped paper-quad's heavy pack, and the shipped consistent-quad, whose
// take-off mass is its parts list plus its pack, flying inside its rotors' limits.

#include "sim/pack_mass.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/config_reader.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::sim {
namespace {

constexpr double kStoredJ = 1e6;        // both shipped packs store the paper's 1 MJ
constexpr double kJoulesPerWh = 3600.0;

TEST(PackMassTest, ThePaperQuadsPackWouldOutweighEightyPercentOfItsTakeOffMass) {
  const Airframe a = config::ReadAirframe("paper-quad");
  const PackMass p = ImpliedPackMass(a);
  EXPECT_NEAR(p.stored_energy_j, kStoredJ, 1e-6);
  EXPECT_TRUE(p.assumed);  // paper-quad gives no specific energy
  EXPECT_FALSE(p.coupled);
  EXPECT_EQ(p.specific_energy_wh_per_kg, kDefaultPackSpecificEnergy_wh_per_kg);
  EXPECT_NEAR(p.pack_mass_kg, kStoredJ / kJoulesPerWh / 175.0, 1e-9);  // 1.5873 kg
  EXPECT_EQ(p.take_off_mass_kg, a.physics.mass_kg);
  EXPECT_NEAR(p.share(), 1.5873015873 / 1.8218856335, 1e-9);  // 87.1 %
  EXPECT_TRUE(p.heavy());
  EXPECT_NE(PackMassWarning(p).find("87.1 %"), std::string::npos) << PackMassWarning(p);
  EXPECT_NE(PackMassLine(p).find("warning"), std::string::npos) << PackMassLine(p);
  // Its mass is body.mass_kg, untouched.
  EXPECT_EQ(TakeOffMass_kg(a), a.physics.mass_kg);
  EXPECT_EQ(a.physics.mass_kg, core::AirframeParams{}.mass_kg);
}

TEST(PackMassTest, TheConsistentQuadTakesOffWithItsPartsAndItsPack) {
  const Airframe a = config::ReadAirframe("consistent-quad");
  const PackMass p = ImpliedPackMass(a);
  const double pack_kg = kStoredJ / kJoulesPerWh / 175.0;
  EXPECT_TRUE(p.coupled);
  EXPECT_FALSE(p.assumed);
  EXPECT_EQ(a.physics.dry_mass_kg, 1.227);  // the parts list in the file's comments
  EXPECT_NEAR(p.pack_mass_kg, pack_kg, 1e-9);
  EXPECT_NEAR(a.physics.mass_kg, 1.227 + pack_kg, 1e-9);  // 2.814 kg
  EXPECT_FALSE(p.heavy());                                 // 56 %
  EXPECT_EQ(PackMassWarning(p), "");
  // Paper-quad's rotors, controller, power model and pack.
  const Airframe paper = config::ReadAirframe("paper-quad");
  EXPECT_EQ(a.physics.rotor_radius_m, paper.physics.rotor_radius_m);
  EXPECT_EQ(a.physics.thrust_coefficient, paper.physics.thrust_coefficient);
  EXPECT_EQ(a.physics.rotor_speed_max_rad_s, paper.physics.rotor_speed_max_rad_s);
  EXPECT_EQ(a.controller.thrust_max_fraction, paper.controller.thrust_max_fraction);
  EXPECT_EQ(a.power.electrical_efficiency, paper.power.electrical_efficiency);
  EXPECT_EQ(a.battery.capacity_ah, paper.battery.capacity_ah);
  EXPECT_EQ(a.calibration.climb_rate_mps, paper.calibration.climb_rate_mps);
  // It flies: hover at 438 rad/s of 540; the 0.9 collective ceiling lifts 1.37 x its
  // weight, full speed 1.52 x (a limited margin, docs/model.md "Pack mass").
  const double weight_n = a.physics.mass_kg * core::kGravity;
  const double full_n = 4.0 * a.physics.RotorThrust_n(a.physics.rotor_speed_max_rad_s);
  EXPECT_NEAR(a.physics.HoverRotorSpeed_rad_s(), 437.9, 0.1);
  EXPECT_LT(a.physics.HoverRotorSpeed_rad_s(), a.physics.rotor_speed_max_rad_s);
  EXPECT_NEAR(full_n / weight_n, 1.52, 0.005);
  EXPECT_NEAR(a.controller.thrust_max_fraction * full_n / weight_n, 1.37, 0.005);
  EXPECT_FALSE(AirframeVerdict(a).has_value());
}

TEST(PackMassTest, TheConsistentQuadsSteadyFlightsStayInsideItsRotorLimits) {
  const Airframe a = config::ReadAirframe("consistent-quad");
  const std::vector<SteadyFlightResult> flights = FlyCalibrationRegimes(a, SteadyFlightSettings{});
  const std::vector<double> model_w = ModelCalibrationPowers_w(a);
  ASSERT_EQ(flights.size(), 3u);
  for (std::size_t i = 0; i < flights.size(); ++i) {
    EXPECT_FALSE(flights[i].crashed) << i;
    EXPECT_LT(flights[i].mean_rotor_speed_rad_s, a.physics.rotor_speed_max_rad_s) << i;
    EXPECT_NEAR(flights[i].mean_power_w, model_w[i], 1e-3 * model_w[i]) << i;  // Bullet meets the analytic model
    // Every regime costs far more than the paper's constants for the 1.82 kg paper-quad.
    EXPECT_GT(flights[i].mean_power_w, 1.5 * RegimeTarget_w(a, static_cast<CalibrationRegime>(i))) << i;
  }
  EXPECT_NEAR(flights[0].mean_rotor_speed_rad_s, a.physics.HoverRotorSpeed_rad_s(), 0.01);
}

TEST(PackMassTest, TheTakeOffMassIsTheDryMassPlusStoredEnergyOverSpecificEnergy) {
  Airframe a;
  a.physics.dry_mass_kg = 1.0;
  a.battery.specific_energy_wh_per_kg = 200.0;
  ResolvePackMass(a);
  EXPECT_NEAR(a.physics.mass_kg, 1.0 + kStoredJ / kJoulesPerWh / 200.0, 1e-12);  // 1 + 1.3889 kg
  EXPECT_FALSE(PackMassVerdict(a).has_value());
  a.battery.specific_energy_wh_per_kg = 0.0;  // not given: the mass cannot be resolved
  EXPECT_TRUE(PackMassVerdict(a).has_value());
  // Too heavy for body.mass_kg's range.
  Airframe b;
  b.physics.dry_mass_kg = 999.0;
  b.battery.specific_energy_wh_per_kg = 175.0;
  ResolvePackMass(b);
  ASSERT_TRUE(PackMassVerdict(b).has_value());
  EXPECT_NE(PackMassVerdict(b)->message.find("[0.01, 1000]"), std::string::npos) << PackMassVerdict(b)->message;
  // Without a dry mass nothing changes, whatever the specific energy.
  Airframe c;
  c.battery.specific_energy_wh_per_kg = 150.0;
  ResolvePackMass(c);
  EXPECT_EQ(c.physics.mass_kg, core::AirframeParams{}.mass_kg);
  EXPECT_NEAR(ImpliedPackMass(c).pack_mass_kg, kStoredJ / kJoulesPerWh / 150.0, 1e-9);  // 1.852 kg
}

}  // namespace
}  // namespace firetrack::sim
