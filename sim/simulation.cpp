#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/potential_field.hpp"
#include "core/error.hpp"
#include "energy/idealised_energy.hpp"
#include "sim/association.hpp"
#include "sim/deployment.hpp"
#include "sim/physical_energy.hpp"

namespace firetrack::sim {

std::vector<core::UavState> DeployFleet(const Scenario& scenario) {
  const FleetParams& f = scenario.fleet;
  const core::Vec2 centre = f.launch_at_ignition ? scenario.fire.ignition_center_m : f.launch_center_m;
  std::vector<core::UavState> uavs(f.uav_count);
  const std::vector<core::Vec2> xy = HexagonalPacking(f.uav_count, f.start_altitude_m, centre);
  for (int i = 0; i < f.uav_count; ++i) {
    // A packing larger than the AOI is pulled inside it (documented in docs/model.md).
    const double x = std::clamp(xy[i].x(), 0.0, scenario.aoi.size_x_m);
    const double y = std::clamp(xy[i].y(), 0.0, scenario.aoi.size_y_m);
    uavs[i].p_WB = core::Vec3(x, y, f.start_altitude_m);
    uavs[i].energy_j = scenario.energy.initial_energy_j;
  }
  return uavs;
}

RunResult RunSimulation(const Scenario& scenario, const core::Gains& gains,
                        const fire::FireHistory& history, dynamics::FleetModel& fleet,
                        const RunOptions& options, PhysicalEnergy* physical) {
  if (history.steps() < scenario.steps) {
    throw std::invalid_argument("RunSimulation: fire history has " + std::to_string(history.steps()) +
                                " steps, scenario needs " + std::to_string(scenario.steps));
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const control::PotentialField field(scenario.control, gains);
  const int n = scenario.fleet.uav_count;
  const double dt = scenario.dt_s;

  if (physical != nullptr && physical->uav_count() != n) {
    throw std::invalid_argument("RunSimulation: physical energy for " + std::to_string(physical->uav_count()) +
                                " UAVs, scenario has " + std::to_string(n));
  }
  RunResult result;
  std::vector<core::UavState> uavs = DeployFleet(scenario);
  std::vector<UavSummary> per_uav(n);
  // The paper's rule, always kept for the flown path; under physical energy the battery pays.
  const double ideal_initial_j = scenario.energy.initial_energy_j;
  std::vector<double> ideal_j(n, ideal_initial_j);
  std::vector<double> power_sum_w(n, 0.0);
  for (int i = 0; i < n; ++i) {
    if (physical != nullptr) uavs[i].energy_j = physical->initial_energy_j();
    per_uav[i].energy_initial_j = uavs[i].energy_j;
  }
  FleetEnergySeries& series = result.fleet_energy;
  for (std::vector<double>* v : {&series.energy_j, &series.energy_idealised_j, &series.power_w, &series.power_idealised_w}) {
    v->reserve(scenario.steps);
  }
  if (options.record_tracks) {
    result.tracks.resize(n);
    for (int i = 0; i < n; ++i) result.tracks[i].push_back(uavs[i].p_WB.head<2>());
  }
  if (options.record_trajectory) result.trajectory.reserve(static_cast<std::size_t>(scenario.steps) * n);

  fleet.Launch(uavs);
  Association association;
  std::vector<core::Vec3> v_sp(n), p_before(n), neighbour_p;
  std::vector<double> neighbour_nI;
  double coverage_sum = 0.0;
  double tracking_sum = 0.0;
  long tracking_samples = 0;
  double min_sep2 = std::numeric_limits<double>::infinity();
  CoverageSample last;

  for (int k = 0; k < scenario.steps; ++k) {
    // 1-3: the fire's B(k) (precomputed), association and neighbours.
    const core::BoundaryView b = history.Boundary(k);
    association.Compute(b, uavs, scenario.control);
    // 4: potential fields -> velocity setpoints.
    for (int i = 0; i < n; ++i) {
      p_before[i] = uavs[i].p_WB;
      if (uavs[i].crashed || b.empty()) {
        v_sp[i].setZero();  // no fire yet: hold position
        continue;
      }
      neighbour_p.clear();
      neighbour_nI.clear();
      for (int j : association.neighbours(i)) {
        neighbour_p.push_back(uavs[j].p_WB);
        neighbour_nI.push_back(association.covered_intensity(j));
      }
      control::PotentialFieldInput in;
      in.p_WB = uavs[i].p_WB;
      in.neighbour_p_WB = neighbour_p;
      in.neighbour_nI = neighbour_nI;
      in.targets = association.targets(i);
      in.target_weight = association.target_weight();
      const core::Vec3 f = field.Resultant(in);
      if (!f.allFinite()) {
        throw core::RunError("step " + std::to_string(k) + ", UAV " + std::to_string(i) +
                             ": the potential field is not finite (gains too extreme for this state)");
      }
      v_sp[i] = field.Setpoint(f, uavs[i].p_WB, scenario.aoi, dt);
    }
    // 5: MoveAll.
    fleet.Advance(v_sp, dt, uavs);
    // 6: energy and coverage of B(k); crashes the dynamics reported, and tracking.
    double fleet_energy = 0.0, fleet_ideal = 0.0, fleet_power = 0.0, fleet_power_ideal = 0.0;
    // The batteries pay for the physics steps flown, a crash within the step included.
    const std::vector<energy::BatteryStepResult>* battery_steps =
        physical != nullptr ? &physical->FinishStep(dt) : nullptr;
    for (int i = 0; i < n; ++i) {
      core::UavState& u = uavs[i];
      UavSummary& s = per_uav[i];
      double power_w = 0.0;
      if (!s.crashed) {
        const core::Vec3 dp = u.p_WB - p_before[i];
        s.distance_m += dp.norm();
        const bool crashed_in_flight = u.crashed;  // by the dynamics, during this step
        double ideal_step_j = 0.0;
        if (!crashed_in_flight) {
          const double e = (u.v_WB - v_sp[i]).norm();
          s.tracking_error_mps += e;
          tracking_sum += e;
          ++tracking_samples;
          ++s.live_steps;
          ideal_step_j = energy::StepEnergy_j(scenario.energy, dp);
        }
        ideal_j[i] = std::max(0.0, ideal_j[i] - ideal_step_j);
        fleet_power_ideal += ideal_step_j / dt;
        bool empty = false;
        if (physical != nullptr) {
          u.energy_j = physical->stored_energy_j(i);
          power_w = physical->step_power_w(i);
          empty = (*battery_steps)[i].became_empty;
        } else {
          u.energy_j = ideal_j[i];
          power_w = ideal_step_j / dt;
          empty = !crashed_in_flight && ideal_j[i] <= 0.0;
        }
        power_sum_w[i] += power_w;
        if (empty && !u.crashed) {
          // Out of energy: it lands below where it is and takes no further part.
          u.crashed = true;
          u.crash_cause = core::CrashCause::kEnergy;
          u.p_WB.z() = 0.0;
          u.v_WB.setZero();
        }
        if (u.crashed) {
          s.crashed = true;
          s.crashed_step = k;
          s.crash_cause = u.crash_cause;
        }
      }
      fleet_energy += u.energy_j;
      fleet_ideal += ideal_j[i];
      fleet_power += power_w;
      if (options.record_trajectory) {
        const double soc = physical != nullptr ? physical->soc(i)
                           : ideal_initial_j > 0.0 ? ideal_j[i] / ideal_initial_j
                                                   : 0.0;
        const double voltage_v =
            physical != nullptr ? physical->terminal_voltage_v(i) : std::numeric_limits<double>::quiet_NaN();
        result.trajectory.push_back({k, i, u.p_WB, u.v_WB, v_sp[i], u.energy_j, power_w, soc, voltage_v});
      }
    }
    series.energy_j.push_back(fleet_energy);
    series.energy_idealised_j.push_back(fleet_ideal);
    series.power_w.push_back(fleet_power);
    series.power_idealised_w.push_back(fleet_power_ideal);
    last = MeasureCoverage(b, uavs);
    coverage_sum += last.weighted();
    // Contacts (as the fleet model detects them) and separation between live UAVs.
    result.metrics.collisions += static_cast<int>(fleet.new_contacts().size());
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (uavs[i].crashed || uavs[j].crashed) continue;
        min_sep2 = std::min(min_sep2, (uavs[i].p_WB - uavs[j].p_WB).squaredNorm());
      }
    }
    if (options.record_tracks) {
      for (int i = 0; i < n; ++i) result.tracks[i].push_back(uavs[i].p_WB.head<2>());
    }
    if (options.progress) options.progress(k + 1);
  }

