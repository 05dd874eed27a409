#include "sim/metrics_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace firetrack::sim {

namespace {

// Lowers col_min[j] to the squared distance from point i to point j, for every pair i < j of
// the n points (x, y, z): the smallest entry is then the smallest squared separation. The
// distance is Eigen's (p_i - p_j).squaredNorm() for a 3-vector, (dx^2 + dy^2) + dz^2 (two
// lanes, then the third: pinned by a test). Per-column minima keep the loop free of a
// reduction, so it vectorises; the AVX2 clone enables no FMA, so every clone computes the
// same bits.
__attribute__((target_clones("avx2", "default")))
void LowerSeparations(const double* __restrict x, const double* __restrict y, const double* __restrict z,
                      std::size_t n, double* __restrict col_min) {
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      const double d2 = (dx * dx + dy * dy) + dz * dz;
      col_min[j] = d2 < col_min[j] ? d2 : col_min[j];
    }
  }
}

// A setpoint is "at" the saturation within this relative tolerance: rescaling to max_speed_mps
// leaves the norm a few ulps (~1e-16 relative) off, anything unsaturated is far below.
constexpr double kSaturationRelTol = 1e-9;

}  // namespace

void MetricsAccumulator::AddMotion(std::span<const char> was_live, std::span<const core::Vec3> dp_W,
                                   std::span<const core::UavState> uavs, std::span<const core::Vec3> v_sp_W) {
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const core::Vec2 v_sp_xy = v_sp_W[i].head<2>();
    const core::Vec2 v_prev_xy = v_sp_prev_W_[i];
    v_sp_prev_W_[i] = v_sp_xy;
    if (!was_live[i]) continue;
    // The field's chatter: saturation, and a turn of more than 90 degrees from the last
    // step's setpoint when both are non-zero (at step 0 the last one is zero: no pair).
    Chatter& c = chatter_[i];
    ++c.flown_steps;
    const double speed = v_sp_xy.norm();
    if (std::abs(speed - params_.max_speed_mps) <= kSaturationRelTol * params_.max_speed_mps) ++c.saturated_steps;
    if (!v_sp_xy.isZero(0.0) && !v_prev_xy.isZero(0.0)) {
      ++c.reversal_pairs;
      if (v_sp_xy.dot(v_prev_xy) < 0.0) ++c.reversals;
    }
    // Steady-flight power at the step's mean horizontal airspeed (vertical motion ignored).
    if (params_.steady_power != nullptr) {
      const core::Vec2 wind_xy = params_.wind != nullptr ? core::Vec2(params_.wind->MeanAt_W(uavs[i].p_WB.z()).head<2>())
                                                         : core::Vec2::Zero();
      const core::Vec2 v_air = dp_W[i].head<2>() / params_.dt_s - wind_xy;
      c.steady_sum_w += params_.steady_power->Power_w(v_air.norm());
    }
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
  if (params_.sample_tilts) {
    for (std::size_t i = 0; i < n; ++i) {
      if (was_live[i] && !uavs[i].crashed) tilts_rad_.push_back(TiltOf_rad(uavs[i].q_WB));
    }
  }
  last_ = MeasureCoverage(b, uavs);
  coverage_sum_ += last_.weighted();
  // Contacts (as the fleet model detects them) and separation between live UAVs: all pairs
  // of the live positions, as structure of arrays (the minimum is exact in any order).
  collisions_ += new_contacts;
  std::size_t live = 0;
  for (const core::UavState& u : uavs) live += u.crashed ? 0 : 1;
  separation_scratch_.assign(4 * live, std::numeric_limits<double>::infinity());
  double* x = separation_scratch_.data();
  double* y = x + live;
  double* z = y + live;
  double* col_min = z + live;
  std::size_t j = 0;
  for (const core::UavState& u : uavs) {
    if (u.crashed) continue;
    x[j] = u.p_WB.x();
    y[j] = u.p_WB.y();
    z[j] = u.p_WB.z();
    ++j;
  }
  LowerSeparations(x, y, z, live, col_min);
  for (j = 0; j < live; ++j) min_sep2_ = std::min(min_sep2_, col_min[j]);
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
  // Chatter and steady power: per UAV, and over the fleet from counts and sums in UAV order.
  const auto share = [](long part, long whole) {
    return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
  };
  Chatter fleet;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const Chatter& c = chatter_[i];
    UavSummary& s = m.per_uav[i];
    s.setpoint_reversal_fraction = share(c.reversals, c.reversal_pairs);
    s.setpoint_saturation_fraction = share(c.saturated_steps, c.flown_steps);
    if (params_.steady_power != nullptr && c.flown_steps > 0) s.steady_power_w = c.steady_sum_w / c.flown_steps;
    fleet.flown_steps += c.flown_steps;
    fleet.saturated_steps += c.saturated_steps;
    fleet.reversal_pairs += c.reversal_pairs;
    fleet.reversals += c.reversals;
    fleet.steady_sum_w += c.steady_sum_w;
  }
  m.setpoint_reversal_fraction = share(fleet.reversals, fleet.reversal_pairs);
  m.setpoint_saturation_fraction = share(fleet.saturated_steps, fleet.flown_steps);
  if (params_.steady_power != nullptr && fleet.flown_steps > 0) {
    m.steady_power_w = fleet.steady_sum_w / static_cast<double>(fleet.flown_steps);
  }
  if (!tilts_rad_.empty()) {
    std::vector<double> sorted = tilts_rad_;
    std::sort(sorted.begin(), sorted.end());
    m.tilt_p50_rad = SortedQuantile(sorted, 0.5);
    m.tilt_p90_rad = SortedQuantile(sorted, 0.9);
  }
  m.min_separation_m = std::sqrt(min_sep2_);  // infinite with fewer than two live UAVs
  return m;
}

}  // namespace firetrack::sim
