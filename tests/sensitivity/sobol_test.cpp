// Sobol indices on Saltelli's design (docs/design.md section 17): the row layout, the Sobol points
// used (the skip), the Ishigami and additive-linear analytic indices, and the estimators
// recomputed by a plain loop from their formulas.

#include "sensitivity/sobol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/rng.hpp"
#include "sensitivity/factor.hpp"
#include "sensitivity/ishigami.hpp"
#include "tests/sensitivity/salib_saltelli.hpp"

namespace firetrack::sensitivity {
namespace {

constexpr double kIndexTolerance = 0.02;  // [-], Saltelli/Jansen estimates against analytic indices at N = 4096

TEST(SobolSampleTest, RowsAreBlocksOfAThenEachABThenB) {
  constexpr int kK = 3, kN = 16;
  const Eigen::MatrixXd u = SaltelliSample(kK, {.base_samples = kN});
  ASSERT_EQ(u.rows(), kN * (kK + 2));
  ASSERT_EQ(u.cols(), kK);
  for (int j = 0; j < kN; ++j) {
    const Eigen::RowVectorXd a = u.row(j * (kK + 2));
    const Eigen::RowVectorXd b = u.row(j * (kK + 2) + kK + 1);
    for (int i = 0; i < kK; ++i) {
      const Eigen::RowVectorXd ab = u.row(j * (kK + 2) + 1 + i);
      for (int c = 0; c < kK; ++c) EXPECT_EQ(ab(c), c == i ? b(c) : a(c)) << j << " " << i << " " << c;
    }
  }
  EXPECT_GE(u.minCoeff(), 0.0);
  EXPECT_LT(u.maxCoeff(), 1.0);
}

// The radical inverse in base 2 of n: its bits mirrored about the binary point.
double RadicalInverse(std::uint64_t n) {
  double x = 0.0, scale = 0.5;
  for (; n != 0; n >>= 1, scale *= 0.5) {
    if (n & 1) x += scale;
  }
  return x;
}

TEST(SobolSampleTest, BaseRowJIsSequencePointSkipPlusJCountedFromTheOrigin) {
  // Oracle: the Sobol sequence's first coordinate in Gray-code order is the radical inverse
  // of the Gray code n ^ (n >> 1) of the point's index n (point 0 is the origin).
  constexpr int kK = 2;
  for (const int n : {5, 8, 100}) {
    const Eigen::MatrixXd u = SaltelliSample(kK, {.base_samples = n});
    const std::uint64_t skip = SobolSkip(n);
    for (int j = 0; j < n; ++j) {
      const std::uint64_t index = skip + static_cast<std::uint64_t>(j);
      EXPECT_EQ(u(j * (kK + 2), 0), RadicalInverse(index ^ (index >> 1))) << n << " " << j;
    }
  }
}

TEST(SobolSampleTest, APowerOfTwoOfBaseRowsPutsOneValuePerIntervalInEveryColumn) {
  // An aligned block of N points [skip, skip + N) is a (0, m, 1)-net in every coordinate: each column
  // of A and of B has exactly one value in each [i/N, (i+1)/N).
  constexpr int kK = 4, kN = 64;
  const Eigen::MatrixXd u = SaltelliSample(kK, {.base_samples = kN});
  for (const int block : {0, kK + 1}) {
    for (int c = 0; c < kK; ++c) {
      std::vector<int> hits(kN, 0);
      for (int j = 0; j < kN; ++j) ++hits[static_cast<std::size_t>(std::floor(u(j * (kK + 2) + block, c) * kN))];
      for (int i = 0; i < kN; ++i) EXPECT_EQ(hits[i], 1) << "block " << block << " column " << c << " bin " << i;
    }
  }
}

TEST(SobolSampleTest, SkipIsSalibsDefaultThePowerOfTwoAtLeastNAndAtLeast16) {
  // SALib.sample.saltelli.sample: "skip_values ... (default: a power of 2 >= N, or 16;
  // whichever is greater)".
  EXPECT_EQ(SobolSkip(2), 16u);
  EXPECT_EQ(SobolSkip(3), 16u);
  EXPECT_EQ(SobolSkip(15), 16u);
  EXPECT_EQ(SobolSkip(16), 16u);
  EXPECT_EQ(SobolSkip(17), 32u);
  EXPECT_EQ(SobolSkip(1000), 1024u);
  EXPECT_EQ(SobolSkip(1024), 1024u);
  EXPECT_EQ(SobolSkip(1025), 2048u);
  for (const int n : {2, 5, 16, 100, 1000000}) EXPECT_EQ(SobolSkip(n), test::SalibDefaultSkip(n)) << n;
  EXPECT_THROW(SobolSkip(1), std::invalid_argument);
  EXPECT_THROW(ValidateSobol({.base_samples = 1000001}), std::invalid_argument);
  EXPECT_THROW(SaltelliSample(0, {}), std::invalid_argument);
  EXPECT_THROW(SaltelliSample(1834, {}), std::invalid_argument);
}

TEST(SobolSampleTest, EveryRowIsSalibsSaltelliSampleForSmallAndLargeN) {
  // Oracle: SALib's sobol_sequence and saltelli.sample(calc_second_order=False) rewritten in
  // tests/sensitivity/salib_saltelli.hpp (31-bit direction numbers from SALib's table, not
  // Boost's). N < 16 is where the skip used to differ (4 skipped for N = 4, SALib 16).
  constexpr int kK = 3;
  for (const int n : {2, 4, 13, 64}) {
    const Eigen::MatrixXd u = SaltelliSample(kK, {.base_samples = n});
    const std::vector<std::vector<double>> salib = test::SalibSaltelliUnit(kK, static_cast<std::uint64_t>(n));
    ASSERT_EQ(static_cast<std::size_t>(u.rows()), salib.size()) << n;
    for (std::size_t r = 0; r < salib.size(); ++r) {
      for (int c = 0; c < kK; ++c) EXPECT_EQ(u(static_cast<Eigen::Index>(r), c), salib[r][c]) << n << " row " << r << " col " << c;
    }
  }
}

std::vector<Factor> IshigamiFactors() {
  return std::vector<Factor>(3, Factor{.name = "x", .lo = -std::numbers::pi, .hi = std::numbers::pi});
}

TEST(SobolAnalysisTest, IshigamiIndicesMatchTheAnalyticValues) {
  constexpr int kN = 4096;
  const Eigen::MatrixXd x = ToPhysical(IshigamiFactors(), SaltelliSample(3, {.base_samples = kN}));
  std::vector<double> y;
  for (Eigen::Index r = 0; r < x.rows(); ++r) y.push_back(Ishigami(x(r, 0), x(r, 1), x(r, 2)));
  const SobolIndices s = AnalyzeSobol(3, y, {.resamples = 1000, .confidence = 0.95}, 1);
  const IshigamiIndices exact = IshigamiAnalyticIndices();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.s1[i], exact.s1[i], kIndexTolerance) << i;
    EXPECT_NEAR(s.st[i], exact.st[i], kIndexTolerance) << i;
    // The 95 % half-widths are positive and, at this N, of order 0.01-0.05.
    EXPECT_GT(s.s1_conf[i], 0.0);
    EXPECT_LT(s.s1_conf[i], 0.1);
    EXPECT_GT(s.st_conf[i], 0.0);
    EXPECT_LT(s.st_conf[i], 0.1);
    RecordProperty("S1_" + std::to_string(i + 1), std::to_string(s.s1[i]) + " +- " + std::to_string(s.s1_conf[i]));
    RecordProperty("ST_" + std::to_string(i + 1), std::to_string(s.st[i]) + " +- " + std::to_string(s.st_conf[i]));
  }
}

