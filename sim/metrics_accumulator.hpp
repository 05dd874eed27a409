#pragma once
// What a run measures step by step (DESIGN section 10), apart from energy (EnergyLedger):
// path lengths, tracking errors, crashes, coverage of each B(k), separations and contacts,
// time spent beyond the AOI.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/boundary_point.hpp"
#include "core/uav_state.hpp"
#include "sim/metrics.hpp"

namespace firetrack::sim {

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(int uav_count) : per_uav_(uav_count) {}

  /// The motion of one step: `was_live[i]` says UAV i was live at its start, dp_W[i] is its
  /// displacement [m]; those still flying at its end add |v_WB - v_sp_W| to the tracking error.
  void AddMotion(std::span<const char> was_live, std::span<const core::Vec3> dp_W,
                 std::span<const core::UavState> uavs, std::span<const core::Vec3> v_sp_W);

  /// The end of step k, after its energy was paid: crashes of the step, coverage of `b` by the
  /// live UAVs, separation between them and `new_contacts` contacts.
  void AddStepEnd(int k, std::span<const char> was_live, std::span<const core::UavState> uavs,
                  core::BoundaryView b, int new_contacts);

  /// The end of a step of dt_s: each UAV live at its end and beyond the AOI by more than
  /// its coverage radius (IsBeyondAoi) adds dt_s to its time_outside_aoi_s.
  void AddTimeOutside(std::span<const core::UavState> uavs, const core::Aoi& aoi, double dt_s);

  /// The metrics after `steps` steps, with per-UAV summaries ending in `uavs`; the energy
  /// fields are left for EnergyLedger::Finish.
  RunMetrics Finish(int steps, std::span<const core::UavState> uavs) const;

 private:
  std::vector<UavSummary> per_uav_;
  double coverage_sum_ = 0.0;   // sum of FC over the steps [-]
  CoverageSample last_;         // coverage of the last step
  double tracking_sum_ = 0.0;   // sum of |v_WB - v_sp_W| over live UAV-steps [m/s]
  long tracking_samples_ = 0;
  double min_sep2_ = std::numeric_limits<double>::infinity();  // smallest squared separation [m^2]
  int collisions_ = 0;
  std::vector<double> separation_scratch_;  // live positions x, y, z, then per-column minima
};

}  // namespace firetrack::sim
