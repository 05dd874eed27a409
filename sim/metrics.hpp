#pragma once
// Fire coverage (eq. 11, docs/design.md section 10) and the run summary.

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "core/boundary_point.hpp"
#include "core/types.hpp"
#include "control/potential_field_params.hpp"
#include "core/uav_state.hpp"
#include "energy/battery_model.hpp"
#include "sim/model_kinds.hpp"

namespace firetrack::sim {

/// Coverage of one boundary by the live UAVs: a point is covered when it lies within the
/// horizontal coverage radius (= altitude) of at least one of them; counted once.
struct CoverageSample {
  double covered_value = 0.0;  // sum of fim_value of covered points
  double total_value = 0.0;    // sum of fim_value of all points
  std::size_t covered_points = 0;
  std::size_t total_points = 0;

  /// Intensity-weighted coverage FC; 1 when there is no boundary (nothing to cover).
  double weighted() const { return total_value > 0.0 ? covered_value / total_value : 1.0; }
  /// Unweighted share of points covered; 1 when there is no boundary.
  double points() const {
    return total_points > 0 ? static_cast<double>(covered_points) / static_cast<double>(total_points) : 1.0;
  }
};

CoverageSample MeasureCoverage(core::BoundaryView b, std::span<const core::UavState> uavs);

/// How far the horizontal position p_W lies outside the AOI rectangle: the distance to its
/// nearest point [m]; 0 on and inside the edges.
double DistanceOutsideAoi_m(const core::Vec2& p_W, const core::Aoi& aoi);

/// Whether a live UAV at p_WB has left the AOI by more than its coverage radius (= its
/// altitude, docs/design.md section 10): its coverage circle then misses the AOI, and with it every
/// boundary point (they lie inside the AOI).
inline bool IsBeyondAoi(const core::Vec3& p_WB, const core::Aoi& aoi) {
  return DistanceOutsideAoi_m(p_WB.head<2>(), aoi) > p_WB.z();
}

/// Angle between z_B and +z_W of the attitude q_WB [rad]: cos = 1 - 2 (x^2 + y^2) for a unit
/// quaternion, taken through atan2 so that small tilts keep their digits (trajectory.csv's
/// tilt_deg, the tilt percentiles).
inline double TiltOf_rad(const core::Quat& q_WB) {
  return 2.0 * std::atan2(std::hypot(q_WB.x(), q_WB.y()), std::hypot(q_WB.w(), q_WB.z()));
}

/// The p-quantile (p in [0, 1]) of `sorted` (ascending, non-empty): linear between the order
/// statistics at rank h = (n - 1) p (Hyndman and Fan's type 7, numpy's default).
double SortedQuantile(std::span<const double> sorted, double p);

/// Per-UAV summary of a run.
struct UavSummary {
  double energy_initial_j = 0.0;
  double energy_remaining_j = 0.0;
  double distance_m = 0.0;     // path length flown (3D) [m]
  bool crashed = false;
  int crashed_step = -1;       // step at which it crashed, -1 if it did not
  core::CrashCause crash_cause = core::CrashCause::kNone;
  double tracking_error_mps = 0.0;  // mean over its live steps of |v_WB - v_sp| at the step's end [m/s]
  double max_tilt_rad = 0.0;        // largest tilt from level during the run [rad]
  int live_steps = 0;               // steps it flew (ended without having crashed before)
  double time_outside_aoi_s = 0.0;  // dt for each step it ended live and beyond the AOI by more
                                    // than its coverage radius (IsBeyondAoi) [s]
  double mean_power_w = 0.0;        // mean power drawn over the steps it paid for [W]
  double soc_final = std::numeric_limits<double>::quiet_NaN();  // physical: battery SoC at the end [-]
  double battery_losses_j = 0.0;    // physical: heat in the battery's resistances [J]
  energy::BatteryEmptyCause battery_empty_cause = energy::BatteryEmptyCause::kNone;  // physical: why it emptied
  double setpoint_reversal_fraction = 0.0;    // as RunMetrics', over this UAV's steps [-]
  double setpoint_saturation_fraction = 0.0;  // as RunMetrics', over this UAV's steps [-]
  double steady_power_w = std::numeric_limits<double>::quiet_NaN();    // as RunMetrics', this UAV's [W]
  double unsteady_power_w = std::numeric_limits<double>::quiet_NaN();  // mean_power_w - steady_power_w [W]
  core::UavState final_state;
};

/// The run summary behind metrics.json (docs/design.md section 14).
/// The Dryden turbulence of a rigid-body run (docs/model.md "Wind"): W20 and the scales at the
/// launch altitude (the UAVs' own height sets them as they fly).
struct TurbulenceSummary {
  double w20_mps = 0.0;      // 0: no turbulence [m/s]
  double height_m = 0.0;     // the launch altitude the scales below are for [m]
  double length_u_m = 0.0;   // L_u = L_v [m]
  double length_w_m = 0.0;   // L_w [m]
  double sigma_u_mps = 0.0;  // sigma_u = sigma_v [m/s]
  double sigma_w_mps = 0.0;  // [m/s]

