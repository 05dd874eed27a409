#include "wind/dryden.hpp"

#include <algorithm>
#include <cmath>

#include "wind/wind_params.hpp"

namespace firetrack::wind {
namespace {

// 2x below this: Q's integrals by their series (their closed forms lose about a digit per
// decade of 2x below 1).
constexpr double kSeriesBelow = 1.0;

// sum_{k>=2} (-1)^k (k - 1) y^k / k!  =  1 - exp(-y)(1 + y)
// sum_{k>=3} (-1)^(k+1) (k - 1)(k - 2) y^k / k!  =  2 - exp(-y)(2 + 2y + y^2)
void Series(double y, double& s1, double& s2) {
  double term = y;  // y^k / k!, k = 1
  s1 = 0.0;
  s2 = 0.0;
  for (int k = 2; k < 40; ++k) {
    term *= y / k;
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    const double a = sign * (k - 1) * term;
    const double b = -sign * (k - 1) * (k - 2) * term;
    s1 += a;
    s2 += b;
    if (std::abs(b) <= 1e-18 * std::abs(s2) && std::abs(a) <= 1e-18 * std::abs(s1)) break;
  }
}

}  // namespace

DrydenScales DrydenLowAltitude(double w20_mps, double z_m) {
  const double h_ft = std::clamp(z_m, kDrydenMinHeight_m, kDrydenMaxHeight_m) / kMetresPerFoot;
  const double base = 0.177 + 0.000823 * h_ft;
  const double log_base = std::log(base);
  DrydenScales s;
  s.length_w_m = h_ft * kMetresPerFoot;
  s.length_u_m = h_ft / std::exp(1.2 * log_base) * kMetresPerFoot;
  s.sigma_w_mps = 0.1 * w20_mps;
  s.sigma_u_mps = s.sigma_w_mps * std::exp(-0.4 * log_base);
  return s;
}

FirstOrderStep LongitudinalStep(double x) { return {std::exp(-x), std::sqrt(-std::expm1(-2.0 * x))}; }

core::Vec3 TransverseNoiseCovariance(double x) {
  const double y = 2.0 * x;
  double s1 = 0.0, s2 = 0.0;
  if (y < kSeriesBelow) {
    Series(y, s1, s2);
  } else {
    const double e = std::exp(-y);
    s1 = 1.0 - e * (1.0 + y);
    s2 = 2.0 - e * (2.0 + y * (2.0 + y));
  }
  return {s2 / 8.0, s1 / 4.0, -std::expm1(-y) / 2.0};
}

SecondOrderStep TransverseStep(double x) {
  const core::Vec3 q = TransverseNoiseCovariance(x);
  SecondOrderStep s;
  s.decay = std::exp(-x);
  s.x = x;
  s.l11 = std::sqrt(q[0]);
  s.l21 = q[1] / s.l11;
  s.l22 = std::sqrt(std::max(0.0, q[2] - s.l21 * s.l21));
  return s;
}

void DrydenTurbulence::Reset() {
  rng_ = core::Rng(seed_);
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0, e = 0.0, f = 0.0;
  rng_.StandardNormalPair(a, b);
  rng_.StandardNormalPair(c, d);
  rng_.StandardNormalPair(e, f);
  // Stationary: chol([[1/4, 1/4], [1/4, 1/2]]) = [[1/2, 0], [1/2, 1/2]].
  u_ = a;
  v1_ = 0.5 * b;
  v2_ = 0.5 * b + 0.5 * c;
  w1_ = 0.5 * d;
  w2_ = 0.5 * d + 0.5 * e;
  (void)f;
}

core::Vec3 DrydenTurbulence::Value(const DrydenScales& s) const {
  return {s.sigma_u_mps * u_, s.sigma_u_mps * (kTransverseC1 * v1_ + kTransverseC2 * v2_),
          s.sigma_w_mps * (kTransverseC1 * w1_ + kTransverseC2 * w2_)};
}

void DrydenTurbulence::Advance(const DrydenScales& s, double airspeed_mps, double dt_s) {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0, e = 0.0, f = 0.0;
  rng_.StandardNormalPair(a, b);
  rng_.StandardNormalPair(c, d);
  rng_.StandardNormalPair(e, f);
  (void)f;
  const double x_u = airspeed_mps * dt_s / s.length_u_m;
  const FirstOrderStep lu = LongitudinalStep(x_u);
  u_ = lu.phi * u_ + lu.noise * a;

  const SecondOrderStep sv = TransverseStep(x_u);  // L_v = L_u
  const double v1 = sv.decay * (v1_ + sv.x * v2_) + sv.l11 * b;
  const double v2 = sv.decay * v2_ + sv.l21 * b + sv.l22 * c;
  v1_ = v1;
  v2_ = v2;

  const SecondOrderStep sw = TransverseStep(airspeed_mps * dt_s / s.length_w_m);
  const double w1 = sw.decay * (w1_ + sw.x * w2_) + sw.l11 * d;
  const double w2 = sw.decay * w2_ + sw.l21 * d + sw.l22 * e;
  w1_ = w1;
  w2_ = w2;
}

}  // namespace firetrack::wind
