#include "fire/fire_influence_map.hpp"

#include <stdexcept>
#include <string>

namespace firetrack::fire {

FireInfluenceMap::FireInfluenceMap(const core::Aoi& aoi, double cell_m)
    : aoi_(aoi), cell_m_(cell_m) {
  if (!(cell_m > 0.0) || !(aoi.size_x_m >= cell_m) || !(aoi.size_y_m >= cell_m)) {
    throw std::invalid_argument("FireInfluenceMap: need 0 < cell_m <= AOI size, got cell_m = " +
                                std::to_string(cell_m));
  }
  nx_ = static_cast<int>(std::lround(aoi.size_x_m / cell_m));
  ny_ = static_cast<int>(std::lround(aoi.size_y_m / cell_m));
  fim_value_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0.0);
}

bool FireInfluenceMap::Clip(core::Vec2& a, core::Vec2& b) const {
  // Liang-Barsky against [0, size_x] x [0, size_y].
  const core::Vec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x(), aoi_.size_x_m - a.x(), a.y(), aoi_.size_y_m - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to and outside this edge
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const core::Vec2 a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

std::vector<Cell> FireInfluenceMap::SegmentCells(const core::Vec2& a, const core::Vec2& b) const {
  std::vector<Cell> cells;
  core::Vec2 ca = a, cb = b;
  if (!Clip(ca, cb)) return cells;
  Traverse(ca, cb, [&](int ix, int iy) { cells.push_back({ix, iy}); });
  return cells;
}

}  // namespace firetrack::fire
