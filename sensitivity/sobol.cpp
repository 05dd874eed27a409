#include "sensitivity/sobol.hpp"

#include "core/param_table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/random/sobol.hpp>

#include "core/rng.hpp"

namespace firetrack::sensitivity {
namespace {

constexpr int kMinBaseSamples = 2;        // [-]
constexpr int kMaxBaseSamples = 1000000;  // [-]
// boost::random::sobol gives 64-bit integers; x / 2^64 is exact in a double for the first
// 2^53 points, whose integers have at most 53 significant (leading) bits.
constexpr int kSobolBits = 64;  // [-]

// The outputs of one design, split by block: a[j], b[j] and ab(j, i) = y at AB_j^i.
struct SaltelliOutputs {
  std::vector<double> a, b;
  Eigen::MatrixXd ab;  // N x k
};

// y standardised by its mean and standard deviation (ddof 0) and split into A, AB^i, B.
SaltelliOutputs SplitStandardised(int factors, std::span<const double> y) {
  const std::size_t step = static_cast<std::size_t>(factors) + 2;
  const std::size_t n = y.size() / step;
  double mean = 0.0;
  for (const double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  double sum_sq = 0.0;
  for (const double v : y) sum_sq += (v - mean) * (v - mean);
  const double sd = std::sqrt(sum_sq / static_cast<double>(y.size()));
  SaltelliOutputs out{std::vector<double>(n), std::vector<double>(n), Eigen::MatrixXd(n, factors)};
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t row = j * step;
    out.a[j] = (y[row] - mean) / sd;
    for (int i = 0; i < factors; ++i) out.ab(j, i) = (y[row + 1 + i] - mean) / sd;
    out.b[j] = (y[row + step - 1] - mean) / sd;
  }
  return out;
}

// S1 and ST of every factor from the base rows `rows` (all rows, or one resample).
void Estimate(const SaltelliOutputs& y, std::span<const std::size_t> rows, std::vector<double>& s1,
              std::vector<double>& st) {
  const auto n = static_cast<double>(rows.size());
  // V: the variance (ddof 0) of the 2N values of A and B.
  double mean = 0.0;
  for (const std::size_t j : rows) mean += y.a[j] + y.b[j];
  mean /= 2.0 * n;
  double sum_sq = 0.0;
  for (const std::size_t j : rows) sum_sq += (y.a[j] - mean) * (y.a[j] - mean) + (y.b[j] - mean) * (y.b[j] - mean);
  const double v = sum_sq / (2.0 * n);
  const auto k = static_cast<std::size_t>(y.ab.cols());
  s1.assign(k, 0.0);
  st.assign(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    double first = 0.0, total = 0.0;
    for (const std::size_t j : rows) {
      const double ab = y.ab(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i));
      first += y.b[j] * (ab - y.a[j]);
      total += (y.a[j] - ab) * (y.a[j] - ab);
    }
    s1[i] = first / n / v;
    st[i] = total / n / (2.0 * v);
  }
}

// The number of base rows of a design of `size` outputs; throws for no such layout.
std::size_t BaseRows(int factors, std::size_t size) {
  const std::size_t step = static_cast<std::size_t>(factors) + 2;
  if (factors < 1 || size % step != 0 || size / step < static_cast<std::size_t>(kMinBaseSamples)) {
    throw std::invalid_argument("AnalyzeSobol: " + std::to_string(size) + " outputs are no N (k + 2) layout with k = " +
                                std::to_string(factors) + " and N >= 2");
  }
  return size / step;
}

}  // namespace

const core::ParamTable<SobolSettings>& SobolParamTable() {
  static const core::ParamTable<SobolSettings> table = [] {
    core::ParamTable<SobolSettings> t("sobol");
    t.Integer("base_samples", &SobolSettings::base_samples, core::Closed(kMinBaseSamples, kMaxBaseSamples),
              "base samples N; the design has N (k + 2) points");
    return t;
  }();
  return table;
}

