#include "fire/fire_history.hpp"

#include <cmath>
#include <stdexcept>

#include "fire/boundary_tracker.hpp"
#include "fire/spread_model.hpp"

namespace firetrack::fire {

namespace {
constexpr double kSecondsPerMinute = 60.0;
}  // namespace

FireHistory::FireHistory(const FireParams& params, const core::Aoi& aoi, int steps, double dt_s)
    : ignition_(MakeHeatSources(params)), map_(aoi, params.cell_m) {
  if (steps < 1 || !(dt_s > 0.0)) throw std::invalid_argument("FireHistory: need steps >= 1, dt_s > 0");
  const double c_mps =
      CentreDriftRate_m_per_min(params.spread_rate_m_per_min, params.wind_speed_mps) /
      kSecondsPerMinute;
  drift_per_step_m_ = dt_s * c_mps *
                      core::Vec2(std::cos(params.wind_direction_rad), std::sin(params.wind_direction_rad));

  BoundaryTracker tracker(map_.nx(), map_.ny());
  auto on_ignite = [&tracker](Cell cell) { tracker.OnIgnite(cell); };
  std::vector<core::Vec2> p_W;
  for (const HeatSource& s : ignition_) p_W.push_back(s.p_W);

  offsets_.reserve(static_cast<std::size_t>(steps) + 1);
  offsets_.push_back(0);
  for (int k = 0; k < steps; ++k) {
    for (std::size_t i = 0; i < p_W.size(); ++i) {
      const core::Vec2 next = p_W[i] + drift_per_step_m_;
      map_.AddSegment(p_W[i], next, ignition_[i].intensity_kw_per_m, on_ignite);
      p_W[i] = next;
    }
    tracker.Extract(map_, points_);
    offsets_.push_back(points_.size());
  }
  points_.shrink_to_fit();
}

}  // namespace firetrack::fire
