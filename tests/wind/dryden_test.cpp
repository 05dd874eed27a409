// Dryden turbulence (wind/dryden, docs/model.md "Wind"), each fact against an oracle of its own:
//  - the scales against MIL-F-8785C's formulas evaluated by hand (mpmath, 30 digits) and the
//    issue's check values at 100 m and 15 kt;
//  - the exact step's noise covariance Q against Gauss-Legendre quadrature of its integrals
//    (written here), and against the stationarity identity Phi P Phi^T + Q = P;
//  - the process's statistics against the Dryden forms: standard deviation, autocorrelation
//    (exp(-a tau) for u, (1 - a tau / 2) exp(-a tau) for v and w, a = V / L) and the one-sided
//    spectra, estimated by a Welch average written here, at the physics rate and at 20 Hz;
//  - the stream's determinism and its variance when the airspeed changes mid-record.
// The statistical tolerances are about four standard errors of the estimate (stated at each),
// for records of at least 10^4 correlation times.
//
// Statistical set-up: h below the 10 ft floor (L_w = 3.048 m, L_u = 23.05 m), V = 50 m/s, so
// that a correlation time L / V is 0.46 s for u and v and 0.061 s for w, and light turbulence.

#include "wind/dryden.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "wind/wind_params.hpp"

namespace firetrack::wind {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kKnot_mps = 1852.0 / 3600.0;  // [m/s]

// ---------------------------------------------------------------------------------------
// Scales

TEST(DrydenScalesTest, At100MetresAndFifteenKnotsTheyAreTheCheckValues) {
  // Issue 24 and docs/model.md: L_u = 262.79 m, sigma_u = 1.0649 m/s, sigma_w = 0.7717 m/s,
  // L_w = 100 m (to the digits given; mpmath: 262.794137, 1.06488236, 0.77166667).
  const DrydenScales s = DrydenLowAltitude(15.0 * kKnot_mps, 100.0);
  EXPECT_NEAR(s.length_u_m, 262.79, 0.005);
  EXPECT_NEAR(s.sigma_u_mps, 1.0649, 5e-5);
  EXPECT_NEAR(s.sigma_w_mps, 0.7717, 5e-5);
  EXPECT_NEAR(s.length_w_m, 100.0, 1e-9);
  // To the hand evaluation's digits.
  EXPECT_NEAR(s.length_u_m, 262.794137165998, 1e-9);
  EXPECT_NEAR(s.sigma_u_mps, 1.06488235608663, 1e-12);
}

TEST(DrydenScalesTest, TheNamedLevelsAreFifteenThirtyAndFortyFiveKnots) {
  EXPECT_EQ(LevelW20_mps(TurbulenceLevel::kOff), 0.0);
  EXPECT_DOUBLE_EQ(LevelW20_mps(TurbulenceLevel::kLight), 15.0 * kKnot_mps);
  EXPECT_DOUBLE_EQ(LevelW20_mps(TurbulenceLevel::kModerate), 30.0 * kKnot_mps);
  EXPECT_DOUBLE_EQ(LevelW20_mps(TurbulenceLevel::kSevere), 45.0 * kKnot_mps);
  // A level replaces w20_mps; off leaves it as given.
  EXPECT_DOUBLE_EQ(W20_mps({TurbulenceLevel::kModerate, 3.0}), 30.0 * kKnot_mps);
  EXPECT_EQ(W20_mps({TurbulenceLevel::kOff, 3.0}), 3.0);
  EXPECT_STREQ(LevelName(LevelW20_mps(TurbulenceLevel::kSevere)), "severe");
  EXPECT_STREQ(LevelName(3.0), "custom");
  // A file's 23.15 m/s is 45 kt (to within 1e-9), 23.2 m/s is no level.
  EXPECT_STREQ(LevelName(23.15), "severe");
  EXPECT_STREQ(LevelName(15.0 * 1852.0 / 3600.0), "light");
  EXPECT_STREQ(LevelName(23.2), "custom");
}

TEST(DrydenScalesTest, BelowTenFeetTheyAreTheTenFootValues) {
  // h = 10 ft: base 0.18523, L_u = 10 / base^1.2 ft = 23.0548006 m, sigma_u / sigma_w =
  // base^-0.4 = 1.96297817 (mpmath).
  const double w20 = 10.0;
  for (const double z : {3.048, 3.0, 1.0, 0.0, -20.0}) {
    const DrydenScales s = DrydenLowAltitude(w20, z);
    EXPECT_NEAR(s.length_w_m, 3.048, 1e-12) << z;
    EXPECT_NEAR(s.length_u_m, 23.0548006116022, 1e-9) << z;
    EXPECT_NEAR(s.sigma_w_mps, 1.0, 1e-15) << z;
    EXPECT_NEAR(s.sigma_u_mps, 1.96297816733052, 1e-12) << z;
  }
}

TEST(DrydenScalesTest, AtAndAboveOneThousandFeetTheyAreIsotropicAtOneThousandFeet) {
  // At 1000 ft, 0.177 + 0.000823 h = 1: L_u = L_w = h and sigma_u = sigma_w; above, the
  // 1000 ft values are kept (docs/model.md).
  for (const double z : {304.8, 305.0, 500.0, 1e4}) {
    const DrydenScales s = DrydenLowAltitude(20.0, z);
    EXPECT_NEAR(s.length_w_m, 304.8, 1e-9) << z;
    EXPECT_NEAR(s.length_u_m, 304.8, 1e-9) << z;
    EXPECT_NEAR(s.sigma_u_mps, s.sigma_w_mps, 1e-12) << z;
    EXPECT_NEAR(s.sigma_w_mps, 2.0, 1e-15) << z;
  }
  // In between, at 50 m: L_u = 202.289588634833 m, sigma_u / sigma_w = 1.59343557493776.
  const DrydenScales mid = DrydenLowAltitude(20.0, 50.0);
  EXPECT_NEAR(mid.length_u_m, 202.289588634833, 1e-9);
  EXPECT_NEAR(mid.sigma_u_mps / mid.sigma_w_mps, 1.59343557493776, 1e-12);
  EXPECT_EQ(DrydenLowAltitude(0.0, 50.0).sigma_u_mps, 0.0);
}

// ---------------------------------------------------------------------------------------
// The exact step

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the three-term recurrence).
std::pair<std::vector<double>, std::vector<double>> GaussLegendre(int n) {
  std::vector<double> nodes(n), weights(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double step = p1 / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    nodes[i] = z;
    weights[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  return {nodes, weights};
}

// int_0^x exp(-2t) (t^2, t, 1) dt by 12-point Gauss-Legendre on 64 panels.
core::Vec3 QuadratureOfQ(double x) {
  static const auto [nodes, weights] = GaussLegendre(12);
  constexpr int kPanels = 64;
  const double h = x / kPanels;
  core::Vec3 sum = core::Vec3::Zero();
  for (int p = 0; p < kPanels; ++p) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double t = h * (p + 0.5 * (nodes[i] + 1.0));
      const double f = 0.5 * h * weights[i] * std::exp(-2.0 * t);
      sum += f * core::Vec3(t * t, t, 1.0);
    }
  }
  return sum;
}

