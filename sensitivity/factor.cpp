#include "sensitivity/factor.hpp"

#include <cmath>
#include <stdexcept>

namespace firetrack::sensitivity {
namespace {

[[noreturn]] void Refuse(const Factor& factor, const std::string& why) {
  throw std::invalid_argument("factor '" + factor.name + "': " + why);
}

void CheckColumns(const std::vector<Factor>& factors, const Eigen::MatrixXd& m, const char* what) {
  if (static_cast<std::size_t>(m.cols()) != factors.size()) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(m.cols()) + " columns for " +
                                std::to_string(factors.size()) + " factors");
  }
  for (const Factor& f : factors) ValidateFactor(f);
}

}  // namespace

void ValidateFactor(const Factor& factor) {
  if (!std::isfinite(factor.lo) || !std::isfinite(factor.hi)) Refuse(factor, "bounds must be finite");
  if (!(factor.lo < factor.hi)) Refuse(factor, "need lo < hi");
  if (factor.scale == Scale::kLog && !(factor.lo > 0.0)) Refuse(factor, "a log scale needs lo > 0");
}

double ToUnit(const Factor& factor, double x) {
  ValidateFactor(factor);
  if (factor.scale == Scale::kLog) {
    const double ln_lo = std::log(factor.lo);
    return (std::log(x) - ln_lo) / (std::log(factor.hi) - ln_lo);
  }
  const double span = factor.hi - factor.lo, offset = x - factor.lo;
  if (std::isfinite(span) && std::isfinite(offset)) return offset / span;
  // Bounds such as [-1e308, 1e308]: hi - lo overflows, the halves do not.
  return (0.5 * x - 0.5 * factor.lo) / (0.5 * factor.hi - 0.5 * factor.lo);
}

double FromUnit(const Factor& factor, double u) {
  ValidateFactor(factor);
  // std::lerp is exact at u = 0 and u = 1; exp(ln lo) need not be lo, so the log scale
  // returns its end points themselves.
  if (factor.scale == Scale::kLog) {
    if (u == 0.0) return factor.lo;
    if (u == 1.0) return factor.hi;
    return std::exp(std::lerp(std::log(factor.lo), std::log(factor.hi), u));
  }
  return std::lerp(factor.lo, factor.hi, u);
}

Eigen::MatrixXd ToPhysical(const std::vector<Factor>& factors, const Eigen::MatrixXd& u) {
  CheckColumns(factors, u, "ToPhysical");
  Eigen::MatrixXd x(u.rows(), u.cols());
  for (Eigen::Index c = 0; c < u.cols(); ++c) {
    for (Eigen::Index r = 0; r < u.rows(); ++r) x(r, c) = FromUnit(factors[c], u(r, c));
  }
  return x;
}

Eigen::MatrixXd ToUnitMatrix(const std::vector<Factor>& factors, const Eigen::MatrixXd& x) {
  CheckColumns(factors, x, "ToUnitMatrix");
  Eigen::MatrixXd u(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (Eigen::Index r = 0; r < x.rows(); ++r) u(r, c) = ToUnit(factors[c], x(r, c));
  }
  return u;
}

}  // namespace firetrack::sensitivity
