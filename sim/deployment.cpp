#include "sim/deployment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace firetrack::sim {

std::vector<core::Vec2> HexagonalPacking(int n, double radius_m, const core::Vec2& centre) {
  if (n < 1 || !(radius_m > 0.0)) {
    throw std::invalid_argument("HexagonalPacking: need n >= 1 and radius > 0");
  }
  struct Candidate {
    long long distance_um;  // distance rounded to 1e-6 m
    double angle_rad;       // in [0, 2 pi)
    core::Vec2 offset;
  };
  // Rings of lattice points out to a radius that surely holds n of them.
  const int k_max = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))) + 2;
  const core::Vec2 a(2.0 * radius_m, 0.0), b(radius_m, radius_m * std::sqrt(3.0));
  std::vector<Candidate> candidates;
  for (int i = -2 * k_max; i <= 2 * k_max; ++i) {
    for (int j = -k_max; j <= k_max; ++j) {
      const core::Vec2 offset = static_cast<double>(i) * a + static_cast<double>(j) * b;
      double angle = std::atan2(offset.y(), offset.x());
      if (angle < 0.0) angle += 2.0 * std::numbers::pi;
      if (offset.isZero(0.0)) angle = 0.0;
      candidates.push_back({std::llround(offset.norm() * 1e6), angle, offset});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& l, const Candidate& r) {
    if (l.distance_um != r.distance_um) return l.distance_um < r.distance_um;
    return l.angle_rad < r.angle_rad;
  });
  std::vector<core::Vec2> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) points.push_back(centre + candidates[i].offset);
  return points;
}

}  // namespace firetrack::sim