  RunMetrics& m = result.metrics;
  m.scenario = scenario.name;
  m.uav_count = n;
  m.steps = scenario.steps;
  m.dt_s = dt;
  m.dynamics = fleet.name();
  m.energy_model = physical != nullptr ? "physical" : "idealised";
  m.coverage_final = last.weighted();
  m.coverage_points_final = last.points();
  m.coverage_mean = coverage_sum / scenario.steps;
  double remaining = 0.0, initial = 0.0, ideal_remaining = 0.0, power_sum = 0.0;
  long power_samples = 0;
  for (int i = 0; i < n; ++i) {
    ideal_remaining += ideal_j[i];
    const int paid_steps = per_uav[i].crashed ? per_uav[i].crashed_step + 1 : scenario.steps;
    per_uav[i].mean_power_w = paid_steps > 0 ? power_sum_w[i] / paid_steps : 0.0;
    power_sum += power_sum_w[i];
    power_samples += paid_steps;
    if (physical != nullptr) {
      per_uav[i].soc_final = physical->soc(i);
      per_uav[i].battery_losses_j = physical->losses_j(i);
    }
    per_uav[i].energy_remaining_j = uavs[i].energy_j;
    per_uav[i].final_state = uavs[i];
    per_uav[i].max_tilt_rad = uavs[i].max_tilt_rad;
    if (per_uav[i].live_steps > 0) per_uav[i].tracking_error_mps /= per_uav[i].live_steps;
    m.max_tilt_rad = std::max(m.max_tilt_rad, uavs[i].max_tilt_rad);
    remaining += uavs[i].energy_j;
    initial += per_uav[i].energy_initial_j;
    m.crashed += per_uav[i].crashed ? 1 : 0;
    m.distance_flown_m += per_uav[i].distance_m;
  }
  m.tracking_error_mps = tracking_samples > 0 ? tracking_sum / tracking_samples : 0.0;
  m.energy_remaining = initial > 0.0 ? remaining / initial : 0.0;
  m.energy_remaining_idealised = ideal_initial_j > 0.0 && n > 0 ? ideal_remaining / (ideal_initial_j * n) : 0.0;
  m.energy_remaining_physical =
      physical != nullptr ? m.energy_remaining : std::numeric_limits<double>::quiet_NaN();
  m.mean_power_w = power_samples > 0 ? power_sum / static_cast<double>(power_samples) : 0.0;
  m.min_separation_m = std::sqrt(min_sep2);  // infinite with fewer than two live UAVs
  m.per_uav = std::move(per_uav);
  result.final_states = std::move(uavs);
  m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace firetrack::sim