TEST(DrydenStepTest, TheQuadratureIsRightOnIntegralsKnownByHand) {
  // A check of the oracle: int_0^1 exp(-2t) dt = (1 - e^-2) / 2, int_0^3 t exp(-2t) dt =
  // (1 - 7 e^-6) / 4, by hand.
  EXPECT_NEAR(QuadratureOfQ(1.0)[2], (1.0 - std::exp(-2.0)) / 2.0, 1e-15);
  EXPECT_NEAR(QuadratureOfQ(3.0)[1], (1.0 - 7.0 * std::exp(-6.0)) / 4.0, 1e-15);
}

TEST(DrydenStepTest, NoiseCovarianceMatchesQuadratureFromOneMillionthToTen) {
  // Both sides of the series / closed-form switch at 2x = 1 (x = 0.5) included; 400 Hz at
  // 1 to 50 m/s through L = 3 to 305 m is x = 1e-5 to 0.04.
  for (const double x : {1e-6, 1e-5, 1.25e-4, 1e-3, 0.01, 0.041, 0.1, 0.3, 0.49, 0.4999999, 0.5, 0.5000001, 0.51,
                         0.7, 1.0, 2.0, 5.0, 10.0}) {
    const core::Vec3 q = TransverseNoiseCovariance(x);
    const core::Vec3 oracle = QuadratureOfQ(x);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(q[k], oracle[k], 1e-12 * oracle[k]) << "x = " << x << ", entry " << k;
  }
}

