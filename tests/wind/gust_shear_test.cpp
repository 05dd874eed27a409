// Discrete 1-cosine gusts and the mean wind's shear (wind/wind_params, wind/wind_field;
// docs/model.md "Wind"): the gust shape at the issue's points (hand-evaluated: 1.75 (1 -
// cos(pi x / 120))), the distance a gust has travelled past a UAV (V dt from its start, V
// the UAV's airspeed), its axes, and the power and log laws at heights evaluated by hand
// (mpmath, 30 digits).

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>

#include "wind/wind_field.hpp"
#include "wind/wind_params.hpp"

namespace firetrack::wind {
namespace {

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------
// Gust shape

TEST(GustTest, TheOneMinusCosineShapeHasTheIssuesValues) {
  // d_m = 120 m, v_m = 3.5 m/s: 0.5126, 1.75, 2.9874, 3.5 m/s at x = 30, 60, 90, 120 m.
  EXPECT_NEAR(OneMinusCosineGust(30.0, 120.0, 3.5), 0.5126, 5e-5);
  EXPECT_NEAR(OneMinusCosineGust(60.0, 120.0, 3.5), 1.75, 5e-5);
  EXPECT_NEAR(OneMinusCosineGust(90.0, 120.0, 3.5), 2.9874, 5e-5);
  EXPECT_NEAR(OneMinusCosineGust(120.0, 120.0, 3.5), 3.5, 5e-5);
  EXPECT_NEAR(OneMinusCosineGust(30.0, 120.0, 3.5), 0.512563132923542, 1e-14);  // mpmath
  // Nothing before it, v_m beyond it (a step gust), any sign.
  for (const double x : {-1e6, -1.0, 0.0}) EXPECT_EQ(OneMinusCosineGust(x, 120.0, 3.5), 0.0) << x;
  for (const double x : {120.0, 120.5, 1e6}) EXPECT_EQ(OneMinusCosineGust(x, 120.0, 3.5), 3.5) << x;
  EXPECT_NEAR(OneMinusCosineGust(90.0, 120.0, -3.5), -2.9874, 5e-5);
}

// ---------------------------------------------------------------------------------------
// Gusts through the wind field

constexpr double kDt_s = 0.02;  // 50 Hz samples
const core::Vec3 kHigh_W(0.0, 0.0, 100.0);

GustParams Gust(double start_s, const core::Vec3& amplitude_mps, double length_m = 120.0) {
  GustParams g;
  g.start_s = start_s;
  g.length_m = length_m;
  g.amplitude_mps = amplitude_mps;
  return g;
}

WindFieldParams MeanWind(const core::Vec3& mean_W, double direction_rad) {
  WindFieldParams p;
  p.mean_W = mean_W;
  p.mean_direction_rad = direction_rad;
  return p;
}

// Samples UAV 0 at t = k dt, k = 0, 1, ..., and returns the parts at the first t >= until_s.
WindParts SampleUntil(WindField& field, double until_s, const core::Vec3& v_WB = core::Vec3::Zero(),
                      const core::Vec3& p_WB = kHigh_W) {
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * kDt_s;
    const WindParts w = field.SampleParts(0, p_WB, v_WB, t, kDt_s);
    if (t >= until_s - 1e-9) return w;
  }
}

TEST(GustTest, AHoveringUavInAFiveMetreWindMeetsTheGustAtItsStartAndItGrowsWithFiveMetresASecond) {
  // The air carries the gust past the UAV at V = |mean - v_WB| = 5 m/s from start_s = 10 s:
  // x = 30, 60, 90, 120 m at t = 16, 22, 28, 34 s.
  WindFieldParams p = MeanWind(core::Vec3(5.0, 0.0, 0.0), 0.0);
  p.gusts = {Gust(10.0, core::Vec3(3.5, 0.0, 0.0))};
  const double at_s[] = {10.0, 16.0, 22.0, 28.0, 34.0, 50.0};
  const double gust_mps[] = {0.0, 0.5126, 1.75, 2.9874, 3.5, 3.5};
  for (int i = 0; i < 6; ++i) {
    WindField field(p, 1);
    const WindParts w = SampleUntil(field, at_s[i]);
    EXPECT_NEAR(w.gust_W.x(), gust_mps[i], 5e-5) << "t = " << at_s[i];
    EXPECT_NEAR(w.gust_W.y(), 0.0, 1e-15);
    EXPECT_EQ(w.gust_W.z(), 0.0);
    EXPECT_NEAR(w.total_W.x(), 5.0 + gust_mps[i], 5e-5);
    EXPECT_EQ(w.turbulence_W, core::Vec3::Zero());
  }
  // Before its start nothing, at every sample.
  WindField field(p, 1);
  for (int k = 0; k * kDt_s < 10.0 - 1e-9; ++k) {
    EXPECT_EQ(field.SampleParts(0, kHigh_W, core::Vec3::Zero(), k * kDt_s, kDt_s).gust_W, core::Vec3::Zero()) << k;
  }
}

TEST(GustTest, TheDistanceIsTheAirspeedTimesTheTimeSinceTheStartAlsoBetweenSamples) {
  // A UAV flying upwind at 5 m/s in a 5 m/s wind: V = 10 m/s, x = 30 m at t = start + 3 s.
  WindFieldParams p = MeanWind(core::Vec3(5.0, 0.0, 0.0), 0.0);
  p.gusts = {Gust(10.0, core::Vec3(3.5, 0.0, 0.0))};
  {
    WindField field(p, 1);
    EXPECT_NEAR(SampleUntil(field, 13.0, core::Vec3(-5.0, 0.0, 0.0)).gust_W.x(), 0.5126, 5e-5);
  }
  // A start between samples (10.01 s): at t = 16.02 s the air has moved 5 x 6.01 m.
  p.gusts = {Gust(10.01, core::Vec3(3.5, 0.0, 0.0))};
  WindField field(p, 1);
  EXPECT_NEAR(SampleUntil(field, 16.02).gust_W.x(), 1.75 * (1.0 - std::cos(kPi * 30.05 / 120.0)), 1e-9);
  // In still air a hovering UAV moves through the air at the 1 m/s floor: x = 30 m after 30 s.
  WindFieldParams still = MeanWind(core::Vec3::Zero(), 0.0);
  still.gusts = {Gust(10.0, core::Vec3(3.5, 0.0, 0.0))};
  WindField calm(still, 1);
  EXPECT_NEAR(SampleUntil(calm, 40.0).gust_W.x(), 0.5126, 5e-5);
}

TEST(GustTest, AxesAreTheMeanWindsDirectionOrTheGustsOwnThenLeftOfItAndUp) {
  // Mean wind towards +y (90 deg): along = +y, across (left) = -x; amplitudes 3.5, 1, 0.5 at
  // full strength.
  WindFieldParams p = MeanWind(core::Vec3(0.0, 5.0, 0.0), kPi / 2.0);
  p.gusts = {Gust(0.0, core::Vec3(3.5, 1.0, 0.5))};
  {
    WindField field(p, 1);
    const core::Vec3 g = SampleUntil(field, 30.0).gust_W;  // x = 150 m > d_m
    EXPECT_NEAR(g.x(), -1.0, 1e-14);
    EXPECT_NEAR(g.y(), 3.5, 1e-14);
    EXPECT_EQ(g.z(), 0.5);
  }
  // direction_deg 180 given: along = -x, across = -y, whatever the mean wind.
  p.gusts[0].direction_rad = kPi;
  p.gusts[0].direction_given = true;
  WindField field(p, 1);
  const core::Vec3 g = SampleUntil(field, 30.0).gust_W;
  EXPECT_NEAR(g.x(), -3.5, 1e-14);
  EXPECT_NEAR(g.y(), -1.0, 1e-14);
  EXPECT_EQ(g.z(), 0.5);
}

TEST(GustTest, AGustOfTheOppositeSignEndsAStepGust) {
  WindFieldParams p = MeanWind(core::Vec3(5.0, 0.0, 0.0), 0.0);
  p.gusts = {Gust(10.0, core::Vec3(3.5, 0.0, -1.0)), Gust(50.0, core::Vec3(-3.5, 0.0, 1.0))};
  WindField field(p, 1);
  EXPECT_NEAR(SampleUntil(field, 40.0).gust_W.x(), 3.5, 1e-15);
  WindField later(p, 1);
  const core::Vec3 g = SampleUntil(later, 90.0).gust_W;  // both past their 120 m
  EXPECT_EQ(g.x(), 0.0);
  EXPECT_EQ(g.z(), 0.0);
}

// ---------------------------------------------------------------------------------------
// Shear

ShearParams Power(double exponent, double reference_m) {
  ShearParams s;
  s.law = ShearLaw::kPower;
  s.exponent = exponent;
  s.reference_height_m = reference_m;
  return s;
}

ShearParams Log(double roughness_m, double reference_m) {
  ShearParams s;
  s.law = ShearLaw::kLog;
  s.roughness_length_m = roughness_m;
  s.reference_height_m = reference_m;
  return s;
}

TEST(ShearTest, ThePowerLawHasItsHandValues) {
  // (100 / 10)^(1/7) = 1.389495494373138, (2.5 / 10)^(1/7) = 0.820335356007638,
  // (40 / 10)^0.2 = 1.319507910772894 (mpmath).
  EXPECT_NEAR(ShearFactor(Power(1.0 / 7.0, 10.0), 100.0), 1.389495494373138, 1e-13);
  EXPECT_NEAR(ShearFactor(Power(1.0 / 7.0, 10.0), 2.5), 0.820335356007638, 1e-13);
  EXPECT_NEAR(ShearFactor(Power(0.2, 10.0), 40.0), 1.319507910772894, 1e-13);
  EXPECT_EQ(ShearFactor(Power(1.0 / 7.0, 10.0), 0.0), 0.0);
  EXPECT_EQ(ShearFactor(Power(1.0 / 7.0, 10.0), -3.0), 0.0);
  EXPECT_EQ(ShearFactor(Power(0.0, 10.0), 55.0), 1.0);  // exponent 0: no shear
}

TEST(ShearTest, TheLogLawHasItsHandValues) {
  // MIL-F-8785C's form with z0 = 0.15 ft = 0.0457 m and z_ref = 20 ft = 6.096 m:
  // ln(z / z0) / ln(z_ref / z0) = 1.571708907963893 at 100 m, 1.430056316565046 at 50 m,
  // 0.630589461801038 at 1 m, 0.488936870402192 at 0.5 m (mpmath); 0 at and below z0.
  const ShearParams s = Log(0.0457, 6.096);
  EXPECT_NEAR(ShearFactor(s, 100.0), 1.571708907963893, 1e-13);
  EXPECT_NEAR(ShearFactor(s, 50.0), 1.430056316565046, 1e-13);
  EXPECT_NEAR(ShearFactor(s, 1.0), 0.630589461801038, 1e-13);
  EXPECT_NEAR(ShearFactor(s, 0.5), 0.488936870402192, 1e-13);
  EXPECT_EQ(ShearFactor(s, 0.0457), 0.0);
  EXPECT_EQ(ShearFactor(s, 0.01), 0.0);
  EXPECT_EQ(ShearFactor(s, -1.0), 0.0);
}

TEST(ShearTest, TheMeanWindAtTheReferenceHeightIsTheUnshearedOne) {
  const core::Vec3 mean_W(3.0, -4.0, 0.0);
  for (const ShearParams& s : {Power(1.0 / 7.0, 37.5), Log(0.0457, 37.5), Power(0.4, 120.0), Log(0.3, 6.096)}) {
    WindFieldParams p = MeanWind(mean_W, std::atan2(-4.0, 3.0));
    p.shear = s;
    const WindField field(p, 1);
    EXPECT_FALSE(field.IsConstant());
    EXPECT_EQ(field.MeanAt_W(s.reference_height_m), mean_W);
    // Elsewhere, the same direction, scaled by the law.
    const core::Vec3 at_80 = field.MeanAt_W(80.0);
    EXPECT_NEAR(at_80.x() / at_80.y(), 3.0 / -4.0, 1e-15);
    EXPECT_NEAR(at_80.norm(), 5.0 * ShearFactor(s, 80.0), 1e-13);
  }
  // Without a law the mean wind is the same at every height, and the field is constant.
  const WindField flat(MeanWind(mean_W, 0.0), 1);
  EXPECT_TRUE(flat.IsConstant());
  for (const double z : {-5.0, 0.0, 10.0, 5000.0}) EXPECT_EQ(flat.MeanAt_W(z), mean_W) << z;
}

TEST(ShearTest, TheSampledMeanWindFollowsTheUavsHeight) {
  WindFieldParams p = MeanWind(core::Vec3(5.0, 0.0, 0.0), 0.0);
  p.shear = Power(1.0 / 7.0, 10.0);
  WindField field(p, 1);
  const WindParts w = field.SampleParts(0, core::Vec3(0.0, 0.0, 100.0), core::Vec3::Zero(), 0.0, kDt_s);
  EXPECT_NEAR(w.mean_W.x(), 5.0 * 1.389495494373138, 1e-12);
  EXPECT_EQ(w.total_W, w.mean_W);  // no turbulence, no gusts
}

}  // namespace
}  // namespace firetrack::wind
