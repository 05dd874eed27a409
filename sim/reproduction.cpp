#include "sim/reproduction.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "energy/rotor_power.hpp"
#include "fire/farsite_params.hpp"
#include "sim/flight_model.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::sim {

namespace {

using control::BoundaryTarget;

constexpr double kFirstMinuteS = 60.0;  // the launch climb and first spread of the fleet [s]

using control::FieldMode;

PlanKey Key(std::size_t scenario, int uavs, BoundaryTarget target, PlanGains gains = PlanGains::kBalanced,
            Dynamics dynamics = Dynamics::kKinematic, EnergyModel energy = EnergyModel::kIdealised,
            FieldMode field_mode = FieldMode::kPaper, int replicate = 0) {
  return {scenario, uavs, dynamics, energy, target, gains, field_mode, replicate};
}

PlanKey RigidKey(std::size_t scenario, int uavs, FieldMode field_mode, int replicate) {
  return Key(scenario, uavs, BoundaryTarget::kNearest, PlanGains::kBalanced, Dynamics::kRigidBody,
             EnergyModel::kPhysical, field_mode, replicate);
}

// Sample standard deviation of `v` (0 for fewer than two values).
double SampleSd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// Adds the job of `key` unless the plan has it already (a reduced fleet equal to the main one).
void Add(ReproductionPlan& plan, const PlanKey& key, const ReproductionOptions& s) {
  if (std::find(plan.keys.begin(), plan.keys.end(), key) != plan.keys.end()) return;
  Job job;
  job.scenario = key.scenario;
  job.gains = key.gains == PlanGains::kBalanced ? s.balanced : s.hand_tuned;
  job.overrides = {{"scenario.fleet.uav_count", static_cast<double>(key.uav_count)},
                   {"scenario.control.boundary_target",
                    ScenarioChoiceIndex("control.boundary_target",
                                        key.target == BoundaryTarget::kCentroid ? "centroid" : "nearest")}};
  if (key.field_mode == FieldMode::kSmooth) {
    job.overrides.push_back({"scenario.control.field_mode", ScenarioChoiceIndex("control.field_mode", "smooth")});
  }
  job.dynamics = key.dynamics;
  job.energy = key.energy;
  job.replicate = key.replicate;
  const bool rigid = key.dynamics == Dynamics::kRigidBody;
  if (rigid) job.airframe = s.airframes.at(key.scenario);
  // The figures need the tracks of the kinematic nearest-point runs (and the main fleet's
  // trajectories, for the replays) and the energy series of the rigid-body ones; the other
  // runs give only their metrics.
  const bool figure = !rigid && key.target == BoundaryTarget::kNearest && key.gains == PlanGains::kBalanced &&
                      key.replicate == 0;
  // The main fleet's rigid-body runs (either field mode) record theirs too: the comparison
  // pages set them beside the kinematic run.
  const bool compared = rigid && key.target == BoundaryTarget::kNearest && key.gains == PlanGains::kBalanced &&
                        key.replicate == 0;
  job.record = {.trajectory = (figure || compared) && s.replays && key.uav_count == s.uav_count,
                .tracks = figure,
                .summary_only = !figure && !rigid};
  plan.keys.push_back(key);
  plan.batch.push_back(job);
}

// The figures of the replicates of `key` (key.replicate is ignored): means and spreads over
// the completed ones.
RunFigures Figures(const ReproductionPlan& plan, const std::vector<RunResult>& results, PlanKey key, int replicates) {
  RunFigures f;
  std::vector<double> fc, fc_mean, points, re, reversal, saturation;
  for (int r = 0; r < replicates; ++r) {
    key.replicate = r;
    const RunResult& run = results[plan.Index(key)];
    if (!run.failure.empty()) {
      if (f.failure.empty()) f.failure = run.failure;
      continue;
    }
    const RunMetrics& m = run.metrics;
    fc.push_back(m.coverage_final);
    fc_mean.push_back(m.coverage_mean);
    points.push_back(m.coverage_points_final);
    re.push_back(m.energy_remaining);
    reversal.push_back(m.setpoint_reversal_fraction);
    saturation.push_back(m.setpoint_saturation_fraction);
  }
  f.coverage_final = Mean(fc), f.coverage_final_sd = SampleSd(fc);
  f.coverage_mean = Mean(fc_mean), f.coverage_mean_sd = SampleSd(fc_mean);
  f.coverage_points_final = Mean(points), f.coverage_points_final_sd = SampleSd(points);
  f.energy_remaining = Mean(re), f.energy_remaining_sd = SampleSd(re);
  f.reversal = Mean(reversal), f.saturation = Mean(saturation);
  f.replicates = static_cast<int>(fc.size());
  return f;
}

// Mean of the first `window` values of `v` divided by `per` (0 if empty).
double HeadMean(const std::vector<double>& v, std::size_t window, double per) {
  const std::size_t n = std::min(window, v.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += v[k];
  return n > 0 && per > 0.0 ? sum / static_cast<double>(n) / per : 0.0;
}

RigidBodyRow RigidRow(const Scenario& s, const RunResult& rigid, const RunFigures& kinematic, double e0) {
  const RunMetrics& m = rigid.metrics;
  const double run_s = m.steps * m.dt_s;
  RigidBodyRow r;
  r.failure = rigid.failure;
  r.wind_mps = WindOnUavs_W(s).norm();
  r.coverage_kinematic = kinematic.coverage_final;
  r.coverage_rigid = m.coverage_final;
  r.energy_kinematic = kinematic.energy_remaining;
  r.energy_rigid_idealised = m.energy_remaining_idealised;
  r.energy_rigid_physical = m.energy_remaining_physical;
  r.mean_speed_mps = m.uav_count > 0 ? m.distance_flown_m / (m.uav_count * run_s) : 0.0;
  r.power_physical_w = m.mean_power_w;
  r.power_idealised_w = (1.0 - m.energy_remaining_idealised) * e0 / run_s;
  r.power_kinematic_idealised_w = (1.0 - kinematic.energy_remaining) * e0 / run_s;
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(kFirstMinuteS / m.dt_s)));
  r.power_first_minute_w = HeadMean(rigid.fleet_energy.power_w, window, m.uav_count);
  r.tracking_error_mps = m.tracking_error_mps;
  r.crashed = m.crashed;
  r.reversal = m.setpoint_reversal_fraction;
  r.saturation = m.setpoint_saturation_fraction;
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  r.tilt_p50_deg = m.tilt_p50_rad * kDegPerRad;
  r.tilt_p90_deg = m.tilt_p90_rad * kDegPerRad;
  r.steady_power_w = m.steady_power_w;
  r.unsteady_power_w = m.unsteady_power_w;
  r.replicates = rigid.failure.empty() ? 1 : 0;
  return r;
}

