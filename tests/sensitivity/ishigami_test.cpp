// The Ishigami function and its analytic variance-based indices, against the published
// values (Ishigami and Homma 1990; Sobol and Levitan 1999) and a direct quadrature.

#include "sensitivity/ishigami.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace firetrack::sensitivity {
namespace {

TEST(IshigamiTest, FunctionTakesItsValuesAtHandPoints) {
  constexpr double kHalfPi = std::numbers::pi / 2.0;
  EXPECT_DOUBLE_EQ(Ishigami(kHalfPi, kHalfPi, 1.0), 1.0 + 7.0 + 0.1);  // sin = 1, x3^4 = 1
  EXPECT_DOUBLE_EQ(Ishigami(-kHalfPi, 0.0, 2.0), -1.0 - 0.1 * 16.0);
  EXPECT_DOUBLE_EQ(Ishigami(0.0, kHalfPi, 3.0, 2.0, 0.5), 2.0);
}

TEST(IshigamiTest, AnalyticIndicesMatchThePublishedValues) {
  const IshigamiIndices s = IshigamiAnalyticIndices();
  constexpr double kPublishedRounding = 1e-4;  // [-], the values are published to 4 decimals
  const double s1[] = {0.3139, 0.4424, 0.0};
  const double st[] = {0.5576, 0.4424, 0.2437};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.s1[i], s1[i], kPublishedRounding) << i;
    EXPECT_NEAR(s.st[i], st[i], kPublishedRounding) << i;
  }
}

TEST(IshigamiTest, AnalyticVarianceEqualsAMidpointQuadrature) {
  // Oracle: Var y = E[y^2] - E[y]^2 over [-pi, pi]^3 by the midpoint rule; y is separable
  // into sin x1 (1 + b x3^4) + a sin^2 x2, so one-dimensional sums suffice. E[y] = a / 2.
  constexpr int kM = 20000;
  // The midpoint rule errs by O(h^2) on the x3^8 term: about 1e-8 relative at this kM.
  constexpr double kQuadratureTolerance = 1e-6;
  constexpr double kA = kIshigamiA, kB = kIshigamiB, kPi = std::numbers::pi;
  double e_sin2 = 0.0, e_sin4 = 0.0, e_g = 0.0, e_g2 = 0.0;  // sin^2 x1, sin^4 x2, g = 1 + b x3^4
  for (int i = 0; i < kM; ++i) {
    const double x = -kPi + 2.0 * kPi * (i + 0.5) / kM;
    const double s2 = std::sin(x) * std::sin(x), g = 1.0 + kB * std::pow(x, 4);
    e_sin2 += s2 / kM, e_sin4 += s2 * s2 / kM, e_g += g / kM, e_g2 += g * g / kM;
  }
  // E[y^2] = E[sin^2] E[g^2] + 2 a E[sin x1] E[g] E[sin^2] + a^2 E[sin^4]; E[sin x1] = 0.
  const double variance = e_sin2 * e_g2 + kA * kA * e_sin4 - kA * kA * e_sin2 * e_sin2;
  // S2 = V2 / V with V2 = a^2 Var(sin^2 x2) = a^2 (E sin^4 - (E sin^2)^2).
  const double v2 = kA * kA * (e_sin4 - e_sin2 * e_sin2);
  const IshigamiIndices s = IshigamiAnalyticIndices();
  EXPECT_NEAR(s.s1[1], v2 / variance, kQuadratureTolerance);
  // ST3 = 1 - S1 - S2 (x3 acts only with x1): V13 / V.
  EXPECT_NEAR(s.st[2], 1.0 - s.s1[0] - s.s1[1], 1e-12);
  // S1 of x1: Var(E[y | x1]) = E[g]^2 Var(sin x1) = E[g]^2 E[sin^2].
  EXPECT_NEAR(s.s1[0], e_g * e_g * e_sin2 / variance, kQuadratureTolerance);
}

}  // namespace
}  // namespace firetrack::sensitivity
