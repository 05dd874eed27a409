#pragma once
// The runs of `firetrack reproduce` after the evolution (paper section V, docs/design.md section 14)
// as a plan, one batch and a summary: a job table keyed by (scenario, fleet size, dynamics,
// energy model, boundary target, gains), run as one batch through the batch seam, and the
// numbers the report shows, computed from the results. report::ReproductionMarkdown only
// formats them.

#include <cstddef>
#include <string>
#include <vector>

#include "control/potential_field_params.hpp"
#include "core/gains.hpp"
#include "sim/airframe.hpp"
#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

struct ReproductionOptions {
  int uav_count = 15;                 // the experiment's fleet
  int ablation_uav_count = 8;         // the reduced fleet (may equal uav_count)
  std::size_t train_count = 3;        // the context's first train_count scenarios are the training set
  core::Gains balanced;               // the evolved gains
  core::Gains hand_tuned;             // the reference gains
  bool rigid_body = true;             // also fly the balanced gains as rigid bodies on batteries
  std::vector<int> airframes;         // rigid body: per scenario, its airframe's index in the context
  bool replays = true;                // record the trajectories of the main fleet's figure runs
                                      // (kinematic, and rigid body in each field mode), for their
                                      // replay.html and comparison pages (docs/design.md section 18)
  int replicates = 1;                 // kinematic runs: launch-jitter replicates 0..n-1 of each (>= 1;
                                      // replicate 0 is the unjittered launch, the figures' run)
  int rigid_replicates = 1;           // rigid-body runs: likewise (>= 1)
  bool smooth_rigid_body = false;     // also fly the main fleet's rigid-body runs with field_mode smooth
  std::size_t transfer_count = 0;     // the context's last transfer_count scenarios are transfer fires
                                      // (the experiment's transfer_scenarios): flown by the main fleet
                                      // only, nearest points, balanced and hand-tuned gains kinematic,
                                      // balanced as rigid bodies (each flown field mode)
};

/// Which gains a job flies.
enum class PlanGains { kBalanced, kHandTuned };

/// What identifies one run of the plan.
struct PlanKey {
  std::size_t scenario = 0;
  int uav_count = 0;
  Dynamics dynamics = Dynamics::kKinematic;
  EnergyModel energy = EnergyModel::kIdealised;
  control::BoundaryTarget target = control::BoundaryTarget::kNearest;
  PlanGains gains = PlanGains::kBalanced;
  control::FieldMode field_mode = control::FieldMode::kPaper;
  int replicate = 0;  // launch jitter (RunOptions::replicate); 0: the unjittered launch
  bool operator==(const PlanKey&) const = default;
};

struct ReproductionPlan {
  std::vector<PlanKey> keys;  // keys[i] describes batch[i]; no key twice
  Batch batch;                // rigid-body runs first (they are the long ones)

  /// The index of the job with `key`; throws std::out_of_range if there is none.
  std::size_t Index(const PlanKey& key) const;
};

/// Every scenario of `context` but the transfer fires with the balanced gains, kinematic, both
/// fleet sizes and both boundary targets; with the hand-tuned gains, the main fleet, nearest
/// points; and, with settings.rigid_body, the balanced gains as rigid bodies on physical energy,
/// both fleets (the main fleet also with field_mode smooth when settings.smooth_rigid_body). The
/// transfer fires (settings.transfer_count) fly the main fleet's runs and the reduced fleet's
/// kinematic balanced one. Each run
/// settings.replicates (kinematic) or settings.rigid_replicates (rigid body) times, replicates
/// 0, 1, ... of the launch jitter; the field mode of the others is the scenario's.
ReproductionPlan PlanReproduction(const RunContext& context, const ReproductionOptions& settings);

/// The numbers of one run that the report's kinematic tables show: means over its replicates
/// (replicate 0 alone when there is one), and their sample standard deviations.
struct RunFigures {
  std::string failure;  // non-empty: a replicate stopped (the numbers are those of the others, or 0)
  double coverage_final = 0.0, coverage_mean = 0.0, coverage_points_final = 0.0, energy_remaining = 0.0;
  double coverage_final_sd = 0.0, coverage_mean_sd = 0.0, coverage_points_final_sd = 0.0, energy_remaining_sd = 0.0;
  double reversal = 0.0, saturation = 0.0;  // setpoint_reversal/saturation_fraction, means
  int replicates = 0;                       // completed replicates
};

/// One scenario's rigid-body flight beside its kinematic one.
struct RigidBodyRow {
  std::string failure;                    // non-empty: the rigid-body run stopped
  double wind_mps = 0.0;                  // the wind on the UAVs [m/s]
  double coverage_kinematic = 0.0, coverage_rigid = 0.0;
  double energy_kinematic = 0.0;          // RE of the kinematic run (Table I)
  double energy_rigid_idealised = 0.0;    // RE of Table I on the rigid-body path
  double energy_rigid_physical = 0.0;     // RE of the batteries
  double power_idealised_w = 0.0;         // Table I on the rigid path, per UAV, run mean [W]
  double power_kinematic_idealised_w = 0.0;  // Table I on the kinematic path [W]
  double power_physical_w = 0.0;          // the batteries, per UAV, run mean [W]
  double power_first_minute_w = 0.0;      // the batteries over the first 60 s, per UAV [W]
  double mean_speed_mps = 0.0;            // path length / (UAVs x run time)
  double tracking_error_mps = 0.0;
  int crashed = 0;                        // crashed UAVs, summed over the replicates
  // The field's chatter and what it costs (means over the replicates).
  double reversal = 0.0, saturation = 0.0;        // setpoint_reversal/saturation_fraction
  double tilt_p50_deg = 0.0, tilt_p90_deg = 0.0;  // step-end tilt percentiles [deg]
  double steady_power_w = 0.0, unsteady_power_w = 0.0;  // NaN without a steady curve [W]
  double coverage_rigid_sd = 0.0, energy_rigid_physical_sd = 0.0;  // over the replicates (0 with one)
  int replicates = 0;                     // completed replicates
};