  /// "off", "light", "moderate", "severe" (W20 exactly one of MIL-F-8785C's levels) or "custom".
  const char* level() const;
};

struct RunMetrics {
  std::string scenario;
  int uav_count = 0;
  int steps = 0;
  double dt_s = 0.0;
  Dynamics dynamics = Dynamics::kKinematic;
  EnergyModel energy_model = EnergyModel::kIdealised;
  control::FieldMode field_mode = control::FieldMode::kPaper;  // the scenario's control.field_mode
  int replicate = 0;                  // launch-jitter replicate (RunOptions::replicate); 0: unjittered
  double coverage_final = 0.0;        // FC at the last step, [0, 1]
  double coverage_mean = 0.0;         // FC averaged over all steps, [0, 1]
  double coverage_points_final = 0.0; // unweighted share at the last step, [0, 1]
  double energy_remaining = 0.0;      // RE (eq. 12) as the run's energy model counts it, [0, 1]
  double energy_remaining_idealised = 0.0;  // RE of the paper's per-step rule on the flown path, [0, 1]
  double energy_remaining_physical = std::numeric_limits<double>::quiet_NaN();  // RE from the batteries; NaN (JSON null) under idealised energy
  double energy_remaining_uncrashed = 0.0;  // RE with a crashed UAV's unspent energy counted as spent, [0, 1]
                                            // (evolve's energy objective under rigid-body dynamics)
  double mean_power_w = 0.0;          // mean power per UAV over the steps paid for [W]
  int collisions = 0;                 // UAV pairs coming closer than the collision distance
  int crashed = 0;                    // UAVs crashed
  double min_separation_m = 0.0;      // smallest 3D distance between two live UAVs, any step;
                                      // infinite with fewer than two (JSON: null)
  double distance_flown_m = 0.0;      // sum over UAVs
  double tracking_error_mps = 0.0;    // mean over live UAV-steps of |v_WB - v_sp| at the end of
                                      // each step [m/s]; 0 under kinematic dynamics
  double max_tilt_rad = 0.0;          // largest tilt from level of any UAV, any physics step [rad]
  double time_outside_aoi_s = 0.0;    // sum of the per-UAV time_outside_aoi_s, in UAV order [s];
                                      // 0 under kinematic dynamics (the setpoint keeps UAVs inside)
  // Field chatter (docs/design.md section 19). A UAV's step k is "flown" when the UAV was live at its
  // start (its setpoint came from the field; the steps mean_power_w averages).
  double setpoint_reversal_fraction = 0.0;    // of the flown steps k >= 1 of each UAV whose horizontal
                                              // setpoint and step k - 1's are both non-zero, the share
                                              // with dot(v_sp_xy(k-1), v_sp_xy(k)) < 0; 0 without such [-]
  double setpoint_saturation_fraction = 0.0;  // of the flown UAV-steps, the share whose horizontal setpoint
                                              // speed is within 1e-9 relative of max_speed_mps; 0 without [-]
  double tilt_p50_rad = 0.0;                  // rigid body: median of the step-end tilt (TiltOf_rad) over
                                              // the UAV-steps that end live; 0 for kinematic runs [rad]
  double tilt_p90_rad = 0.0;                  // ... its 0.9 quantile (SortedQuantile) [rad]
  double steady_power_w = std::numeric_limits<double>::quiet_NaN();  // rigid body, physical energy: mean over
                                              // the flown UAV-steps of the steady-flight power at the step's
                                              // horizontal airspeed |dp_W.xy / dt - wind_W.xy|; NaN otherwise [W]
  double unsteady_power_w = std::numeric_limits<double>::quiet_NaN();  // mean_power_w - steady_power_w [W]
  double physics_hz = 0.0;            // rigid body: physics rate [Hz]; 0 for kinematic runs
  std::string airframe;               // rigid body: the airframe's name; empty for kinematic runs
  TurbulenceSummary turbulence;       // rigid body: the Dryden turbulence flown; zeros for kinematic runs
  double wall_time_s = 0.0;           // simulation loop only (the fire history excluded)
  std::vector<UavSummary> per_uav;
};

}  // namespace firetrack::sim
