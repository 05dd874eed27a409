#pragma once
// What a run measures step by step (docs/design.md section 10), apart from energy (EnergyLedger):
// path lengths, tracking errors, crashes, coverage of each B(k), separations and contacts,
// time spent beyond the AOI, the field's chatter (setpoint reversals and saturation), the
// step-end tilts and the steady-flight power of each step (docs/design.md section 19).

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/boundary_point.hpp"
#include "core/uav_state.hpp"
#include "sim/metrics.hpp"
#include "sim/steady_power_curve.hpp"
#include "wind/wind_field.hpp"

namespace firetrack::sim {

/// What the accumulator needs of the run beyond its fleet size.
struct MetricsAccumulatorOptions {
  double max_speed_mps = 5.0;    // the field's horizontal saturation (PotentialFieldParams) [m/s]
  bool sample_tilts = false;     // rigid body: keep every step-end tilt for the percentiles
  const SteadyPowerCurve* steady_power = nullptr;  // rigid body, physical energy: the airframe's
                                                   // steady-flight power by airspeed; null: not measured
  const wind::WindField* wind = nullptr;  // rigid body: the UAVs' wind, whose mean wind at a UAV's
                                          // step-end height its airspeed is taken against (turbulence
                                          // and gusts count as unsteady); null: still air
  double dt_s = 1.0;             // the step [s], > 0
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(int uav_count, const MetricsAccumulatorOptions& params = {})
      : params_(params), per_uav_(uav_count), chatter_(uav_count), v_sp_prev_W_(uav_count, core::Vec2::Zero()) {}

  /// The motion of one step: `was_live[i]` says UAV i was live at its start, dp_W[i] is its
  /// displacement [m]; those still flying at its end add |v_WB - v_sp_W| to the tracking error.
  /// Each UAV live at the start counts its setpoint's reversal against the last step's and its
  /// saturation, and (with a curve) the steady-flight power at its mean horizontal airspeed.
  void AddMotion(std::span<const char> was_live, std::span<const core::Vec3> dp_W,
                 std::span<const core::UavState> uavs, std::span<const core::Vec3> v_sp_W);

  /// The end of step k, after its energy was paid: crashes of the step, coverage of `b` by the
  /// live UAVs, separation between them and `new_contacts` contacts, and (sample_tilts) the
  /// tilt of every UAV live at the step's start and end.
  void AddStepEnd(int k, std::span<const char> was_live, std::span<const core::UavState> uavs,
                  core::BoundaryView b, int new_contacts);

  /// The end of a step of dt_s: each UAV live at its end and beyond the AOI by more than
  /// its coverage radius (IsBeyondAoi) adds dt_s to its time_outside_aoi_s.
  void AddTimeOutside(std::span<const core::UavState> uavs, const core::Aoi& aoi, double dt_s);

  /// The metrics after `steps` steps, with per-UAV summaries ending in `uavs`; the energy
  /// fields (and unsteady_power_w, which needs mean_power_w) are left for EnergyLedger::Finish.
  RunMetrics Finish(int steps, std::span<const core::UavState> uavs) const;

  /// The coverage of the last step's boundary (AddStepEnd's); before any step, none.
  const CoverageSample& last_coverage() const { return last_; }

 private:
  // Per UAV: what its setpoints and steady-flight power add up to.
  struct Chatter {
    long flown_steps = 0;      // steps live at their start
    long saturated_steps = 0;  // ... whose horizontal setpoint is at max_speed_mps
    long reversal_pairs = 0;   // ... with this and the last step's horizontal setpoint non-zero
    long reversals = 0;        // ... of which turned by more than 90 degrees
    double steady_sum_w = 0.0; // sum of the steady-flight power over the flown steps [W]
  };

  MetricsAccumulatorOptions params_;
  std::vector<UavSummary> per_uav_;
  std::vector<Chatter> chatter_;
  std::vector<core::Vec2> v_sp_prev_W_;  // per UAV: the last step's horizontal setpoint [m/s]
  std::vector<double> tilts_rad_;        // sample_tilts: every step-end tilt of a live UAV [rad]
  double coverage_sum_ = 0.0;   // sum of FC over the steps [-]
  CoverageSample last_;         // coverage of the last step
  double tracking_sum_ = 0.0;   // sum of |v_WB - v_sp_W| over live UAV-steps [m/s]
  long tracking_samples_ = 0;
  double min_sep2_ = std::numeric_limits<double>::infinity();  // smallest squared separation [m^2]
  int collisions_ = 0;
  std::vector<double> separation_scratch_;  // live positions x, y, z, then per-column minima
};

}  // namespace firetrack::sim