// The rigid-body row of the replicates of `key`: the completed ones' means (crashes summed),
// the spreads of FC and physical RE; the first failure if every replicate failed.
RigidBodyRow RigidRows(const Scenario& s, const ReproductionPlan& plan, const std::vector<RunResult>& results,
                       PlanKey key, int replicates, const RunFigures& kinematic, double e0) {
  std::vector<RigidBodyRow> rows;
  for (int r = 0; r < replicates; ++r) {
    key.replicate = r;
    RigidBodyRow row = RigidRow(s, results[plan.Index(key)], kinematic, e0);
    if (row.failure.empty()) rows.push_back(row);
  }
  if (rows.empty()) {
    key.replicate = 0;
    return RigidRow(s, results[plan.Index(key)], kinematic, e0);  // every replicate failed: the first's failure
  }
  if (rows.size() == 1) return rows.front();
  RigidBodyRow mean = rows.front();
  std::vector<double> fc, re;
  for (double RigidBodyRow::*field :
       {&RigidBodyRow::coverage_rigid, &RigidBodyRow::energy_rigid_idealised, &RigidBodyRow::energy_rigid_physical,
        &RigidBodyRow::power_idealised_w, &RigidBodyRow::power_physical_w, &RigidBodyRow::power_first_minute_w,
        &RigidBodyRow::mean_speed_mps, &RigidBodyRow::tracking_error_mps, &RigidBodyRow::reversal,
        &RigidBodyRow::saturation, &RigidBodyRow::tilt_p50_deg, &RigidBodyRow::tilt_p90_deg,
        &RigidBodyRow::steady_power_w, &RigidBodyRow::unsteady_power_w}) {
    std::vector<double> v;
    for (const RigidBodyRow& row : rows) v.push_back(row.*field);
    mean.*field = Mean(v);
    if (field == &RigidBodyRow::coverage_rigid) mean.coverage_rigid_sd = SampleSd(v);
    if (field == &RigidBodyRow::energy_rigid_physical) mean.energy_rigid_physical_sd = SampleSd(v);
  }
  mean.crashed = 0;
  for (const RigidBodyRow& row : rows) mean.crashed += row.crashed;
  mean.replicates = static_cast<int>(rows.size());
  return mean;
}

