#include "sim/association.hpp"

#include <limits>

namespace firetrack::sim {

void Association::Offer(std::vector<Candidate>& best, std::size_t begin, int& count, int m,
                        Candidate c) {
  if (count == m && !(c.d2 < best[begin + m - 1].d2)) return;
  int i = count < m ? count++ : m - 1;
  // Shift larger entries right; equal distances keep the earlier (lower) boundary index first.
  while (i > 0 && c.d2 < best[begin + i - 1].d2) {
    best[begin + i] = best[begin + i - 1];
    --i;
  }
  best[begin + i] = c;
}

void Association::Compute(core::BoundaryView b, std::span<const core::UavState> uavs,
                          const control::PotentialFieldParams& params) {
  const int n = static_cast<int>(uavs.size());
  const int m = params.boundary_points;
  const bool centroid = params.boundary_target == control::BoundaryTarget::kCentroid;
  target_weight_ = centroid ? static_cast<double>(m) : 1.0;

  live_.clear();
  ux_.clear();
  uy_.clear();
  ur2_.clear();
  for (int k = 0; k < n; ++k) {
    if (uavs[k].crashed) continue;
    live_.push_back(k);
    ux_.push_back(uavs[k].p_WB.x());
    uy_.push_back(uavs[k].p_WB.y());
    ur2_.push_back(uavs[k].p_WB.z() * uavs[k].p_WB.z());
  }
  const int live = static_cast<int>(live_.size());
  best_.assign(static_cast<std::size_t>(n) * m, Candidate{0.0, 0});
  best_count_.assign(n, 0);
  cx_.assign(n, 0.0);
  cy_.assign(n, 0.0);
  cv_.assign(n, 0.0);
  covered_intensity_.assign(n, 0.0);
  associated_count_.assign(n, 0);

  // One pass over the boundary: nearest live UAV (lowest index on ties) and coverage sums.
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double px = b[i].x_m, py = b[i].y_m, v = b[i].fim_value;
    double best_d2 = std::numeric_limits<double>::infinity();
    int best_j = -1;
    for (int j = 0; j < live; ++j) {
      const double dx = px - ux_[j], dy = py - uy_[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 <= ur2_[j]) covered_intensity_[live_[j]] += v;
      if (d2 < best_d2) {
        best_d2 = d2;
        best_j = j;
      }
    }
    if (best_j < 0) break;  // no live UAV
    const int k = live_[best_j];
    ++associated_count_[k];
    Offer(best_, static_cast<std::size_t>(k) * m, best_count_[k], m,
          Candidate{best_d2, static_cast<int>(i)});
    cx_[k] += px;
    cy_[k] += py;
    cv_[k] += v;
  }

  // UAVs that got no point use the m nearest overall.
  for (int k : live_) {
    if (associated_count_[k] > 0 || b.empty()) continue;
    const double x = uavs[k].p_WB.x(), y = uavs[k].p_WB.y();
    const std::size_t begin = static_cast<std::size_t>(k) * m;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double dx = b[i].x_m - x, dy = b[i].y_m - y;
      Offer(best_, begin, best_count_[k], m, Candidate{dx * dx + dy * dy, static_cast<int>(i)});
    }
    if (centroid) {
      for (int t = 0; t < best_count_[k]; ++t) {
        const core::BoundaryPoint& p = b[best_[begin + t].index];
        cx_[k] += p.x_m;
        cy_[k] += p.y_m;
        cv_[k] += p.fim_value;
      }
    }
  }

  // Targets per UAV.
  targets_.clear();
  target_offset_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    target_offset_[k] = targets_.size();
    const int count = best_count_[k];
    if (count == 0) continue;
    if (centroid) {
      const double w = associated_count_[k] > 0 ? associated_count_[k] : count;
      targets_.push_back({static_cast<float>(cx_[k] / w), static_cast<float>(cy_[k] / w), cv_[k] / w});
    } else {
      const std::size_t begin = static_cast<std::size_t>(k) * m;
      for (int t = 0; t < count; ++t) targets_.push_back(b[best_[begin + t].index]);
    }
  }
  target_offset_[n] = targets_.size();

  // Neighbours within range, horizontal distance, inclusive.
  const double range2 = params.neighbour_range_m * params.neighbour_range_m;
  neighbours_.clear();
  neighbour_offset_.assign(n + 1, 0);
  for (int a = 0; a < n; ++a) {
    neighbour_offset_[a] = neighbours_.size();
    if (uavs[a].crashed) continue;
    for (int j = 0; j < live; ++j) {
      const int c = live_[j];
      if (c == a) continue;
      const double dx = ux_[j] - uavs[a].p_WB.x(), dy = uy_[j] - uavs[a].p_WB.y();
      if (dx * dx + dy * dy <= range2) neighbours_.push_back(c);
    }
  }
  neighbour_offset_[n] = neighbours_.size();
}

}  // namespace firetrack::sim