/// One transfer fire (ReproductionOptions::transfer_count): how the gains tuned on the
/// experiment's fires fare on it, the main fleet at the nearest-point rule.
struct TransferRow {
  std::string scenario;
  bool farsite = false;             // fire.model farsite (else the paper's fire)
  bool intensity_weighted = false;  // farsite: FC weighted by fireline intensity (fire.coverage_weight)
  RunFigures balanced, hand_tuned;         // kinematic, the main fleet
  RunFigures balanced_ablation;            // kinematic, the reduced fleet (the main one's when equal)
  std::size_t boundary_points = 0;         // B at the last step: the boundary cells the fleet must cover
  double burnt_area_m2 = 0.0;              // the fire influence map's cells burnt by the end
  std::vector<RigidBodyRow> rigid;         // balanced, rigid body: the paper field, then the smooth one
                                           // when flown; empty without rigid-body runs
};

/// Means over the completed rigid-body rows of one field mode (the report's chatter lines).
struct RigidMeans {
  int runs = 0;
  double reversal = 0.0, saturation = 0.0, tilt_p50_deg = 0.0, tilt_p90_deg = 0.0;
  double power_w = 0.0, steady_power_w = 0.0, unsteady_power_w = 0.0;
  double coverage = 0.0, energy_physical = 0.0;
  int crashed = 0;  // summed
};

/// One fleet size's runs, per scenario in context order, and their means over the scenarios.
struct FleetSummary {
  int uav_count = 0;
  std::vector<RunFigures> nearest, centroid;  // balanced gains, kinematic
  std::vector<RunFigures> hand_tuned;         // main fleet only, else empty
  std::vector<RigidBodyRow> rigid;            // when flown, else empty
  std::vector<RigidBodyRow> rigid_smooth;     // the same with field_mode smooth, when flown, else empty
  double fc_nearest = 0.0, fc_centroid = 0.0;                // mean coverage_final
  double coverage_mean_nearest = 0.0, coverage_mean_centroid = 0.0;
  double re_nearest = 0.0;                                    // mean energy_remaining
  // Spreads of those means over the replicates: the sample standard deviation of the
  // per-replicate means over the scenarios (0 with one replicate).
  double fc_nearest_sd = 0.0, fc_centroid_sd = 0.0, re_nearest_sd = 0.0;
  double reversal_nearest = 0.0, saturation_nearest = 0.0;   // the kinematic field's chatter, means
  RigidMeans rigid_means, rigid_smooth_means;                 // of rigid and rigid_smooth
  double max_fc_gap = 0.0;  // largest |FC rigid body - FC kinematic| over the flown scenarios
};

/// The rigid-body paragraph's numbers: means over the main fleet's completed runs.
struct RigidBodyFindings {
  int runs = 0;  // completed rigid-body runs of the main fleet (0: no paragraph)
  double power_physical_w = 0.0, power_idealised_w = 0.0, power_kinematic_idealised_w = 0.0;
  double speed_mps = 0.0, power_first_minute_w = 0.0;
  double steady_at_speed_w = 0.0;  // steady level flight at speed_mps [W]
  std::size_t windiest = 0, calmest = 0;  // scenario indices
};

struct ReproductionSummary {
  std::vector<std::string> scenarios;  // names, context order, the transfer fires left out
  std::size_t train_count = 0;
  FleetSummary main, ablation;
  // The energy rule (the first scenario's): the cheapest step bounds RE.
  double initial_energy_j = 0.0, cheapest_step_j = 0.0, altitude_step_j = 0.0, re_bound = 0.0;
  int boundary_points = 0;  // m of the nearest-point rule
  // Rigid-body flights: the first scenario's airframe and rates, its steady-flight powers.
  bool rigid_body = false;
  bool replays = false;  // figures/replay-<scenario>-<uavs>uav.html of the main fleet were written
  int replicates = 1, rigid_replicates = 1;  // launch-jitter replicates of each run
  std::string airframe;
  double physics_hz = 0.0, power_sample_hz = 0.0;
  CalibrationSettings calibration;
  double steady_hover_w = 0.0, steady_climb_w = 0.0, steady_level_w = 0.0;
  double first_minute_s = 60.0;  // the window of power_first_minute_w [s]
  RigidBodyFindings findings;
  std::vector<TransferRow> transfer;  // the transfer fires, context order
};

/// The report's numbers from the plan's results (results[i] belongs to plan.batch[i]).
ReproductionSummary SummariseReproduction(const RunContext& context, const ReproductionOptions& settings,
                                          const ReproductionPlan& plan, const std::vector<RunResult>& results);

}  // namespace firetrack::sim
