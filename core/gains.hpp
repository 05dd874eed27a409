#pragma once
// The 20 potential-field gains in the paper's chromosome order (c1..c10, e1..e10).

#include <array>
#include <vector>

#include "core/param_table_fwd.hpp"

namespace firetrack::core {

constexpr int kGainPairs = 10;                  // coefficients (and exponents) per chromosome
constexpr int kGeneCount = 2 * kGainPairs;      // genes per chromosome
constexpr double kCoefficientBound = 500000.0;  // c in [-bound, bound] (paper section IV.C)
constexpr double kExponentBound = 2.0;          // e in [-bound, bound]

/// Gains of PF_nd (c1, c2), PF_nI (c3, c4), PF_fb (c5, c6), PF_fI (c7, c8), PF_alt (c9, c10)
/// with the matching exponents e1..e10. Index 0 holds c1 / e1.
struct Gains {
  std::array<double, kGainPairs> c{};  // coefficients, [-5e5, 5e5]
  std::array<double, kGainPairs> e{};  // exponents, [-2, 2]

  /// The chromosome (c1..c10, e1..e10).
  std::vector<double> ToGenes() const;
  /// From a chromosome of exactly 20 genes; throws std::invalid_argument otherwise.
  static Gains FromGenes(const std::vector<double>& genes);
  /// Lower and upper bound of gene i (0-based).
  static double LowerBound(int gene) { return gene < kGainPairs ? -kCoefficientBound : -kExponentBound; }
  static double UpperBound(int gene) { return gene < kGainPairs ? kCoefficientBound : kExponentBound; }
};

/// The gains file's keys (name, description, potential_fields.c and .e): the gains schema.
const ParamTable<Gains>& GainsParamTable();

}  // namespace firetrack::core
