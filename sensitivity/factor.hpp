#pragma once
// A study's factors and their unit coordinates (docs/design.md section 17): a factor is a named
// parameter with bounds [lo, hi] in its own unit and a scale; samplers draw in unit
// coordinates u in [0, 1] and the study writes and runs physical values x.
//   linear: u = (x - lo) / (hi - lo)
//   log:    u = (ln x - ln lo) / (ln hi - ln lo)   (0 < lo)

#include <string>
#include <vector>

#include <Eigen/Core>

namespace firetrack::sensitivity {

enum class Scale { kLinear, kLog };

struct Factor {
  std::string name;  // the parameter's path ("gains.c5", "airframe.body.mass_kg", "x1")
  double lo = 0.0;   // lower bound, in the parameter's unit
  double hi = 1.0;   // upper bound, > lo
  Scale scale = Scale::kLinear;
};

/// Throws std::invalid_argument (naming the factor) unless lo < hi, both finite, and lo > 0
/// for a log scale.
void ValidateFactor(const Factor& factor);

/// Unit coordinate of the physical value x (not clamped: outside [lo, hi] gives u outside
/// [0, 1]); finite for any finite x and bounds, also when hi - lo overflows ([-1e308, 1e308]:
/// 0 -> 0.5). Throws std::invalid_argument for a factor ValidateFactor refuses.
double ToUnit(const Factor& factor, double x);
/// Physical value at unit coordinate u; FromUnit(f, 0) == lo and FromUnit(f, 1) == hi
/// exactly, finite for u in [0, 1] whatever the finite bounds (std::lerp forms no hi - lo
/// when the signs differ). Throws std::invalid_argument for a factor ValidateFactor refuses.
double FromUnit(const Factor& factor, double u);

/// Every row of `u` (rows x factors.size()) in physical units, and back. Throws
/// std::invalid_argument for another column count or a factor ValidateFactor refuses.
Eigen::MatrixXd ToPhysical(const std::vector<Factor>& factors, const Eigen::MatrixXd& u);
Eigen::MatrixXd ToUnitMatrix(const std::vector<Factor>& factors, const Eigen::MatrixXd& x);

}  // namespace firetrack::sensitivity