TEST(DrydenStepTest, NoiseCovarianceIsContinuousAcrossTheSeriesSwitch) {
  const core::Vec3 below = TransverseNoiseCovariance(std::nextafter(0.5, 0.0));
  const core::Vec3 at = TransverseNoiseCovariance(0.5);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(below[k], at[k], 1e-14 * at[k]) << k;
}

TEST(DrydenStepTest, NoiseCovarianceTendsToTheStationaryCovariance) {
  for (const double x : {40.0, 100.0, 1e4}) {
    const core::Vec3 q = TransverseNoiseCovariance(x);
    EXPECT_NEAR(q[0], 0.25, 1e-15) << x;
    EXPECT_NEAR(q[1], 0.25, 1e-15) << x;
    EXPECT_NEAR(q[2], 0.5, 1e-15) << x;
  }
}

TEST(DrydenStepTest, TheStepKeepsTheStationaryCovariance) {
  // Phi P Phi^T + L L^T = P with Phi = exp(-x) [[1, x], [0, 1]], P = [[1/4, 1/4], [1/4, 1/2]]:
  // the exact step is stationary (a second identity, besides the quadrature), and L is Q's
  // Cholesky factor. Entries are about 0.5: a few ulps absolute.
  for (const double x : {1e-3, 0.01, 0.1, 0.5, 1.0, 3.0, 10.0}) {
    const SecondOrderStep st = TransverseStep(x);
    EXPECT_DOUBLE_EQ(st.decay, std::exp(-x));
    EXPECT_EQ(st.x, x);
    const double e2 = st.decay * st.decay;
    // [[1, x], [0, 1]] P [[1, 0], [x, 1]] = [[1/4 + x/2 + x^2/2, 1/4 + x/2], [., 1/2]].
    const double p11 = 0.25 + 0.5 * x + 0.5 * x * x, p12 = 0.25 + 0.5 * x, p22 = 0.5;
    EXPECT_NEAR(e2 * p11 + st.l11 * st.l11, 0.25, 1e-15) << x;
    EXPECT_NEAR(e2 * p12 + st.l11 * st.l21, 0.25, 1e-15) << x;
    EXPECT_NEAR(e2 * p22 + st.l21 * st.l21 + st.l22 * st.l22, 0.5, 1e-15) << x;
    // And L L^T is Q, to its own size.
    const core::Vec3 q = QuadratureOfQ(x);
    EXPECT_NEAR(st.l11 * st.l11, q[0], 1e-12 * q[0]) << x;
    EXPECT_NEAR(st.l11 * st.l21, q[1], 1e-12 * q[1]) << x;
    EXPECT_NEAR(st.l21 * st.l21 + st.l22 * st.l22, q[2], 1e-12 * q[2]) << x;
  }
  // u's AR(1): phi^2 + noise^2 = 1, and at a tiny step noise^2 = 1 - exp(-2x) = 2x - 2x^2 + ...
  // without cancellation.
  for (const double x : {1e-9, 1e-3, 0.5, 5.0}) {
    const FirstOrderStep st = LongitudinalStep(x);
    EXPECT_NEAR(st.phi * st.phi + st.noise * st.noise, 1.0, 2e-16) << x;
  }
  const FirstOrderStep tiny = LongitudinalStep(1e-9);
  EXPECT_NEAR(tiny.noise * tiny.noise, 2e-9 - 2e-18, 1e-13 * 2e-9);
}

