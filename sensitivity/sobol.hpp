#pragma once
// Variance-based (Sobol) indices with Saltelli's sampling and the Saltelli 2010 / Jansen
// estimators, in SALib's layout without second-order indices (DESIGN section 17).
//
// Sampling: a 2k-dimensional Sobol sequence (Boost.Random's boost::random::sobol, the
// first `skip` points skipped) gives A (its first k columns) and B (its last k). For each
// base row j the rows A_j, AB_j^1 .. AB_j^k (A_j with column i taken from B_j), B_j:
// N (k + 2) rows in unit coordinates.
//
// Analysis: y is standardised by its mean and standard deviation (ddof 0) over all rows;
// with V = the variance (ddof 0) of the 2N values of A and B:
//   S1_i = mean(B (AB^i - A)) / V,   ST_i = mean((A - AB^i)^2) / (2 V);
// S1_conf and ST_conf are bootstrap half-widths over the N base rows (bootstrap.hpp; V is
// recomputed for every resample).

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/bootstrap.hpp"

namespace firetrack::sensitivity {

struct SobolSettings {
  int base_samples = 256;  // N [-], [2, 1000000]
};

void ValidateSobol(const SobolSettings& settings);

/// The points of the Sobol sequence skipped before the first base row: the smallest power
/// of two >= N (SALib's recommendation; keeps the balance properties of the first N
/// points used).
std::uint64_t SobolSkip(int base_samples);

/// The design: N (k + 2) rows x k columns in unit coordinates, in the layout above.
Eigen::MatrixXd SaltelliSample(int factors, const SobolSettings& settings);

struct SobolIndices {
  std::vector<double> s1, s1_conf, st, st_conf;  // one per factor
};

/// The indices of `y` (one value per row of the layout above, N (k + 2) values, k =
/// `factors`); the bootstrap draws from core::Rng(seed). Throws std::invalid_argument for a
/// `y` of a length that is no such layout.
SobolIndices AnalyzeSobol(int factors, std::span<const double> y, const BootstrapSettings& bootstrap,
                          std::uint64_t seed);

}  // namespace firetrack::sensitivity
