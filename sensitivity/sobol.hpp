#pragma once
// Variance-based (Sobol) indices with Saltelli's sampling and the Saltelli 2010 / Jansen
// estimators, in SALib's layout without second-order indices (docs/design.md section 17).
//
// Sampling: a 2k-dimensional Sobol sequence (Boost.Random's boost::random::sobol, the
// first SobolSkip(N) points skipped) gives A (its first k columns) and B (its last k). For
// each base row j the rows A_j, AB_j^1 .. AB_j^k (A_j with column i taken from B_j), B_j:
// N (k + 2) rows in unit coordinates.
//
// The sequence and the skip: the unscrambled Sobol sequence (Joe and Kuo's direction
// numbers, Gray-code order) counted from its point 0, the origin (0, ..., 0). Boost never
// yields the origin: its first output is point 1, (1/2, ..., 1/2), then (3/4, 1/4, ...),
// (1/4, 3/4, ...), ... So skipping `skip` points discards skip - 1 of Boost's outputs, and
// base row j is point skip + j. This is SALib's skip_values (its sobol_sequence and scipy's
// Sobol both start at the origin), and with N = 2^m the N base rows are the aligned block
// of points [skip, skip + N), skip a multiple of N: each column of A and of B has exactly one
// value in each of the N intervals [i/N, (i+1)/N). Boost's 64-bit integers x become x / 2^64, exact in a double
// (the first 2^53 points have at most 53 significant bits).
//
// Analysis: y is standardised by its mean and standard deviation (ddof 0) over all rows;
// with V = the variance (ddof 0) of the 2N values of A and B:
//   S1_i = mean(B (AB^i - A)) / V,   ST_i = mean((A - AB^i)^2) / (2 V);
// S1_conf and ST_conf are bootstrap half-widths over the N base rows (bootstrap.hpp; V is
// recomputed for every resample, y is standardised once). As SALib's index matrix r, one
// set of resampled base rows serves every factor and both indices: resample after
// resample, N ResampleIndex draws each. A constant y (standard deviation 0) gives NaN
// indices, as in SALib.

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/bootstrap.hpp"
#include "core/param_table_fwd.hpp"

namespace firetrack::sensitivity {

/// The fewest Sobol points skipped: SALib's saltelli.sample skips at least 16 ("16 is
/// arbitrarily selected here to avoid initial points for very low sample sizes").
inline constexpr std::uint64_t kMinSobolSkip = 16;  // [-]

struct SobolSettings {
  int base_samples = 256;  // N [-], [2, 1000000]
};

/// Its keys in a study file's `sobol:` section, with their ranges and meanings (the readers
/// and docs/configuration.md take them from here).
const core::ParamTable<SobolSettings>& SobolParamTable();

/// Throws std::invalid_argument unless base_samples in [2, 1000000].
void ValidateSobol(const SobolSettings& settings);

/// The points of the Sobol sequence skipped before the first base row, counted from the
/// origin (point 0, which Boost does not yield; see above): the smallest power of two >= N,
/// and at least 16 (kMinSobolSkip). That is SALib's default for `skip_values` in
/// `SALib.sample.saltelli.sample` ("a power of 2 >= N, or 16; whichever is greater"), so
/// that SALib's own Saltelli sample of problem.json gives samples.csv's rows for any N; a
/// power of two >= N is a multiple of the smallest one, so the N points used keep the
/// sequence's balance. Throws std::invalid_argument for an N ValidateSobol refuses.
std::uint64_t SobolSkip(int base_samples);

/// The design: N (k + 2) rows x k columns in unit coordinates, in the layout above. Throws
/// std::invalid_argument unless 1 <= k <= 1833 (Boost's table has 3667 dimensions) and N
/// is valid.
Eigen::MatrixXd SaltelliSample(int factors, const SobolSettings& settings);

struct SobolIndices {
  std::vector<double> s1, s1_conf, st, st_conf;  // one per factor
};

/// The indices of `y` (one value per row of the layout above, N (k + 2) values, k =
/// `factors`); the bootstrap draws from core::Rng(seed). Throws std::invalid_argument for a
/// `y` of a length that is no such layout with N >= 2, or settings ValidateBootstrap
/// refuses.
SobolIndices AnalyzeSobol(int factors, std::span<const double> y, const BootstrapSettings& bootstrap,
                          std::uint64_t seed);

}  // namespace firetrack::sensitivity
