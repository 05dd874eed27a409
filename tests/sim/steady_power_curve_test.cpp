// The steady-flight power curve (sim/steady_power_curve): its interpolation, its ends against
// the flights it is made of and the calibration, its grid against flights between its points,
// and the context's memo of curves.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "config/config_reader.hpp"
#include "sim/run_context.hpp"
#include "sim/steady_flight.hpp"
#include "sim/steady_power_curve.hpp"

namespace firetrack::sim {
namespace {

const Airframe& PaperQuad() {
  static const Airframe airframe = config::ReadAirframe("paper-quad");
  return airframe;
}

TEST(SteadyPowerCurveTest, InterpolatesLinearlyAndExtendsTheLastSegment) {
  const SteadyPowerCurve c({0.0, 1.0, 3.0}, {100.0, 90.0, 110.0});
  EXPECT_EQ(c.Power_w(0.0), 100.0);
  EXPECT_EQ(c.Power_w(0.5), 95.0);
  EXPECT_EQ(c.Power_w(1.0), 90.0);
  EXPECT_EQ(c.Power_w(2.0), 100.0);
  EXPECT_EQ(c.Power_w(3.0), 110.0);
  EXPECT_EQ(c.Power_w(4.0), 120.0);  // beyond the grid: slope 10 W per m/s
}

TEST(SteadyPowerCurveTest, ACurveThatIsNoCurveIsRefused) {
  EXPECT_THROW(SteadyPowerCurve({0.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SteadyPowerCurve({0.5, 1.0}, {1.0, 2.0}), std::invalid_argument);  // not from 0
  EXPECT_THROW(SteadyPowerCurve({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(SteadyPowerCurve({0.0, 1.0}, {1.0, NAN}), std::invalid_argument);
  EXPECT_THROW(SteadyPowerCurve({0.0, 1.0}, {1.0}), std::invalid_argument);
}

// The curve's own flights at both ends of what a calibration checks: at rest it is FlySteady's
// hover, bit for bit, and at 5 m/s the calibration's level flight, 109.44 W within the
// 1e-5 relative the calibration stopped at (tests/sim/steady_flight_test.cpp).
TEST(SteadyPowerCurveTest, AtRestItIsTheHoverFlightAndAtFiveMetresPerSecondTheCalibration) {
  const auto start = std::chrono::steady_clock::now();
  const SteadyPowerCurve c = SteadyPowerCurve::Fly(PaperQuad(), 400.0, 13.0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ measured ] steady-power curve of paper-quad, 0..13 m/s at 400 Hz, " << c.speeds_mps().size()
            << " flights: " << ms << " ms\n";
  for (std::size_t i = 0; i < c.speeds_mps().size(); i += 2) {
    std::cout << "  " << c.speeds_mps()[i] << " m/s: " << c.powers_w()[i] << " W\n";
  }
  ASSERT_EQ(c.speeds_mps().size(), 27u);  // 0, 0.5, ..., 13
  EXPECT_EQ(c.speeds_mps().back(), 13.0);
  const SteadyFlightSettings settings;  // calibrate's, at 400 Hz
  EXPECT_EQ(c.Power_w(0.0), FlySteady(PaperQuad(), core::Vec3::Zero(), settings).mean_power_w);
  EXPECT_NEAR(c.Power_w(5.0), 109.44, 1e-5 * 109.44);
  EXPECT_NEAR(c.Power_w(0.0), 138.24, 1e-5 * 138.24);
}

// The grid step against FlySteady flights halfway between its points, from rest to 13 m/s
// (5 m/s of field and 5 m/s of wind on train-1, plus the margin): the largest error of the
// linear interpolation is what kSteadyPowerGridStepMps buys. A curve with twice the step is
// measured on the same flights to show what the smaller step is for.
TEST(SteadyPowerCurveTest, LinearInterpolationOnTheGridStaysNearFlightsBetweenItsPoints) {
  const double top = 13.0, h = kSteadyPowerGridStepMps;
  const SteadyFlightSettings settings;
  std::vector<double> v, p;  // every h / 2
  for (int i = 0; i * h / 2 <= top; ++i) {
    v.push_back(i * h / 2);
    const SteadyFlightResult f = FlySteady(PaperQuad(), core::Vec3(v.back(), 0.0, 0.0), settings);
    p.push_back(f.mean_power_w);
    // Each flight flies its setpoint: the curve's abscissa is the airspeed flown.
    EXPECT_NEAR(f.mean_v_WB.x(), v.back(), 1e-3) << v.back();
  }
  const auto max_error = [&](int stride) {  // curve on every `stride`-th point, checked on the rest
    std::vector<double> cv, cp;
    for (std::size_t i = 0; i < v.size(); i += stride) {
      cv.push_back(v[i]);
      cp.push_back(p[i]);
    }
    const SteadyPowerCurve c(cv, cp);
    double e = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) e = std::max(e, std::abs(c.Power_w(v[i]) - p[i]));
    return e;
  };
  const double e_h = max_error(2), e_2h = max_error(4);
  std::cout << "[ measured ] linear interpolation, largest error at mid-grid: step " << h << " m/s: " << e_h
            << " W, step " << 2 * h << " m/s: " << e_2h << " W\n";
  // The bound documented in sim/steady_power_curve.hpp (0.096 W measured): a few tenths of
  // a percent of the 20-30 W of unsteady power a relay costs; twice the step would not hold it.
  EXPECT_LT(e_h, 0.15);
  EXPECT_GT(e_2h, 0.15);
  // The curve flown at the grid is the one these flights give at the grid's points.
  const SteadyPowerCurve flown = SteadyPowerCurve::Fly(PaperQuad(), 400.0, top);
  for (std::size_t i = 0; i < flown.speeds_mps().size(); ++i) EXPECT_EQ(flown.powers_w()[i], p[2 * i]) << i;
}

TEST(SteadyPowerCurveTest, TheContextFliesEachKeyOnceAndKeepsIt) {
  RunContext context;
  const int a = static_cast<int>(context.AddAirframe(PaperQuad()));
  const std::vector<Override> none;
  const SteadyPowerCurve& c1 = context.SteadyPower(PaperQuad(), a, none, 400.0, 2.0);
  const SteadyPowerCurve& c2 = context.SteadyPower(PaperQuad(), a, none, 400.0, 2.0);
  EXPECT_EQ(&c1, &c2);
  EXPECT_EQ(c1.speeds_mps().back(), 2.0);
  // Another rate or override is another curve.
  const SteadyPowerCurve& c3 = context.SteadyPower(PaperQuad(), a, none, 200.0, 2.0);
  EXPECT_NE(&c1, &c3);
  Airframe heavier = PaperQuad();
  heavier.physics.mass_kg *= 1.1;
  const std::vector<Override> mass{{"airframe.body.mass_kg", heavier.physics.mass_kg}};
  const SteadyPowerCurve& c4 = context.SteadyPower(heavier, a, mass, 400.0, 2.0);
  EXPECT_NE(&c1, &c4);
  EXPECT_GT(c4.Power_w(0.0), c1.Power_w(0.0));
  EXPECT_EQ(SteadyPowerCurve::Fly(PaperQuad(), 400.0, 2.0).powers_w(), c1.powers_w());
}

}  // namespace
}  // namespace firetrack::sim