double MeanOf(const std::vector<RunFigures>& rows, double RunFigures::*field) {
  double sum = 0.0;
  for (const RunFigures& r : rows) sum += r.*field;
  return rows.empty() ? 0.0 : sum / static_cast<double>(rows.size());
}

RigidMeans MeansOf(const std::vector<RigidBodyRow>& rows) {
  RigidMeans m;
  for (const RigidBodyRow& r : rows) {
    if (!r.failure.empty()) continue;
    ++m.runs;
    m.reversal += r.reversal, m.saturation += r.saturation;
    m.tilt_p50_deg += r.tilt_p50_deg, m.tilt_p90_deg += r.tilt_p90_deg;
    m.power_w += r.power_physical_w, m.steady_power_w += r.steady_power_w, m.unsteady_power_w += r.unsteady_power_w;
    m.coverage += r.coverage_rigid, m.energy_physical += r.energy_rigid_physical;
    m.crashed += r.crashed;
  }
  if (m.runs == 0) return m;
  const double k = m.runs;
  for (double* v : {&m.reversal, &m.saturation, &m.tilt_p50_deg, &m.tilt_p90_deg, &m.power_w, &m.steady_power_w,
                    &m.unsteady_power_w, &m.coverage, &m.energy_physical}) {
    *v /= k;
  }
  return m;
}

// The scenarios of `context` before the transfer fires.
std::size_t ExperimentCount(const RunContext& context, const ReproductionOptions& s) {
  if (s.transfer_count >= context.scenario_count()) {
    throw std::invalid_argument("PlanReproduction: " + std::to_string(s.transfer_count) + " transfer fires of " +
                                std::to_string(context.scenario_count()) + " scenarios leave no training scenario");
  }
  return context.scenario_count() - s.transfer_count;
}

// Per replicate, the mean over the first `scenarios` scenarios of `field` of the replicate's
// runs of `key` (completed runs only), then the sample standard deviation of those means.
double SpreadOfMeans(std::size_t scenarios, const ReproductionPlan& plan, const std::vector<RunResult>& results,
                     PlanKey key, int replicates, double RunMetrics::*field) {
  std::vector<double> means;
  for (int r = 0; r < replicates; ++r) {
    key.replicate = r;
    std::vector<double> v;
    for (std::size_t i = 0; i < scenarios; ++i) {
      key.scenario = i;
      const RunResult& run = results[plan.Index(key)];
      if (run.failure.empty()) v.push_back(run.metrics.*field);
    }
    means.push_back(Mean(v));
  }
  return SampleSd(means);
}

FleetSummary SummariseFleet(const RunContext& context, const ReproductionOptions& s, const ReproductionPlan& plan,
                            const std::vector<RunResult>& results, int uavs, bool main) {
  FleetSummary f;
  f.uav_count = uavs;
  const double e0 = context.scenario(0).energy.initial_energy_j;
  const int reps = s.replicates;
  const std::size_t n = ExperimentCount(context, s);
  for (std::size_t i = 0; i < n; ++i) {
    f.nearest.push_back(Figures(plan, results, Key(i, uavs, BoundaryTarget::kNearest), reps));
    f.centroid.push_back(Figures(plan, results, Key(i, uavs, BoundaryTarget::kCentroid), reps));
    if (main) {
      f.hand_tuned.push_back(
          Figures(plan, results, Key(i, uavs, BoundaryTarget::kNearest, PlanGains::kHandTuned), reps));
    }
    if (!s.rigid_body) continue;
    f.rigid.push_back(RigidRows(context.scenario(i), plan, results, RigidKey(i, uavs, FieldMode::kPaper, 0),
                                s.rigid_replicates, f.nearest.back(), e0));
    if (f.rigid.back().failure.empty()) {
      f.max_fc_gap = std::max(f.max_fc_gap, std::abs(f.rigid.back().coverage_rigid - f.rigid.back().coverage_kinematic));
    }
    if (main && s.smooth_rigid_body) {
      f.rigid_smooth.push_back(RigidRows(context.scenario(i), plan, results, RigidKey(i, uavs, FieldMode::kSmooth, 0),
                                         s.rigid_replicates, f.nearest.back(), e0));
    }
  }
  f.fc_nearest = MeanOf(f.nearest, &RunFigures::coverage_final);
  f.fc_centroid = MeanOf(f.centroid, &RunFigures::coverage_final);
  f.coverage_mean_nearest = MeanOf(f.nearest, &RunFigures::coverage_mean);
  f.coverage_mean_centroid = MeanOf(f.centroid, &RunFigures::coverage_mean);
  f.re_nearest = MeanOf(f.nearest, &RunFigures::energy_remaining);
  f.reversal_nearest = MeanOf(f.nearest, &RunFigures::reversal);
  f.saturation_nearest = MeanOf(f.nearest, &RunFigures::saturation);
  f.fc_nearest_sd = SpreadOfMeans(n, plan, results, Key(0, uavs, BoundaryTarget::kNearest), reps,
                                  &RunMetrics::coverage_final);
  f.fc_centroid_sd = SpreadOfMeans(n, plan, results, Key(0, uavs, BoundaryTarget::kCentroid), reps,
                                   &RunMetrics::coverage_final);
  f.rigid_means = MeansOf(f.rigid);
  f.rigid_smooth_means = MeansOf(f.rigid_smooth);
  f.re_nearest_sd = SpreadOfMeans(n, plan, results, Key(0, uavs, BoundaryTarget::kNearest), reps,
                                  &RunMetrics::energy_remaining);
  return f;
}

