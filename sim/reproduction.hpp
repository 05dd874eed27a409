#pragma once
// The runs of `firetrack reproduce` after the evolution (paper section V, DESIGN section 14)
// as a plan, one batch and a summary: a job table keyed by (scenario, fleet size, dynamics,
// energy model, boundary target, gains), run as one batch through the batch seam, and the
// numbers the report shows, computed from the results. io::ReproductionMarkdown only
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

struct ReproductionSettings {
  int uav_count = 15;                 // the experiment's fleet
  int ablation_uav_count = 8;         // the reduced fleet (may equal uav_count)
  std::size_t train_count = 3;        // the context's first train_count scenarios are the training set
  core::Gains balanced;               // the evolved gains
  core::Gains hand_tuned;             // the reference gains
  bool rigid_body = true;             // also fly the balanced gains as rigid bodies on batteries
  std::vector<int> airframes;         // rigid body: per scenario, its airframe's index in the context
  bool replays = true;                // record the trajectories of the kinematic figure runs of the
                                      // main fleet, for their replay.html (DESIGN section 18)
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
  bool operator==(const PlanKey&) const = default;
};

struct ReproductionPlan {
  std::vector<PlanKey> keys;  // keys[i] describes batch[i]; no key twice
  Batch batch;                // rigid-body runs first (they are the long ones)

  /// The index of the job with `key`; throws std::out_of_range if there is none.
  std::size_t Index(const PlanKey& key) const;
};

/// Every scenario of `context` with the balanced gains, kinematic, both fleet sizes and both
/// boundary targets; with the hand-tuned gains, the main fleet, nearest points; and, with
/// settings.rigid_body, the balanced gains as rigid bodies on physical energy, both fleets.
ReproductionPlan PlanReproduction(const RunContext& context, const ReproductionSettings& settings);

/// The numbers of one run that the report's kinematic tables show.
struct RunFigures {
  std::string failure;  // non-empty: the run stopped (its numbers are 0)
  double coverage_final = 0.0, coverage_mean = 0.0, coverage_points_final = 0.0, energy_remaining = 0.0;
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
  int crashed = 0;
};

/// One fleet size's runs, per scenario in context order, and their means over the scenarios.
struct FleetSummary {
  int uav_count = 0;
  std::vector<RunFigures> nearest, centroid;  // balanced gains, kinematic
  std::vector<RunFigures> hand_tuned;         // main fleet only, else empty
  std::vector<RigidBodyRow> rigid;            // when flown, else empty
  double fc_nearest = 0.0, fc_centroid = 0.0;                // mean coverage_final
  double coverage_mean_nearest = 0.0, coverage_mean_centroid = 0.0;
  double re_nearest = 0.0;                                    // mean energy_remaining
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
  std::vector<std::string> scenarios;  // names, context order
  std::size_t train_count = 0;
  FleetSummary main, ablation;
  // The energy rule (the first scenario's): the cheapest step bounds RE.
  double initial_energy_j = 0.0, cheapest_step_j = 0.0, altitude_step_j = 0.0, re_bound = 0.0;
  int boundary_points = 0;  // m of the nearest-point rule
  // Rigid-body flights: the first scenario's airframe and rates, its steady-flight powers.
  bool rigid_body = false;
  bool replays = false;  // figures/replay-<scenario>-<uavs>uav.html of the main fleet were written
  std::string airframe;
  double physics_hz = 0.0, power_sample_hz = 0.0;
  CalibrationSettings calibration;
  double steady_hover_w = 0.0, steady_climb_w = 0.0, steady_level_w = 0.0;
  double first_minute_s = 60.0;  // the window of power_first_minute_w [s]
  RigidBodyFindings findings;
};

/// The report's numbers from the plan's results (results[i] belongs to plan.batch[i]).
ReproductionSummary SummariseReproduction(const RunContext& context, const ReproductionSettings& settings,
                                          const ReproductionPlan& plan, const std::vector<RunResult>& results);

}  // namespace firetrack::sim