TEST(DrydenStepTest, TheOutputWeightsGiveUnitVarianceAndTheDrydenAutocorrelation) {
  // y = c1 xi1 + c2 xi2 with stationary P: var y = c^T P c = 1, and lag k steps: c^T Phi^k P c
  // = (1 - k x / 2) exp(-k x), the Dryden autocorrelation at a tau = k x (exactly, any x).
  const double c1 = kTransverseC1, c2 = kTransverseC2;
  EXPECT_NEAR(0.25 * c1 * c1 + 0.5 * c1 * c2 + 0.5 * c2 * c2, 1.0, 1e-15);
  for (const double x : {0.01, 0.3, 1.5}) {
    const SecondOrderStep st = TransverseStep(x);
    // v = P c, then Phi applied k times.
    double v1 = 0.25 * c1 + 0.25 * c2, v2 = 0.25 * c1 + 0.5 * c2;
    for (int k = 1; k <= 8; ++k) {
      v1 = st.decay * (v1 + st.x * v2);
      v2 = st.decay * v2;
      const double tau = k * x;
      EXPECT_NEAR(c1 * v1 + c2 * v2, (1.0 - 0.5 * tau) * std::exp(-tau), 1e-14) << "x = " << x << ", k = " << k;
    }
  }
}

// ---------------------------------------------------------------------------------------
// The process's statistics

constexpr double kAirspeed_mps = 50.0;
constexpr double kLowZ_m = 1.0;  // below the 10 ft floor
const DrydenScales& LowScales() {
  static const DrydenScales s = DrydenLowAltitude(LevelW20_mps(TurbulenceLevel::kLight), kLowZ_m);
  return s;
}

struct Record {
  double dt_s = 0.0;
  std::vector<double> u, v, w;  // [m/s]
};

// n samples of a stream, Value then Advance at the given airspeed.
Record Fly(std::uint64_t seed, double dt_s, std::size_t n, bool keep_w = true) {
  DrydenTurbulence t(seed);
  Record r;
  r.dt_s = dt_s;
  r.u.reserve(n);
  r.v.reserve(n);
  if (keep_w) r.w.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const core::Vec3 x = t.Value(LowScales());
    r.u.push_back(x[0]);
    r.v.push_back(x[1]);
    if (keep_w) r.w.push_back(x[2]);
    t.Advance(LowScales(), kAirspeed_mps, dt_s);
  }
  return r;
}

// At 400 Hz: 2^21 samples, 5243 s, 11371 correlation times of u and v, 86000 of w.
const Record& Record400Hz() {
  static const Record r = Fly(20260101, 1.0 / 400.0, std::size_t{1} << 21);
  return r;
}
// At 20 Hz: 2^17 samples, 6554 s, 14213 correlation times of u and v.
const Record& Record20Hz() {
  static const Record r = Fly(77, 0.05, std::size_t{1} << 17);
  return r;
}

double StandardDeviation(const std::vector<double>& y) {
  double mean = 0.0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double ss = 0.0;
  for (const double v : y) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(y.size() - 1));
}

// r(lag) = mean(y_n y_{n+lag}) / mean(y_n^2) (the process has mean zero).
double Autocorrelation(const std::vector<double>& y, std::size_t lag) {
  double c0 = 0.0, ck = 0.0;
  for (const double v : y) c0 += v * v;
  for (std::size_t n = 0; n + lag < y.size(); ++n) ck += y[n] * y[n + lag];
  return (ck / static_cast<double>(y.size() - lag)) / (c0 / static_cast<double>(y.size()));
}

// Relative standard error of a sample std over T: sqrt(int R^2 / (2 sigma^4 T)): 1 / sqrt(2 a T)
// for u, sqrt(0.625 / (2 a T)) for v and w. At a T = 1.1e4: 0.67 % and 0.53 %; 3 % is more
// than four of them.
void ExpectSigmas(const Record& r, const DrydenScales& s) {
  EXPECT_NEAR(StandardDeviation(r.u), s.sigma_u_mps, 0.03 * s.sigma_u_mps) << "dt " << r.dt_s;
  EXPECT_NEAR(StandardDeviation(r.v), s.sigma_u_mps, 0.03 * s.sigma_u_mps) << "dt " << r.dt_s;
  EXPECT_NEAR(StandardDeviation(r.w), s.sigma_w_mps, 0.03 * s.sigma_w_mps) << "dt " << r.dt_s;
}

TEST(DrydenProcessTest, StandardDeviationsAreTheSigmasAt400HzAndAt20Hz) {
  ExpectSigmas(Record400Hz(), LowScales());
  ExpectSigmas(Record20Hz(), LowScales());
}