std::vector<TransferRow> TransferRows(const RunContext& context, const ReproductionOptions& s,
                                     const ReproductionPlan& plan, const std::vector<RunResult>& results,
                                     std::size_t first) {
  std::vector<TransferRow> rows;
  const double e0 = context.scenario(0).energy.initial_energy_j;
  for (std::size_t i = first; i < context.scenario_count(); ++i) {
    TransferRow t;
    const Scenario& scenario = context.scenario(i);
    t.scenario = scenario.name;
    t.farsite = scenario.fire.model == fire::FireModel::kFarsite;
    t.intensity_weighted = t.farsite && scenario.fire.farsite.coverage_weight == fire::CoverageWeight::kIntensity;
    t.balanced = Figures(plan, results, Key(i, s.uav_count, BoundaryTarget::kNearest), s.replicates);
    t.balanced_ablation = Figures(plan, results, Key(i, s.ablation_uav_count, BoundaryTarget::kNearest), s.replicates);
    const fire::FireHistory& history = context.history(i);
    t.boundary_points = history.Boundary(scenario.steps - 1).size();
    const double cell_m = history.final_map().cell_m();
    for (const std::int32_t k : history.first_burn_step()) {
      if (k != fire::FireHistory::kNeverBurnt && k < scenario.steps) t.burnt_area_m2 += cell_m * cell_m;
    }
    t.hand_tuned = Figures(plan, results, Key(i, s.uav_count, BoundaryTarget::kNearest, PlanGains::kHandTuned),
                           s.replicates);
    if (s.rigid_body) {
      for (FieldMode mode : {FieldMode::kPaper, FieldMode::kSmooth}) {
        if (mode == FieldMode::kSmooth && !s.smooth_rigid_body) continue;
        t.rigid.push_back(RigidRows(context.scenario(i), plan, results, RigidKey(i, s.uav_count, mode, 0),
                                    s.rigid_replicates, t.balanced, e0));
      }
    }
    rows.push_back(std::move(t));
  }
  return rows;
}

RigidBodyFindings Findings(const std::vector<RigidBodyRow>& rows, const Airframe& airframe) {
  RigidBodyFindings f;
  bool first = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RigidBodyRow& r = rows[i];
    if (!r.failure.empty()) continue;
    ++f.runs;
    f.power_physical_w += r.power_physical_w;
    f.power_idealised_w += r.power_idealised_w;
    f.power_kinematic_idealised_w += r.power_kinematic_idealised_w;
    f.speed_mps += r.mean_speed_mps;
    f.power_first_minute_w += r.power_first_minute_w;
    if (first || r.wind_mps > rows[f.windiest].wind_mps) f.windiest = i;
    if (first || r.wind_mps < rows[f.calmest].wind_mps) f.calmest = i;
    first = false;
  }
  if (f.runs == 0) return f;
  const double k = f.runs;
  f.power_physical_w /= k, f.power_idealised_w /= k, f.power_kinematic_idealised_w /= k;
  f.speed_mps /= k, f.power_first_minute_w /= k;
  f.steady_at_speed_w = energy::SteadyPower_w(airframe.power, airframe.physics, 0.0, f.speed_mps);
  return f;
}

}  // namespace

std::size_t ReproductionPlan::Index(const PlanKey& key) const {
  const auto it = std::find(keys.begin(), keys.end(), key);
  if (it == keys.end()) throw std::out_of_range("ReproductionPlan: no such run");
  return static_cast<std::size_t>(it - keys.begin());
}