void ValidateSobol(const SobolSettings& settings) {
  if (settings.base_samples < kMinBaseSamples || settings.base_samples > kMaxBaseSamples) {
    throw std::invalid_argument("sobol: base_samples must be in [2, 1000000], got " +
                                std::to_string(settings.base_samples));
  }
}

std::uint64_t SobolSkip(int base_samples) {
  ValidateSobol(SobolSettings{.base_samples = base_samples});
  return std::max(kMinSobolSkip, std::bit_ceil(static_cast<std::uint64_t>(base_samples)));
}

Eigen::MatrixXd SaltelliSample(int factors, const SobolSettings& settings) {
  ValidateSobol(settings);
  const int max_factors = static_cast<int>(boost::random::default_sobol_table::max_dimension / 2);
  if (factors < 1 || factors > max_factors) {
    throw std::invalid_argument("SaltelliSample: factors must be in [1, " + std::to_string(max_factors) + "], got " +
                                std::to_string(factors));
  }
  const auto dimension = static_cast<std::size_t>(2 * factors);
  boost::random::sobol sequence(dimension);
  // Boost never yields the sequence's point 0 (the origin): its first output is point 1, so
  // SobolSkip(N) - 1 outputs are discarded to start at point SobolSkip(N). discard counts
  // scalar draws, `dimension` per point.
  sequence.discard((SobolSkip(settings.base_samples) - 1) * dimension);
  const Eigen::Index k = factors;
  const Eigen::Index step = k + 2;
  Eigen::MatrixXd u(settings.base_samples * step, k);
  std::vector<double> point(dimension);
  for (Eigen::Index j = 0; j < settings.base_samples; ++j) {
    for (double& x : point) x = std::ldexp(static_cast<double>(sequence()), -kSobolBits);
    // Column i of the block: A_j, then AB_j^m (B_j's value where m == i), then B_j.
    const Eigen::Index row = j * step;
    for (Eigen::Index i = 0; i < k; ++i) {
      const double a = point[static_cast<std::size_t>(i)];
      const double b = point[static_cast<std::size_t>(k + i)];
      u(row, i) = a;
      for (Eigen::Index m = 0; m < k; ++m) u(row + 1 + m, i) = (m == i) ? b : a;
      u(row + step - 1, i) = b;
    }
  }
  return u;
}

SobolIndices AnalyzeSobol(int factors, std::span<const double> y, const BootstrapSettings& bootstrap,
                          std::uint64_t seed) {
  ValidateBootstrap(bootstrap);
  const std::size_t n = BaseRows(factors, y.size());
  const SaltelliOutputs split = SplitStandardised(factors, y);
  SobolIndices out;
  std::vector<std::size_t> rows(n);
  for (std::size_t j = 0; j < n; ++j) rows[j] = j;
  Estimate(split, rows, out.s1, out.st);
  // One set of resampled base rows serves every factor (as SALib's index matrix r does).
  const auto k = static_cast<std::size_t>(factors);
  const auto resamples = static_cast<std::size_t>(bootstrap.resamples);
  std::vector<std::vector<double>> s1_resampled(k, std::vector<double>(resamples));
  std::vector<std::vector<double>> st_resampled(k, std::vector<double>(resamples));
  core::Rng rng(seed);
  std::vector<double> s1, st;
  for (std::size_t b = 0; b < resamples; ++b) {
    for (std::size_t& j : rows) j = static_cast<std::size_t>(ResampleIndex(rng.Uniform01(), n));
    Estimate(split, rows, s1, st);
    for (std::size_t i = 0; i < k; ++i) {
      s1_resampled[i][b] = s1[i];
      st_resampled[i][b] = st[i];
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    out.s1_conf.push_back(BootstrapHalfWidth(s1_resampled[i], bootstrap.confidence));
    out.st_conf.push_back(BootstrapHalfWidth(st_resampled[i], bootstrap.confidence));
  }
  return out;
}

}  // namespace firetrack::sensitivity
