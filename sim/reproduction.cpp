#include "sim/reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "energy/rotor_power.hpp"
#include "sim/flight_model.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::sim {

namespace {

using control::BoundaryTarget;

constexpr double kFirstMinuteS = 60.0;  // the launch climb and first spread of the fleet [s]

PlanKey Key(std::size_t scenario, int uavs, BoundaryTarget target, PlanGains gains = PlanGains::kBalanced,
            Dynamics dynamics = Dynamics::kKinematic, EnergyModel energy = EnergyModel::kIdealised) {
  return {scenario, uavs, dynamics, energy, target, gains};
}

// Adds the job of `key` unless the plan has it already (a reduced fleet equal to the main one).
void Add(ReproductionPlan& plan, const PlanKey& key, const ReproductionSettings& s) {
  if (std::find(plan.keys.begin(), plan.keys.end(), key) != plan.keys.end()) return;
  Job job;
  job.scenario = key.scenario;
  job.gains = key.gains == PlanGains::kBalanced ? s.balanced : s.hand_tuned;
  job.overrides = {{"scenario.fleet.uav_count", static_cast<double>(key.uav_count)},
                   {"scenario.control.boundary_target",
                    ScenarioChoiceIndex("control.boundary_target",
                                        key.target == BoundaryTarget::kCentroid ? "centroid" : "nearest")}};
  job.dynamics = key.dynamics;
  job.energy = key.energy;
  const bool rigid = key.dynamics == Dynamics::kRigidBody;
  if (rigid) job.airframe = s.airframes.at(key.scenario);
  // The figures need the tracks of the kinematic nearest-point runs (and the main fleet's
  // trajectories, for the replays) and the energy series of the rigid-body ones; the other
  // runs give only their metrics.
  const bool figure = !rigid && key.target == BoundaryTarget::kNearest && key.gains == PlanGains::kBalanced;
  job.record = {.trajectory = figure && s.replays && key.uav_count == s.uav_count,
                .tracks = figure,
                .summary_only = !figure && !rigid};
  plan.keys.push_back(key);
  plan.batch.push_back(job);
}

RunFigures Figures(const RunResult& r) {
  const RunMetrics& m = r.metrics;
  return {r.failure, m.coverage_final, m.coverage_mean, m.coverage_points_final, m.energy_remaining};
}

// Mean of the first `window` values of `v` divided by `per` (0 if empty).
double HeadMean(const std::vector<double>& v, std::size_t window, double per) {
  const std::size_t n = std::min(window, v.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += v[k];
  return n > 0 && per > 0.0 ? sum / static_cast<double>(n) / per : 0.0;
}

RigidBodyRow RigidRow(const Scenario& s, const RunResult& rigid, const RunResult& kinematic, double e0) {
  const RunMetrics& m = rigid.metrics;
  const double run_s = m.steps * m.dt_s;
  RigidBodyRow r;
  r.failure = rigid.failure;
  r.wind_mps = WindOnUavs_W(s).norm();
  r.coverage_kinematic = kinematic.metrics.coverage_final;
  r.coverage_rigid = m.coverage_final;
  r.energy_kinematic = kinematic.metrics.energy_remaining;
  r.energy_rigid_idealised = m.energy_remaining_idealised;
  r.energy_rigid_physical = m.energy_remaining_physical;
  r.mean_speed_mps = m.uav_count > 0 ? m.distance_flown_m / (m.uav_count * run_s) : 0.0;
  r.power_physical_w = m.mean_power_w;
  r.power_idealised_w = (1.0 - m.energy_remaining_idealised) * e0 / run_s;
  r.power_kinematic_idealised_w = (1.0 - kinematic.metrics.energy_remaining) * e0 / run_s;
  const auto window = static_cast<std::size_t>(std::max(1.0, std::round(kFirstMinuteS / m.dt_s)));
  r.power_first_minute_w = HeadMean(rigid.fleet_energy.power_w, window, m.uav_count);
  r.tracking_error_mps = m.tracking_error_mps;
  r.crashed = m.crashed;
  return r;
}

double MeanOf(const std::vector<RunFigures>& rows, double RunFigures::*field) {
  double sum = 0.0;
  for (const RunFigures& r : rows) sum += r.*field;
  return rows.empty() ? 0.0 : sum / static_cast<double>(rows.size());
}

FleetSummary SummariseFleet(const RunContext& context, const ReproductionSettings& s, const ReproductionPlan& plan,
                            const std::vector<RunResult>& results, int uavs, bool main) {
  FleetSummary f;
  f.uav_count = uavs;
  const double e0 = context.scenario(0).energy.initial_energy_j;
  for (std::size_t i = 0; i < context.scenario_count(); ++i) {
    const RunResult& nearest = results[plan.Index(Key(i, uavs, BoundaryTarget::kNearest))];
    f.nearest.push_back(Figures(nearest));
    f.centroid.push_back(Figures(results[plan.Index(Key(i, uavs, BoundaryTarget::kCentroid))]));
    if (main) {
      f.hand_tuned.push_back(
          Figures(results[plan.Index(Key(i, uavs, BoundaryTarget::kNearest, PlanGains::kHandTuned))]));
    }
    if (!s.rigid_body) continue;
    const PlanKey rigid = Key(i, uavs, BoundaryTarget::kNearest, PlanGains::kBalanced, Dynamics::kRigidBody,
                              EnergyModel::kPhysical);
    f.rigid.push_back(RigidRow(context.scenario(i), results[plan.Index(rigid)], nearest, e0));
    if (f.rigid.back().failure.empty()) {
      f.max_fc_gap = std::max(f.max_fc_gap, std::abs(f.rigid.back().coverage_rigid - f.rigid.back().coverage_kinematic));
    }
  }
  f.fc_nearest = MeanOf(f.nearest, &RunFigures::coverage_final);
  f.fc_centroid = MeanOf(f.centroid, &RunFigures::coverage_final);
  f.coverage_mean_nearest = MeanOf(f.nearest, &RunFigures::coverage_mean);
  f.coverage_mean_centroid = MeanOf(f.centroid, &RunFigures::coverage_mean);
  f.re_nearest = MeanOf(f.nearest, &RunFigures::energy_remaining);
  return f;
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

ReproductionPlan PlanReproduction(const RunContext& context, const ReproductionSettings& s) {
  ReproductionPlan plan;
  const std::size_t n = context.scenario_count();
  if (s.rigid_body) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int uavs : {s.uav_count, s.ablation_uav_count}) {
        Add(plan, Key(i, uavs, BoundaryTarget::kNearest, PlanGains::kBalanced, Dynamics::kRigidBody,
                      EnergyModel::kPhysical), s);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (BoundaryTarget target : {BoundaryTarget::kNearest, BoundaryTarget::kCentroid}) {
      for (int uavs : {s.uav_count, s.ablation_uav_count}) Add(plan, Key(i, uavs, target), s);
    }
    Add(plan, Key(i, s.uav_count, BoundaryTarget::kNearest, PlanGains::kHandTuned), s);
  }
  return plan;
}

ReproductionSummary SummariseReproduction(const RunContext& context, const ReproductionSettings& settings,
                                          const ReproductionPlan& plan, const std::vector<RunResult>& results) {
  ReproductionSummary r;
  for (std::size_t i = 0; i < context.scenario_count(); ++i) r.scenarios.push_back(context.scenario(i).name);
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