TEST(SobolAnalysisTest, AdditiveLinearFunctionSplitsVarianceByTheSquaredCoefficients) {
  // y = x1 + 2 x2 on [0, 1]^2: Var = 1/12 + 4/12, so S1 = ST = 1/5 and 4/5.
  constexpr int kN = 4096;
  const Eigen::MatrixXd u = SaltelliSample(2, {.base_samples = kN});
  std::vector<double> y;
  for (Eigen::Index r = 0; r < u.rows(); ++r) y.push_back(u(r, 0) + 2.0 * u(r, 1));
  const SobolIndices s = AnalyzeSobol(2, y, {}, 3);
  EXPECT_NEAR(s.s1[0], 0.2, kIndexTolerance);
  EXPECT_NEAR(s.st[0], 0.2, kIndexTolerance);
  EXPECT_NEAR(s.s1[1], 0.8, kIndexTolerance);
  EXPECT_NEAR(s.st[1], 0.8, kIndexTolerance);
}

// The estimators of sobol.hpp written out once more, plainly, from the header's formulas.
struct PlainEstimate {
  std::vector<double> s1, st;
};
PlainEstimate PlainSaltelli(int k, const std::vector<double>& y_raw, const std::vector<int>& rows) {
  const std::size_t step = static_cast<std::size_t>(k) + 2;
  double mean = 0.0, var = 0.0;
  for (const double v : y_raw) mean += v / static_cast<double>(y_raw.size());
  for (const double v : y_raw) var += (v - mean) * (v - mean) / static_cast<double>(y_raw.size());
  std::vector<double> y;
  for (const double v : y_raw) y.push_back((v - mean) / std::sqrt(var));
  const double n = static_cast<double>(rows.size());
  double ab_mean = 0.0, v = 0.0;
  for (const int j : rows) ab_mean += (y[j * step] + y[j * step + step - 1]) / (2.0 * n);
  for (const int j : rows) {
    v += std::pow(y[j * step] - ab_mean, 2) / (2.0 * n) + std::pow(y[j * step + step - 1] - ab_mean, 2) / (2.0 * n);
  }
  PlainEstimate out;
  for (int i = 0; i < k; ++i) {
    double first = 0.0, total = 0.0;
    for (const int j : rows) {
      const double a = y[j * step], b = y[j * step + step - 1], ab = y[j * step + 1 + static_cast<std::size_t>(i)];
      first += b * (ab - a) / n;
      total += (a - ab) * (a - ab) / n;
    }
    out.s1.push_back(first / v);
    out.st.push_back(total / (2.0 * v));
  }
  return out;
}

