#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "wind/wind_params.hpp"

namespace firetrack::sim {

const char* TurbulenceSummary::level() const { return wind::LevelName(w20_mps); }

namespace {

// Marks in covered[i] (0 or 1) whether point i lies in the circle (ux, uy, r2); branch-free
// so that it vectorises.
// AVX2 clones (chosen at load time) only widen the vectors: no FMA is enabled,
// so every clone computes the same bits.
__attribute__((target_clones("avx2", "default")))
void MarkCovered(const double* __restrict x, const double* __restrict y, std::size_t np,
                 double ux, double uy, double r2, double* __restrict covered) {
  for (std::size_t i = 0; i < np; ++i) {
    const double dx = x[i] - ux, dy = y[i] - uy;
    const double inside = dx * dx + dy * dy <= r2 ? 1.0 : 0.0;
    covered[i] = covered[i] > inside ? covered[i] : inside;
  }
}

}  // namespace

double SortedQuantile(std::span<const double> sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

double DistanceOutsideAoi_m(const core::Vec2& p_W, const core::Aoi& aoi) {
  const double dx = std::max({0.0, -p_W.x(), p_W.x() - aoi.size_x_m});
  const double dy = std::max({0.0, -p_W.y(), p_W.y() - aoi.size_y_m});
  return std::hypot(dx, dy);
}

CoverageSample MeasureCoverage(core::BoundaryView b, std::span<const core::UavState> uavs) {
  const std::size_t np = b.size();
  std::vector<double> scratch(3 * np, 0.0);
  double* x = scratch.data();
  double* y = x + np;
  double* covered = y + np;
  for (std::size_t i = 0; i < np; ++i) {
    x[i] = b[i].x_m;
    y[i] = b[i].y_m;
  }
  for (const core::UavState& u : uavs) {
    if (u.crashed) continue;
    MarkCovered(x, y, np, u.p_WB.x(), u.p_WB.y(), u.p_WB.z() * u.p_WB.z(), covered);
  }
  // Sums in boundary order.
  CoverageSample s;
  s.total_points = np;
  for (std::size_t i = 0; i < np; ++i) {
    s.total_value += b[i].fim_value;
    if (covered[i] > 0.0) {
      s.covered_value += b[i].fim_value;
      ++s.covered_points;
    }
  }
  return s;
}

}  // namespace firetrack::sim
