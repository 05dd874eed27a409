#include "sim/metrics_accumulator.hpp"

#include <algorithm>
#include <cmath>

namespace firetrack::sim {

void MetricsAccumulator::AddMotion(std::span<const char> was_live, std::span<const core::Vec3> dp_W,
                                   std::span<const core::UavState> uavs, std::span<const core::Vec3> v_sp_W) {
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (!was_live[i]) continue;
    UavSummary& s = per_uav_[i];
    s.distance_m += dp_W[i].norm();
    if (uavs[i].crashed) continue;  // crashed during the step: no tracking sample
    const double e = (uavs[i].v_WB - v_sp_W[i]).norm();
    s.tracking_error_mps += e;
    tracking_sum_ += e;
    ++tracking_samples_;
    ++s.live_steps;
  }
}

void MetricsAccumulator::AddStepEnd(int k, std::span<const char> was_live, std::span<const core::UavState> uavs,
                                    core::BoundaryView b, int new_contacts) {
  const std::size_t n = uavs.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!was_live[i] || !uavs[i].crashed) continue;
    per_uav_[i].crashed = true;
    per_uav_[i].crashed_step = k;
    per_uav_[i].crash_cause = uavs[i].crash_cause;
  }
  last_ = MeasureCoverage(b, uavs);
  coverage_sum_ += last_.weighted();
  // Contacts (as the fleet model detects them) and separation between live UAVs.
  collisions_ += new_contacts;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (uavs[i].crashed || uavs[j].crashed) continue;
      min_sep2_ = std::min(min_sep2_, (uavs[i].p_WB - uavs[j].p_WB).squaredNorm());
    }
  }
}

void MetricsAccumulator::AddTimeOutside(std::span<const core::UavState> uavs, const core::Aoi& aoi, double dt_s) {
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (!uavs[i].crashed && IsBeyondAoi(uavs[i].p_WB, aoi)) per_uav_[i].time_outside_aoi_s += dt_s;
  }
}

RunMetrics MetricsAccumulator::Finish(int steps, std::span<const core::UavState> uavs) const {
  RunMetrics m;
  m.uav_count = static_cast<int>(uavs.size());
  m.steps = steps;
  m.coverage_final = last_.weighted();
  m.coverage_points_final = last_.points();
  m.coverage_mean = coverage_sum_ / steps;
  m.collisions = collisions_;
  m.per_uav = per_uav_;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    UavSummary& s = m.per_uav[i];
    s.final_state = uavs[i];
    s.max_tilt_rad = uavs[i].max_tilt_rad;
    if (s.live_steps > 0) s.tracking_error_mps /= s.live_steps;
    m.max_tilt_rad = std::max(m.max_tilt_rad, uavs[i].max_tilt_rad);
    m.crashed += s.crashed ? 1 : 0;
    m.distance_flown_m += s.distance_m;
    m.time_outside_aoi_s += s.time_outside_aoi_s;
  }
  m.tracking_error_mps = tracking_samples_ > 0 ? tracking_sum_ / tracking_samples_ : 0.0;
  m.min_separation_m = std::sqrt(min_sep2_);  // infinite with fewer than two live UAVs
  return m;
}

}  // namespace firetrack::sim
