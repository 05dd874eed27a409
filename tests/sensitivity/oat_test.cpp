// One-at-a-time sweeps (docs/design.md section 17): the layout (each factor over its points, the
// others at the base), even spacing on the factor's scale, and a linear function's ranges.

#include "sensitivity/oat.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sensitivity/factor.hpp"

namespace firetrack::sensitivity {
namespace {

TEST(OatTest, EachFactorSweepsItsPointsWhileTheOthersStayAtTheBase) {
  Eigen::VectorXd base(3);
  base << 0.2, 0.5, 1.3;  // a base point may lie outside [0, 1]
  const Eigen::MatrixXd u = OatSample(base, {.points = 5});
  ASSERT_EQ(u.rows(), 15);
  ASSERT_EQ(u.cols(), 3);
  for (int f = 0; f < 3; ++f) {
    for (int j = 0; j < 5; ++j) {
      for (int c = 0; c < 3; ++c) {
        const double expected = c == f ? 0.25 * j : base(c);  // 0, 1/4, 1/2, 3/4, 1
        EXPECT_EQ(u(f * 5 + j, c), expected) << f << " " << j << " " << c;
      }
    }
  }
}

TEST(OatTest, ALogFactorSweepsGeometricallySpacedValues) {
  const Factor f{.name = "x", .lo = 0.1, .hi = 1000.0, .scale = Scale::kLog};
  const Eigen::MatrixXd x = ToPhysical({f}, OatSample(Eigen::VectorXd::Constant(1, 0.5), {.points = 5}));
  const double expected[] = {0.1, 1.0, 10.0, 100.0, 1000.0};  // a decade per step
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(x(j, 0) / expected[j], 1.0, 1e-12) << j;
}

TEST(OatTest, ALinearFunctionsRangeIsItsCoefficientTimesTheBoundsWidth) {
  const std::vector<Factor> factors = {{.name = "a", .lo = 1.0, .hi = 3.0},
                                       {.name = "b", .lo = -10.0, .hi = 30.0},
                                       {.name = "c", .lo = 0.5, .hi = 50.0, .scale = Scale::kLog}};
  const double c[] = {4.0, -0.25, 2.0};
  const Eigen::VectorXd base = Eigen::VectorXd::Constant(3, 0.5);
  const Eigen::MatrixXd x = ToPhysical(factors, OatSample(base, {.points = 7}));
  std::vector<double> y;
  for (Eigen::Index r = 0; r < x.rows(); ++r) y.push_back(c[0] * x(r, 0) + c[1] * x(r, 1) + c[2] * x(r, 2));
  const OatIndices o = AnalyzeOat(3, 7, y);
  // The others at the base: a at 2, b at 10, c at sqrt(0.5 * 50) = 5.
  const double others[] = {-0.25 * 10.0 + 2.0 * 5.0, 4.0 * 2.0 + 2.0 * 5.0, 4.0 * 2.0 - 0.25 * 10.0};
  for (int i = 0; i < 3; ++i) {
    const double width = factors[i].hi - factors[i].lo;
    EXPECT_NEAR(o.range[i], std::abs(c[i]) * width, 1e-12 * std::abs(c[i]) * width) << i;
    EXPECT_NEAR(o.low[i], others[i] + c[i] * factors[i].lo, 1e-12) << i;
    EXPECT_NEAR(o.high[i], others[i] + c[i] * factors[i].hi, 1e-12) << i;
  }
}

TEST(OatTest, BadSettingsOrAMismatchedOutputAreRefused) {
  EXPECT_THROW(ValidateOat({.points = 1}), std::invalid_argument);
  EXPECT_THROW(ValidateOat({.points = 10001}), std::invalid_argument);
  EXPECT_THROW(OatSample(Eigen::VectorXd(0), {}), std::invalid_argument);
  EXPECT_THROW(AnalyzeOat(2, 5, std::vector<double>(9, 0.0)), std::invalid_argument);
  EXPECT_THROW(AnalyzeOat(0, 5, std::vector<double>(0)), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::sensitivity