ReproductionPlan PlanReproduction(const RunContext& context, const ReproductionOptions& s) {
  ReproductionPlan plan;
  const std::size_t n = ExperimentCount(context, s);
  const std::size_t all = context.scenario_count();
  if (s.replicates < 1 || s.rigid_replicates < 1) {
    throw std::invalid_argument("PlanReproduction: replicates must be at least 1, got " +
                                std::to_string(s.replicates) + " and " + std::to_string(s.rigid_replicates));
  }
  if (s.rigid_body) {
    for (int r = 0; r < s.rigid_replicates; ++r) {
      for (std::size_t i = 0; i < n; ++i) {
        for (int uavs : {s.uav_count, s.ablation_uav_count}) Add(plan, RigidKey(i, uavs, FieldMode::kPaper, r), s);
        if (s.smooth_rigid_body) Add(plan, RigidKey(i, s.uav_count, FieldMode::kSmooth, r), s);
      }
      for (std::size_t i = n; i < all; ++i) {
        Add(plan, RigidKey(i, s.uav_count, FieldMode::kPaper, r), s);
        if (s.smooth_rigid_body) Add(plan, RigidKey(i, s.uav_count, FieldMode::kSmooth, r), s);
      }
    }
  }
  for (int r = 0; r < s.replicates; ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      for (BoundaryTarget target : {BoundaryTarget::kNearest, BoundaryTarget::kCentroid}) {
        for (int uavs : {s.uav_count, s.ablation_uav_count}) {
          Add(plan, Key(i, uavs, target, PlanGains::kBalanced, Dynamics::kKinematic, EnergyModel::kIdealised,
                        FieldMode::kPaper, r), s);
        }
      }
      Add(plan, Key(i, s.uav_count, BoundaryTarget::kNearest, PlanGains::kHandTuned, Dynamics::kKinematic,
                    EnergyModel::kIdealised, FieldMode::kPaper, r), s);
    }
    for (std::size_t i = n; i < all; ++i) {
      for (int uavs : {s.uav_count, s.ablation_uav_count}) {
        Add(plan, Key(i, uavs, BoundaryTarget::kNearest, PlanGains::kBalanced, Dynamics::kKinematic,
                      EnergyModel::kIdealised, FieldMode::kPaper, r), s);
      }
      Add(plan, Key(i, s.uav_count, BoundaryTarget::kNearest, PlanGains::kHandTuned, Dynamics::kKinematic,
                    EnergyModel::kIdealised, FieldMode::kPaper, r), s);
    }
  }
  return plan;
}

ReproductionSummary SummariseReproduction(const RunContext& context, const ReproductionOptions& settings,
                                          const ReproductionPlan& plan, const std::vector<RunResult>& results) {
  ReproductionSummary r;
  const std::size_t n = ExperimentCount(context, settings);
  for (std::size_t i = 0; i < n; ++i) r.scenarios.push_back(context.scenario(i).name);
  r.transfer = TransferRows(context, settings, plan, results, n);
  r.train_count = settings.train_count;
  r.main = SummariseFleet(context, settings, plan, results, settings.uav_count, true);
  r.ablation = SummariseFleet(context, settings, plan, results, settings.ablation_uav_count, false);
  const Scenario& first = context.scenario(0);
  r.initial_energy_j = first.energy.initial_energy_j;
  r.cheapest_step_j = std::min({first.energy.linear_energy_j, first.energy.hover_energy_j, first.energy.altitude_energy_j});
  r.altitude_step_j = first.energy.altitude_energy_j;
  r.re_bound = 1.0 - first.steps * r.cheapest_step_j / r.initial_energy_j;
  r.boundary_points = first.control.boundary_points;
  r.rigid_body = settings.rigid_body;
  r.replays = settings.replays;
  r.replicates = settings.replicates;
  r.rigid_replicates = settings.rigid_replicates;
  if (!settings.rigid_body) return r;
  const Airframe& a = context.airframe(static_cast<std::size_t>(settings.airframes.at(0)));
  r.airframe = a.name;
  r.physics_hz = first.rigid_body.physics_hz;
  r.power_sample_hz = std::min(first.rigid_body.power_sample_hz, first.rigid_body.physics_hz);
  r.calibration = a.calibration;
  r.steady_hover_w = energy::SteadyPower_w(a.power, a.physics, 0.0, 0.0);
  r.steady_climb_w = energy::SteadyPower_w(a.power, a.physics, a.calibration.climb_rate_mps, 0.0);
  r.steady_level_w = energy::SteadyPower_w(a.power, a.physics, 0.0, a.calibration.level_speed_mps);
  r.first_minute_s = kFirstMinuteS;
  r.findings = Findings(r.main.rigid, a);
  return r;
}

}  // namespace firetrack::sim
