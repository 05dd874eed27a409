#include "env/observation.hpp"

#include <algorithm>
#include <stdexcept>

namespace firetrack::env {

namespace {

// UAV i's row.
void ObserveUav(const sim::RunState& state, const ObservationLayout& layout, int i,
                std::span<double> row, std::vector<std::pair<double, int>>& scratch) {
  const core::UavState& u = state.uavs[i];
  std::fill(row.begin(), row.end(), 0.0);
  for (int a = 0; a < 3; ++a) {
    row[ObservationLayout::kPosition + a] = u.p_WB[a];
    row[ObservationLayout::kVelocity + a] = u.v_WB[a];
  }
  const double initial_j = state.energy.initial_energy_j();
  row[ObservationLayout::kEnergy] = initial_j > 0.0 ? u.energy_j / initial_j : 0.0;
  row[ObservationLayout::kLive] = u.crashed ? 0.0 : 1.0;
  row[ObservationLayout::kTilt] = sim::TiltOf_rad(u.q_WB);
  if (u.crashed) return;
  const auto targets = state.association.targets(i);
  const int t_count = std::min<int>(static_cast<int>(targets.size()), layout.target_slots);
  row[ObservationLayout::kTargetCount] = t_count;
  for (int t = 0; t < t_count; ++t) {
    double* slot = row.data() + layout.first_target() + ObservationLayout::kTargetWidth * t;
    slot[0] = static_cast<double>(targets[t].x_m) - u.p_WB.x();
    slot[1] = static_cast<double>(targets[t].y_m) - u.p_WB.y();
    slot[2] = targets[t].fim_value;
  }
  scratch.clear();
  for (int j : state.association.neighbours(i)) {
    scratch.emplace_back((state.uavs[j].p_WB - u.p_WB).squaredNorm(), j);
  }
  const int n_count = std::min<int>(static_cast<int>(scratch.size()), layout.neighbour_slots);
  std::partial_sort(scratch.begin(), scratch.begin() + n_count, scratch.end());  // ties: lower index
  row[ObservationLayout::kNeighbourCount] = n_count;
  for (int k = 0; k < n_count; ++k) {
    double* slot = row.data() + layout.first_neighbour() + ObservationLayout::kNeighbourWidth * k;
    const core::Vec3 d = state.uavs[scratch[k].second].p_WB - u.p_WB;
    slot[0] = d.x();
    slot[1] = d.y();
    slot[2] = d.z();
  }
}

}  // namespace

void Observe(const sim::RunModel& model, const sim::RunState& state, const ObservationLayout& layout,
             std::span<double> out, std::vector<std::pair<double, int>>& scratch) {
  const int n = model.uav_count();
  const auto row_size = static_cast<std::size_t>(layout.row_size());
  if (out.size() != row_size * static_cast<std::size_t>(n)) {
    throw std::invalid_argument("Observe: the observation needs uav_count x row_size numbers");
  }
  for (int i = 0; i < n; ++i) ObserveUav(state, layout, i, out.subspan(i * row_size, row_size), scratch);
}

}  // namespace firetrack::env
