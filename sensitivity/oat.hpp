#pragma once
// One-at-a-time sweeps (docs/design.md section 17): each factor in turn over `points` evenly spaced
// unit coordinates 0, 1/(points-1), ..., 1 (physical values evenly spaced on its scale),
// the other factors at the base point.

#include <span>
#include <vector>

#include <Eigen/Core>

#include "core/param_table_fwd.hpp"

namespace firetrack::sensitivity {

struct OatSettings {
  int points = 5;  // values per factor [-], [2, 10000]
};

/// Its keys in a study file's `oat:` section, with their ranges and meanings (the readers
/// and docs/configuration.md take them from here).
const core::ParamTable<OatSettings>& OatParamTable();

/// Throws std::invalid_argument unless points in [2, 10000].
void ValidateOat(const OatSettings& settings);

/// The design: k x points rows (factor 0's sweep, then factor 1's, ...) x k columns in unit
/// coordinates; `base_u` (k values, may lie outside [0, 1]) holds the other factors. Throws
/// std::invalid_argument for k = 0 or settings ValidateOat refuses.
Eigen::MatrixXd OatSample(const Eigen::VectorXd& base_u, const OatSettings& settings);

struct OatIndices {
  std::vector<double> low;    // y at the lower bound, per factor
  std::vector<double> high;   // y at the upper bound
  std::vector<double> range;  // max - min of y over the sweep
};

/// The summary of `y` (one value per row of the design above) for k = `factors`. Throws
/// std::invalid_argument for a `y` of another length, factors < 1 or points outside
/// [2, 10000].
OatIndices AnalyzeOat(int factors, int points, std::span<const double> y);

}  // namespace firetrack::sensitivity
