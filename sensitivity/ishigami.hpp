#pragma once
// The Ishigami function, the analytic check of variance-based indices (Ishigami and Homma
// 1990): y = sin x1 + a sin^2 x2 + b x3^4 sin x1 on x_i uniform in [-pi, pi].

#include <array>

namespace firetrack::sensitivity {

constexpr double kIshigamiA = 7.0;
constexpr double kIshigamiB = 0.1;

double Ishigami(double x1, double x2, double x3, double a = kIshigamiA, double b = kIshigamiB);

/// Its analytic first-order and total indices for x_i uniform in [-pi, pi] (from the
/// closed-form partial variances): S1 = 0.3139, 0.4424, 0 and ST = 0.5576, 0.4424, 0.2437
/// for a = 7, b = 0.1.
struct IshigamiIndices {
  std::array<double, 3> s1, st;
};
IshigamiIndices IshigamiAnalyticIndices(double a = kIshigamiA, double b = kIshigamiB);

}  // namespace firetrack::sensitivity
