// Unit coordinates of a study's factors (docs/design.md section 17): linear and log round trips,
// exact end points, and the refusals of bad bounds.

#include "sensitivity/factor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace firetrack::sensitivity {
namespace {

constexpr double kRoundTripTolerance = 1e-12;  // [-], relative

TEST(UnitCoordinateTest, LinearRoundTripReturnsThePhysicalValue) {
  const Factor f{.name = "gains.c5", .lo = -3.0, .hi = 250.0, .scale = Scale::kLinear};
  for (int i = 0; i <= 100; ++i) {
    const double x = -3.0 + 253.0 * i / 100.0;
    EXPECT_NEAR(FromUnit(f, ToUnit(f, x)), x, kRoundTripTolerance * std::max(1.0, std::abs(x))) << x;
  }
  // Oracle: u = (x - lo) / (hi - lo) by hand at the midpoint.
  EXPECT_NEAR(ToUnit(f, 123.5), 0.5, 1e-15);
}

TEST(UnitCoordinateTest, LogRoundTripHoldsAcrossSixDecades) {
  const Factor f{.name = "airframe.battery.capacity_ah", .lo = 1e-3, .hi = 1e3, .scale = Scale::kLog};
  for (int i = 0; i <= 60; ++i) {
    const double x = 1e-3 * std::pow(10.0, i / 10.0);
    EXPECT_NEAR(FromUnit(f, ToUnit(f, x)) / x, 1.0, kRoundTripTolerance) << x;
  }
  // Each decade is a sixth of the unit interval.
  EXPECT_NEAR(ToUnit(f, 1e-2), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(ToUnit(f, 1.0), 0.5, 1e-15);
}

TEST(UnitCoordinateTest, EndPointsMapToTheBoundsExactly) {
  for (const Scale scale : {Scale::kLinear, Scale::kLog}) {
    for (const auto& [lo, hi] : {std::pair{0.1, 0.7}, std::pair{1e-3, 1e3}, std::pair{3.3, 17.9}}) {
      const Factor f{.name = "x", .lo = lo, .hi = hi, .scale = scale};
      EXPECT_EQ(FromUnit(f, 0.0), lo);
      EXPECT_EQ(FromUnit(f, 1.0), hi);
    }
  }
}

TEST(UnitCoordinateTest, LogCoordinateOfTheGeometricMeanIsOneHalf) {
  const Factor f{.name = "x", .lo = 0.02, .hi = 50.0, .scale = Scale::kLog};
  EXPECT_NEAR(ToUnit(f, std::sqrt(0.02 * 50.0)), 0.5, 1e-15);
  EXPECT_NEAR(FromUnit(f, 0.5), 1.0, 1e-14);
}

TEST(UnitCoordinateTest, BoundsWhoseSpanOverflowsStayFinite) {
  // [-1e308, 1e308]: hi - lo overflows to inf. Oracle by hand: 0 is the midpoint, +-5e307
  // the quarter points (both exact in binary to ~1e-16 relative).
  const Factor f{.name = "x1", .lo = -1e308, .hi = 1e308};
  EXPECT_DOUBLE_EQ(ToUnit(f, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(ToUnit(f, 5e307), 0.75);
  EXPECT_DOUBLE_EQ(ToUnit(f, -1e308), 0.0);
  EXPECT_DOUBLE_EQ(ToUnit(f, 1e308), 1.0);
  // Back: the same points, finite (lo + u (hi - lo) would give inf, and NaN at u = 0).
  EXPECT_DOUBLE_EQ(FromUnit(f, 0.25), -5e307);
  EXPECT_EQ(FromUnit(f, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(FromUnit(f, 0.75), 5e307);
  const double max = std::numeric_limits<double>::max();
  const Factor widest{.name = "x1", .lo = -max, .hi = max};
  EXPECT_DOUBLE_EQ(ToUnit(widest, 0.0), 0.5);
  EXPECT_EQ(FromUnit(widest, 0.5), 0.0);
}

TEST(UnitCoordinateTest, ValuesOutsideTheBoundsAreNotClamped) {
  const Factor f{.name = "x", .lo = 10.0, .hi = 20.0};
  EXPECT_DOUBLE_EQ(ToUnit(f, 25.0), 1.5);
  EXPECT_DOUBLE_EQ(FromUnit(f, -0.5), 5.0);
}

TEST(UnitCoordinateTest, MatricesConvertColumnByColumnAndBack) {
  const std::vector<Factor> factors = {{.name = "a", .lo = 0.0, .hi = 4.0},
                                       {.name = "b", .lo = 1.0, .hi = 100.0, .scale = Scale::kLog}};
  Eigen::MatrixXd u(2, 2);
  u << 0.25, 0.5, 1.0, 0.0;
  const Eigen::MatrixXd x = ToPhysical(factors, u);
  EXPECT_DOUBLE_EQ(x(0, 0), 1.0);
  EXPECT_NEAR(x(0, 1), 10.0, 1e-13);
  EXPECT_EQ(x(1, 0), 4.0);
  EXPECT_EQ(x(1, 1), 1.0);
  EXPECT_LT((ToUnitMatrix(factors, x) - u).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_THROW(ToPhysical(factors, Eigen::MatrixXd(2, 3)), std::invalid_argument);
}

TEST(FactorTest, BadBoundsAreRefusedNamingTheFactor) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Factor bad[] = {{.name = "gains.c5", .lo = 1.0, .hi = 1.0},
                        {.name = "gains.c5", .lo = 2.0, .hi = 1.0},
                        {.name = "gains.c5", .lo = kNan, .hi = 1.0},
                        {.name = "gains.c5", .lo = 0.0, .hi = kInf},
                        {.name = "gains.c5", .lo = 0.0, .hi = 1.0, .scale = Scale::kLog},
                        {.name = "gains.c5", .lo = -1.0, .hi = 1.0, .scale = Scale::kLog}};
  for (const Factor& f : bad) {
    try {
      ValidateFactor(f);
      ADD_FAILURE() << "accepted [" << f.lo << ", " << f.hi << "]";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("gains.c5"), std::string::npos) << e.what();
    }
    EXPECT_THROW(ToUnit(f, 0.5), std::invalid_argument);
    EXPECT_THROW(FromUnit(f, 0.5), std::invalid_argument);
  }
  EXPECT_NO_THROW(ValidateFactor({.name = "x", .lo = 1e-9, .hi = 1.0, .scale = Scale::kLog}));
}

}  // namespace
}  // namespace firetrack::sensitivity