TEST(DrydenProcessTest, StreamsStartFromTheStationaryDistribution) {
  // The first value of 20000 streams (no warm-up): standard deviation within 3 % of sigma
  // (standard error 0.5 %).
  std::vector<double> u, w;
  for (std::uint64_t seed = 0; seed < 20000; ++seed) {
    const core::Vec3 x = DrydenTurbulence(seed).Value(LowScales());
    u.push_back(x[0]);
    w.push_back(x[2]);
  }
  EXPECT_NEAR(StandardDeviation(u), LowScales().sigma_u_mps, 0.03 * LowScales().sigma_u_mps);
  EXPECT_NEAR(StandardDeviation(w), LowScales().sigma_w_mps, 0.03 * LowScales().sigma_w_mps);
}

// Lags in steps for a tau = 0.25, 0.5, 1, 2, 3 (at least one step).
std::vector<std::size_t> Lags(double x) {
  std::vector<std::size_t> lags;
  for (const double a_tau : {0.25, 0.5, 1.0, 2.0, 3.0}) {
    lags.push_back(std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(a_tau / x))));
  }
  return lags;
}

double DrydenTransverseCorrelation(double a_tau) { return (1.0 - 0.5 * a_tau) * std::exp(-a_tau); }

// Bartlett's standard error of r at these lags is below 0.01 for 1.1e4 correlation times;
// the tolerance is 0.04.
void ExpectAutocorrelations(const Record& r) {
  const DrydenScales& s = LowScales();
  const double x_u = kAirspeed_mps * r.dt_s / s.length_u_m, x_w = kAirspeed_mps * r.dt_s / s.length_w_m;
  for (const std::size_t k : Lags(x_u)) {
    const double a_tau = static_cast<double>(k) * x_u;
    EXPECT_NEAR(Autocorrelation(r.u, k), std::exp(-a_tau), 0.04) << "u, dt " << r.dt_s << ", a tau " << a_tau;
    EXPECT_NEAR(Autocorrelation(r.v, k), DrydenTransverseCorrelation(a_tau), 0.04)
        << "v, dt " << r.dt_s << ", a tau " << a_tau;
  }
  for (const std::size_t k : Lags(x_w)) {
    const double a_tau = static_cast<double>(k) * x_w;
    EXPECT_NEAR(Autocorrelation(r.w, k), DrydenTransverseCorrelation(a_tau), 0.04)
        << "w, dt " << r.dt_s << ", a tau " << a_tau;
  }
}

TEST(DrydenProcessTest, AutocorrelationsAreTheDrydenOnesAt400HzAndAt20Hz) {
  ExpectAutocorrelations(Record400Hz());
  ExpectAutocorrelations(Record20Hz());  // x_w = 0.82: lags of one to four steps
}

// In-place radix-2 FFT (size a power of 2).
void Fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; (j & bit) != 0; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2;
    for (std::size_t k = 0; k < half; ++k) {
      const double angle = -2.0 * kPi * static_cast<double>(k) / static_cast<double>(len);
      const std::complex<double> w(std::cos(angle), std::sin(angle));
      for (std::size_t i = 0; i < n; i += len) {
        const std::complex<double> top = a[i + k], bottom = a[i + k + half] * w;
        a[i + k] = top + bottom;
        a[i + k + half] = top - bottom;
      }
    }
  }
}

// Welch's one-sided PSD [unit^2 / Hz] at f_k = k / (m dt), k = 0 .. m/2: Hann-windowed
// segments of m samples overlapping by half, |FFT|^2 x 2 dt / sum(window^2), averaged.
std::vector<double> WelchPsd(const std::vector<double>& y, std::size_t m, double dt_s) {
  std::vector<double> window(m);
  double window_power = 0.0;
  for (std::size_t n = 0; n < m; ++n) {
    window[n] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(n) / static_cast<double>(m));
    window_power += window[n] * window[n];
  }
  std::vector<double> psd(m / 2 + 1, 0.0);
  std::vector<std::complex<double>> segment(m);
  int segments = 0;
  for (std::size_t start = 0; start + m <= y.size(); start += m / 2) {
    for (std::size_t n = 0; n < m; ++n) segment[n] = window[n] * y[start + n];
    Fft(segment);
    for (std::size_t k = 0; k < psd.size(); ++k) psd[k] += std::norm(segment[k]);
    ++segments;
  }
  for (std::size_t k = 0; k < psd.size(); ++k) {
    const double one_sided = (k == 0 || k == m / 2) ? 1.0 : 2.0;
    psd[k] *= one_sided * dt_s / (window_power * segments);
  }
  return psd;
}

