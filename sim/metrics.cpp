#include "sim/metrics.hpp"

namespace firetrack::sim {

CoverageSample MeasureCoverage(core::BoundaryView b, std::span<const core::UavState> uavs) {
  // Live UAVs in structure-of-arrays form for a tight inner loop.
  constexpr std::size_t kMaxStack = 64;
  double xs[kMaxStack], ys[kMaxStack], r2s[kMaxStack];
  std::vector<double> heap;
  double* x = xs;
  double* y = ys;
  double* r2 = r2s;
  if (uavs.size() > kMaxStack) {
    heap.resize(3 * uavs.size());
    x = heap.data();
    y = x + uavs.size();
    r2 = y + uavs.size();
  }
  std::size_t live = 0;
  for (const core::UavState& u : uavs) {
    if (u.crashed) continue;
    x[live] = u.p_WB.x();
    y[live] = u.p_WB.y();
    r2[live] = u.p_WB.z() * u.p_WB.z();
    ++live;
  }
  CoverageSample s;
  s.total_points = b.size();
  for (const core::BoundaryPoint& p : b) {
    s.total_value += p.fim_value;
    const double px = p.x_m, py = p.y_m;
    for (std::size_t j = 0; j < live; ++j) {
      const double dx = px - x[j], dy = py - y[j];
      if (dx * dx + dy * dy <= r2[j]) {
        s.covered_value += p.fim_value;
        ++s.covered_points;
        break;
      }
    }
  }
  return s;
}

}  // namespace firetrack::sim
