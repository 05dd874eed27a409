#include "sensitivity/ishigami.hpp"

#include <cmath>
#include <numbers>

namespace firetrack::sensitivity {

double Ishigami(double x1, double x2, double x3, double a, double b) {
  const double s2 = std::sin(x2);
  const double x3_sq = x3 * x3;
  return std::sin(x1) + a * s2 * s2 + b * x3_sq * x3_sq * std::sin(x1);
}

IshigamiIndices IshigamiAnalyticIndices(double a, double b) {
  constexpr double kPi4 = std::numbers::pi * std::numbers::pi * std::numbers::pi * std::numbers::pi;  // pi^4
  constexpr double kPi8 = kPi4 * kPi4;                                                                 // pi^8
  // Partial variances for x_i uniform in [-pi, pi] (Sobol and Levitan 1999).
  const double v1 = 0.5 * (1.0 + b * kPi4 / 5.0) * (1.0 + b * kPi4 / 5.0);
  const double v2 = a * a / 8.0;
  const double v13 = b * b * kPi8 * (1.0 / 18.0 - 1.0 / 50.0);
  const double v = a * a / 8.0 + b * kPi4 / 5.0 + b * b * kPi8 / 18.0 + 0.5;
  IshigamiIndices out;
  out.s1 = {v1 / v, v2 / v, 0.0};
  out.st = {(v1 + v13) / v, v2 / v, v13 / v};
  return out;
}

}  // namespace firetrack::sensitivity