// One-sided spectra of the autocorrelations (their Fourier transforms, doubled), with
// r = 2 pi f L / V: u from sigma^2 exp(-a |tau|): 4 sigma^2 (L/V) / (1 + r^2); v, w from
// sigma^2 (1 - a |tau| / 2) exp(-a |tau|): 2 sigma^2 (L/V) (1 + 3 r^2) / (1 + r^2)^2
// (FT of exp(-a|tau|) is 2a / (a^2 + w^2), of |tau| exp(-a|tau|) 2 (a^2 - w^2) / (a^2 + w^2)^2).
double LongitudinalPsd(double f, double sigma, double length_m) {
  const double t = length_m / kAirspeed_mps, r = 2.0 * kPi * f * t;
  return 4.0 * sigma * sigma * t / (1.0 + r * r);
}
double TransversePsd(double f, double sigma, double length_m) {
  const double t = length_m / kAirspeed_mps, r = 2.0 * kPi * f * t;
  return 2.0 * sigma * sigma * t * (1.0 + 3.0 * r * r) / ((1.0 + r * r) * (1.0 + r * r));
}

// Compares the Welch estimate with `analytic`, averaged over each band of the corner
// frequency f_c = V / (2 pi L): [0.2, 0.5), [0.5, 1), [1, 2), [2, 5) f_c.
template <class Analytic>
void ExpectBands(const std::vector<double>& psd, double df, double f_c, double tolerance, Analytic analytic,
                 const char* what) {
  const double edges[] = {0.2, 0.5, 1.0, 2.0, 5.0};
  for (int b = 0; b < 4; ++b) {
    double estimate = 0.0, expected = 0.0;
    int bins = 0;
    for (std::size_t k = 1; k < psd.size(); ++k) {
      const double f = static_cast<double>(k) * df;
      if (f < edges[b] * f_c || f >= edges[b + 1] * f_c) continue;
      estimate += psd[k];
      expected += analytic(f);
      ++bins;
    }
    ASSERT_GE(bins, 4) << what << " band " << b;
    EXPECT_NEAR(estimate / expected, 1.0, tolerance) << what << " band [" << edges[b] << ", " << edges[b + 1]
                                                     << ") f_c, " << bins << " bins";
  }
}

TEST(DrydenProcessTest, TheWelchEstimateGivesWhiteNoiseItsLevel) {
  // A check of the estimator: unit white noise at dt has the one-sided level 2 dt.
  core::Rng rng(5);
  std::vector<double> y(std::size_t{1} << 18);
  for (double& v : y) v = rng.Normal(0.0, 1.0);  // Box-Muller: not the generator under test
  const double dt = 0.01;
  const std::vector<double> psd = WelchPsd(y, 1024, dt);
  double mean = 0.0;
  for (std::size_t k = 1; k < psd.size() - 1; ++k) mean += psd[k];
  mean /= static_cast<double>(psd.size() - 2);
  EXPECT_NEAR(mean, 2.0 * dt, 0.01 * 2.0 * dt);
}

TEST(DrydenProcessTest, SpectraAreTheDrydenOnesFromAFifthToFiveCornerFrequencies) {
  const DrydenScales& s = LowScales();
  // w from the 400 Hz record: f_c = 2.61 Hz, segments of 2048 samples (df = 0.195 Hz), 2047
  // of them: 2.3 % standard error per bin, each band holds at least 4 bins.
  const Record& fast = Record400Hz();
  {
    const std::size_t m = 2048;
    const double df = 1.0 / (static_cast<double>(m) * fast.dt_s);
    const double f_c = kAirspeed_mps / (2.0 * kPi * s.length_w_m);
    ExpectBands(WelchPsd(fast.w, m, fast.dt_s), df, f_c, 0.10,
                [&](double f) { return TransversePsd(f, s.sigma_w_mps, s.length_w_m); }, "w");
  }
  // u and v from a 100 Hz record (2^21 samples, 45500 correlation times; aliasing below 1e-3
  // at 5 f_c): f_c = 0.345 Hz, segments of 4096 samples (df = 0.0244 Hz), 1023 of them: 3.2 %
  // per bin, at least 5 bins per band.
  const Record slow = Fly(4242, 0.01, std::size_t{1} << 21, false);
  const std::size_t m = 4096;
  const double df = 1.0 / (static_cast<double>(m) * slow.dt_s);
  const double f_c = kAirspeed_mps / (2.0 * kPi * s.length_u_m);
  ExpectBands(WelchPsd(slow.u, m, slow.dt_s), df, f_c, 0.10,
              [&](double f) { return LongitudinalPsd(f, s.sigma_u_mps, s.length_u_m); }, "u");
  ExpectBands(WelchPsd(slow.v, m, slow.dt_s), df, f_c, 0.10,
              [&](double f) { return TransversePsd(f, s.sigma_u_mps, s.length_u_m); }, "v");
}

