#include "wind/dryden.hpp"

#include <algorithm>
#include <cmath>

#include "wind/wind_params.hpp"

namespace firetrack::wind {
namespace {

// Where 2x is below this, Q's integrals (and exp(-x)) are polynomials of degree kTerms + 2 in
// y = 2x, evaluated by Horner's rule: the next term is below 2e-17 of the sum there. Up to
// 2x = 1 the series are summed term by term, beyond it the closed forms are used (they lose
// about a digit per decade of 2x below 1).
constexpr double kPolynomialBelow = 1.0 / 32.0;
constexpr double kSeriesBelow = 1.0;
constexpr int kTerms = 9;

struct SeriesCoefficients {
  double expm1[kTerms];  // 1 - exp(-y)             = y   sum_j (-1)^j y^j / (j + 1)!
  double s1[kTerms];     // 1 - exp(-y)(1 + y)      = y^2 sum_j (-1)^j (j + 1) y^j / (j + 2)!
  double s2[kTerms];     // 2 - exp(-y)(2 + 2y + y^2) = y^3 sum_j (-1)^j (j + 2)(j + 1) y^j / (j + 3)!
  double exp[kTerms];    // exp(-x)                 = sum_j (-x)^j / j!
};

constexpr SeriesCoefficients MakeCoefficients() {
  SeriesCoefficients c{};
  double factorial = 1.0;  // j!
  for (int j = 0; j < kTerms; ++j) {
    if (j > 0) factorial *= j;
    const double sign = j % 2 == 0 ? 1.0 : -1.0;
    c.exp[j] = sign / factorial;
    c.expm1[j] = sign / (factorial * (j + 1));
    c.s1[j] = sign * (j + 1) / (factorial * (j + 1) * (j + 2));
    c.s2[j] = sign * (j + 2) * (j + 1) / (factorial * (j + 1) * (j + 2) * (j + 3));
  }
  return c;
}
constexpr SeriesCoefficients kCoefficients = MakeCoefficients();

double Horner(const double (&c)[kTerms], double y) {
  double sum = c[kTerms - 1];
  for (int j = kTerms - 2; j >= 0; --j) sum = sum * y + c[j];
  return sum;
}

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

// exp(-x) and Q's entries (q11, q12, q22) for one x.
void Coefficients(double x, double& decay, core::Vec3& q) {
  const double y = 2.0 * x;
  if (y < kPolynomialBelow) {
    decay = Horner(kCoefficients.exp, x);
    q = {y * y * y * Horner(kCoefficients.s2, y) / 8.0, y * y * Horner(kCoefficients.s1, y) / 4.0,
         y * Horner(kCoefficients.expm1, y) / 2.0};
    return;
  }
  double s1 = 0.0, s2 = 0.0;
  if (y < kSeriesBelow) {
    Series(y, s1, s2);
  } else {
    const double e = std::exp(-y);
    s1 = 1.0 - e * (1.0 + y);
    s2 = 2.0 - e * (2.0 + y * (2.0 + y));
  }
  decay = std::exp(-x);
  q = {s2 / 8.0, s1 / 4.0, -std::expm1(-y) / 2.0};
}

SecondOrderStep FromCoefficients(double x, double decay, const core::Vec3& q) {
  SecondOrderStep s;
  s.decay = decay;
  s.x = x;
  s.l11 = std::sqrt(q[0]);
  s.l21 = q[1] / s.l11;
  s.l22 = std::sqrt(std::max(0.0, q[2] - s.l21 * s.l21));
  return s;
}

}  // namespace

DrydenScales DrydenLowAltitude(double w20_mps, double z_m) {
  const double h_ft = std::clamp(z_m, kDrydenMinHeight_m, kDrydenMaxHeight_m) / kMetresPerFoot;
  const double base = 0.177 + 0.000823 * h_ft;
  const double fifth = std::exp(0.2 * std::log(base));  // base^0.2: base^1.2 = base fifth, base^0.4 = fifth^2
  DrydenScales s;
  s.length_w_m = h_ft * kMetresPerFoot;
  s.length_u_m = h_ft / (base * fifth) * kMetresPerFoot;
  s.sigma_w_mps = 0.1 * w20_mps;
  s.sigma_u_mps = s.sigma_w_mps / (fifth * fifth);
  return s;
}

FirstOrderStep LongitudinalStep(double x) {
  double decay = 0.0;
  core::Vec3 q;
  Coefficients(x, decay, q);
  return {decay, std::sqrt(2.0 * q[2])};  // 1 - phi^2 = 1 - exp(-2x) = 2 q22
}

core::Vec3 TransverseNoiseCovariance(double x) {
  double decay = 0.0;
  core::Vec3 q;
  Coefficients(x, decay, q);
  return q;
}

SecondOrderStep TransverseStep(double x) {
  double decay = 0.0;
  core::Vec3 q;
  Coefficients(x, decay, q);
  return FromCoefficients(x, decay, q);
}

void DrydenTurbulence::Reset() {
  rng_ = core::StreamRng(seed_);
  // Stationary: u ~ N(0, 1); xi ~ N(0, [[1/4, 1/4], [1/4, 1/2]]), whose Cholesky factor is
  // [[1/2, 0], [1/2, 1/2]].
  u_ = rng_.StandardNormal();
  const double v_a = rng_.StandardNormal(), v_b = rng_.StandardNormal();
  const double w_a = rng_.StandardNormal(), w_b = rng_.StandardNormal();
  v1_ = 0.5 * v_a;
  v2_ = 0.5 * v_a + 0.5 * v_b;
  w1_ = 0.5 * w_a;
  w2_ = 0.5 * w_a + 0.5 * w_b;
}

core::Vec3 DrydenTurbulence::Value(const DrydenScales& s) const {
  return {s.sigma_u_mps * u_, s.sigma_u_mps * (kTransverseC1 * v1_ + kTransverseC2 * v2_),
          s.sigma_w_mps * (kTransverseC1 * w1_ + kTransverseC2 * w2_)};
}

void DrydenTurbulence::Advance(const DrydenScales& s, double airspeed_mps, double dt_s) {
  const double eta_u = rng_.StandardNormal();
  const double eta_v1 = rng_.StandardNormal(), eta_v2 = rng_.StandardNormal();
  const double eta_w1 = rng_.StandardNormal(), eta_w2 = rng_.StandardNormal();

  // u and v share L_u = L_v, hence x, exp(-x) and Q (1 - phi^2 = 2 q22).
  const double x_u = airspeed_mps * dt_s / s.length_u_m;
  double decay_u = 0.0;
  core::Vec3 q_u;
  Coefficients(x_u, decay_u, q_u);
  u_ = decay_u * u_ + std::sqrt(2.0 * q_u[2]) * eta_u;
  const SecondOrderStep sv = FromCoefficients(x_u, decay_u, q_u);
  const double v1 = sv.decay * (v1_ + sv.x * v2_) + sv.l11 * eta_v1;
  v2_ = sv.decay * v2_ + sv.l21 * eta_v1 + sv.l22 * eta_v2;
  v1_ = v1;

  const double x_w = airspeed_mps * dt_s / s.length_w_m;
  double decay_w = 0.0;
  core::Vec3 q_w;
  Coefficients(x_w, decay_w, q_w);
  const SecondOrderStep sw = FromCoefficients(x_w, decay_w, q_w);
  const double w1 = sw.decay * (w1_ + sw.x * w2_) + sw.l11 * eta_w1;
  w2_ = sw.decay * w2_ + sw.l21 * eta_w1 + sw.l22 * eta_w2;
  w1_ = w1;
}

}  // namespace firetrack::wind