double PlainHalfWidth(const std::vector<double>& s, double z) {
  double mean = 0.0, sum_sq = 0.0;
  for (const double x : s) mean += x / static_cast<double>(s.size());
  for (const double x : s) sum_sq += (x - mean) * (x - mean);
  return z * std::sqrt(sum_sq / static_cast<double>(s.size() - 1));
}

TEST(SobolAnalysisTest, EstimatesAndIntervalsEqualAPlainLoopOverTheFormulas) {
  constexpr int kK = 3, kN = 8, kResamples = 50;
  constexpr std::uint64_t kSeed = 77;
  // Any outputs do: the estimators are formulas in y. These are uniform draws with a trend.
  core::Rng draws(5);
  std::vector<double> y;
  for (int r = 0; r < kN * (kK + 2); ++r) y.push_back(draws.Uniform01() + 0.1 * (r % (kK + 2)));
  const SobolIndices s = AnalyzeSobol(kK, y, {.resamples = kResamples, .confidence = 0.9}, kSeed);
  std::vector<int> all;
  for (int j = 0; j < kN; ++j) all.push_back(j);
  const PlainEstimate plain = PlainSaltelli(kK, y, all);
  // The bootstrap as documented: resample after resample, N indices floor(u N) each.
  core::Rng rng(kSeed);
  std::vector<std::vector<double>> s1_b(kK), st_b(kK);
  for (int b = 0; b < kResamples; ++b) {
    std::vector<int> rows;
    for (int j = 0; j < kN; ++j) rows.push_back(static_cast<int>(std::floor(rng.Uniform01() * kN)));
    const PlainEstimate e = PlainSaltelli(kK, y, rows);
    for (int i = 0; i < kK; ++i) s1_b[i].push_back(e.s1[i]), st_b[i].push_back(e.st[i]);
  }
  constexpr double kZ90 = 1.6448536269514722;  // Phi^-1(0.95), tabulated
  for (int i = 0; i < kK; ++i) {
    EXPECT_NEAR(s.s1[i], plain.s1[i], 1e-12) << i;
    EXPECT_NEAR(s.st[i], plain.st[i], 1e-12) << i;
    EXPECT_NEAR(s.s1_conf[i], PlainHalfWidth(s1_b[i], kZ90), 1e-12) << i;
    EXPECT_NEAR(s.st_conf[i], PlainHalfWidth(st_b[i], kZ90), 1e-12) << i;
  }
}

TEST(SobolAnalysisTest, AnOutputOfNoSaltelliLengthIsRefused) {
  EXPECT_THROW(AnalyzeSobol(3, std::vector<double>(24, 1.0), {}, 1), std::invalid_argument);  // 24 % 5 != 0
  EXPECT_THROW(AnalyzeSobol(3, std::vector<double>(5, 1.0), {}, 1), std::invalid_argument);   // N = 1
  EXPECT_THROW(AnalyzeSobol(0, std::vector<double>(4, 1.0), {}, 1), std::invalid_argument);
  EXPECT_THROW(AnalyzeSobol(1, std::vector<double>(6, 1.0), {.resamples = 1}, 1), std::invalid_argument);
}

TEST(SobolAnalysisTest, TheSameSeedGivesTheSameIntervals) {
  core::Rng draws(9);
  std::vector<double> y;
  for (int r = 0; r < 32 * 4; ++r) y.push_back(draws.Uniform01());
  const SobolIndices a = AnalyzeSobol(2, y, {}, 4), b = AnalyzeSobol(2, y, {}, 4), c = AnalyzeSobol(2, y, {}, 5);
  EXPECT_EQ(a.s1_conf, b.s1_conf);
  EXPECT_EQ(a.st_conf, b.st_conf);
  EXPECT_NE(a.s1_conf, c.s1_conf);
  EXPECT_EQ(a.s1, c.s1);
}

}  // namespace
}  // namespace firetrack::sensitivity