TEST(DrydenProcessTest, VarianceStaysAtSigmaSquaredWhenTheAirspeedChanges) {
  // V alternates between 5 and 50 m/s every 20 steps of 0.05 s: the normalised states keep
  // their stationary covariance at any coefficients, so the standard deviation stays sigma
  // over the whole record and over each airspeed's steps (w: 2.6e4 and 5.4e3 correlation
  // times in them; u and v: 7.8e3 over the record).
  DrydenTurbulence t(99);
  const DrydenScales& s = LowScales();
  std::vector<double> u, v, w_slow, w_fast, w;
  const std::size_t n = std::size_t{1} << 17;
  for (std::size_t k = 0; k < n; ++k) {
    const bool slow = (k / 20) % 2 == 0;
    const core::Vec3 x = t.Value(s);
    u.push_back(x[0]);
    v.push_back(x[1]);
    w.push_back(x[2]);
    (slow ? w_slow : w_fast).push_back(x[2]);
    t.Advance(s, slow ? 5.0 : 50.0, 0.05);
  }
  EXPECT_NEAR(StandardDeviation(u), s.sigma_u_mps, 0.03 * s.sigma_u_mps);
  EXPECT_NEAR(StandardDeviation(v), s.sigma_u_mps, 0.03 * s.sigma_u_mps);
  EXPECT_NEAR(StandardDeviation(w), s.sigma_w_mps, 0.03 * s.sigma_w_mps);
  EXPECT_NEAR(StandardDeviation(w_slow), s.sigma_w_mps, 0.03 * s.sigma_w_mps);
  EXPECT_NEAR(StandardDeviation(w_fast), s.sigma_w_mps, 0.03 * s.sigma_w_mps);
}

// ---------------------------------------------------------------------------------------
// Determinism

TEST(DrydenStreamTest, TheSameSeedGivesTheSameBitsWhateverTheCallingPattern) {
  // One stream reads its value once per step, the other three times and at other scales
  // (Value draws nothing); a third seed differs.
  DrydenTurbulence a(12345), b(12345), c(12346);
  const DrydenScales other = DrydenLowAltitude(30.0, 200.0);
  int differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const core::Vec3 va = a.Value(LowScales());
    (void)b.Value(other);
    (void)b.Value(other);
    EXPECT_EQ(b.Value(LowScales()), va) << k;
    differ += c.Value(LowScales()) != va;
    a.Advance(LowScales(), 50.0, 0.0025);
    b.Advance(LowScales(), 50.0, 0.0025);
    c.Advance(LowScales(), 50.0, 0.0025);
  }
  EXPECT_EQ(differ, 2000);
}

TEST(DrydenStreamTest, ResetRepeatsTheStream) {
  DrydenTurbulence t(31);
  std::vector<core::Vec3> first;
  for (int k = 0; k < 500; ++k) {
    first.push_back(t.Value(LowScales()));
    t.Advance(LowScales(), 7.0 + k % 13, 0.02);  // airspeeds change too
  }
  t.Reset();
  for (int k = 0; k < 500; ++k) {
    EXPECT_EQ(t.Value(LowScales()), first[static_cast<std::size_t>(k)]) << k;
    t.Advance(LowScales(), 7.0 + k % 13, 0.02);
  }
}

}  // namespace
}  // namespace firetrack::wind
