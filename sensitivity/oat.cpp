#include "sensitivity/oat.hpp"

#include "core/param_table.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace firetrack::sensitivity {
namespace {

constexpr int kMinPoints = 2;      // [-], a sweep needs both bounds
constexpr int kMaxPoints = 10000;  // [-]

}  // namespace

const core::ParamTable<OatSettings>& OatParamTable() {
  static const core::ParamTable<OatSettings> table = [] {
    core::ParamTable<OatSettings> t("oat");
    t.Integer("points", &OatSettings::points, core::Closed(kMinPoints, kMaxPoints),
              "values per factor, evenly spaced on its scale between its bounds");
    return t;
  }();
  return table;
}

void ValidateOat(const OatSettings& settings) {
  if (settings.points < kMinPoints || settings.points > kMaxPoints) {
    throw std::invalid_argument("oat: points must be in [2, 10000], got " + std::to_string(settings.points));
  }
}

Eigen::MatrixXd OatSample(const Eigen::VectorXd& base_u, const OatSettings& settings) {
  ValidateOat(settings);
  const Eigen::Index k = base_u.size();
  if (k < 1) throw std::invalid_argument("OatSample: need at least one factor");
  const Eigen::Index points = settings.points;
  Eigen::MatrixXd u(k * points, k);
  for (Eigen::Index f = 0; f < k; ++f) {
    for (Eigen::Index j = 0; j < points; ++j) {
      // The base point, with factor f at j / (points - 1): exactly 0 and 1 at the ends.
      u.row(f * points + j) = base_u.transpose();
      u(f * points + j, f) = static_cast<double>(j) / static_cast<double>(points - 1);
    }
  }
  return u;
}

OatIndices AnalyzeOat(int factors, int points, std::span<const double> y) {
  ValidateOat(OatSettings{.points = points});
  if (factors < 1) throw std::invalid_argument("AnalyzeOat: need at least one factor");
  const auto k = static_cast<std::size_t>(factors);
  const auto n = static_cast<std::size_t>(points);
  if (y.size() != k * n) {
    throw std::invalid_argument("AnalyzeOat: " + std::to_string(y.size()) + " outputs for " + std::to_string(k) +
                                " factors x " + std::to_string(n) + " points");
  }
  OatIndices out;
  for (std::size_t f = 0; f < k; ++f) {
    const std::span<const double> sweep = y.subspan(f * n, n);
    const auto [lo, hi] = std::minmax_element(sweep.begin(), sweep.end());
    out.low.push_back(sweep.front());
    out.high.push_back(sweep.back());
    out.range.push_back(*hi - *lo);
  }
  return out;
}

}  // namespace firetrack::sensitivity
