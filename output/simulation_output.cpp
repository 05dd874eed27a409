#include "output/simulation_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <nlohmann/json.hpp>

#include "core/text.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"

namespace firetrack::output {

namespace {

// JSON has no infinity or NaN: write them as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

std::string MetricsJson(const sim::RunMetrics& m, const core::Gains& gains,
                        const RunProvenance& provenance) {
  nlohmann::ordered_json j;
  j["scenario"] = core::EscapeInvalidUtf8(m.scenario);
  j["uav_count"] = m.uav_count;
  j["steps"] = m.steps;
  j["dt_s"] = m.dt_s;
  j["dynamics"] = sim::DynamicsName(m.dynamics);
  j["energy_model"] = sim::EnergyModelName(m.energy_model);
  j["coverage_final"] = m.coverage_final;
  j["coverage_mean"] = m.coverage_mean;
  j["coverage_points_final"] = m.coverage_points_final;
  j["energy_remaining"] = m.energy_remaining;
  j["energy_remaining_idealised"] = m.energy_remaining_idealised;
  j["energy_remaining_physical"] = Number(m.energy_remaining_physical);
  j["energy_remaining_uncrashed"] = m.energy_remaining_uncrashed;
  j["field_mode"] = sim::FieldModeName(m.field_mode);
  j["replicate"] = m.replicate;
  j["mean_power_w"] = m.mean_power_w;
  j["collisions"] = m.collisions;
  j["crashed"] = m.crashed;
  j["min_separation_m"] = Number(m.min_separation_m);
  j["distance_flown_m"] = m.distance_flown_m;
  j["tracking_error_mps"] = m.tracking_error_mps;
  j["max_tilt_deg"] = m.max_tilt_rad * kDegPerRad;
  j["time_outside_aoi_s"] = m.time_outside_aoi_s;
  j["setpoint_reversal_fraction"] = m.setpoint_reversal_fraction;
  j["setpoint_saturation_fraction"] = m.setpoint_saturation_fraction;
  j["tilt_p50_deg"] = m.tilt_p50_rad * kDegPerRad;
  j["tilt_p90_deg"] = m.tilt_p90_rad * kDegPerRad;
  j["steady_power_w"] = Number(m.steady_power_w);
  j["unsteady_power_w"] = Number(m.unsteady_power_w);
  if (m.dynamics == sim::Dynamics::kRigidBody) {
    j["physics_hz"] = m.physics_hz;
    j["airframe"] = core::EscapeInvalidUtf8(m.airframe);
  }
  j["wall_time_s"] = m.wall_time_s;
  j["fire_history_s"] = provenance.fire_history_s;
  j["gains_file"] = core::EscapeInvalidUtf8(provenance.gains_file);  // a file name need not be UTF-8
  j["gains"] = {{"c", gains.c}, {"e", gains.e}};
  nlohmann::ordered_json per_uav = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.per_uav.size(); ++i) {
    const sim::UavSummary& u = m.per_uav[i];
    const core::Vec3& p = u.final_state.p_WB;
    per_uav.push_back({{"uav", i},
                       {"energy_initial_j", u.energy_initial_j},
                       {"energy_remaining_j", u.energy_remaining_j},
                       {"distance_m", u.distance_m},
                       {"time_outside_aoi_s", u.time_outside_aoi_s},
                       {"crashed", u.crashed},
                       {"crashed_step", u.crashed_step},
                       {"crash_cause", core::CrashCauseName(u.crash_cause)},
                       {"tracking_error_mps", u.tracking_error_mps},
                       {"max_tilt_deg", u.max_tilt_rad * kDegPerRad},
                       {"mean_power_w", u.mean_power_w},
                       {"steady_power_w", Number(u.steady_power_w)},
                       {"unsteady_power_w", Number(u.unsteady_power_w)},
                       {"setpoint_reversal_fraction", u.setpoint_reversal_fraction},
                       {"setpoint_saturation_fraction", u.setpoint_saturation_fraction},
                       {"soc_final", Number(u.soc_final)},
                       {"battery_losses_j", u.battery_losses_j},
                       {"battery_empty_cause", energy::BatteryEmptyCauseName(u.battery_empty_cause)},
                       {"final_position_m", {p.x(), p.y(), p.z()}}});
  }
  j["per_uav"] = std::move(per_uav);
  return j.dump(2) + "\n";
}

void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s) {
  CsvWriter csv({"step", "t_s", "uav", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "energy_j",
                 "vx_sp_mps", "vy_sp_mps", "vz_sp_mps", "power_w", "soc", "voltage_v", "tilt_deg",
                 "energy_idealised_j"});
  csv.Reserve(result.trajectory.size());
  for (const sim::TrajectorySample& t : result.trajectory) {
    csv.Add(t.step).Add((t.step + 1) * dt_s).Add(t.uav);
    csv.Add(t.p_WB.x()).Add(t.p_WB.y()).Add(t.p_WB.z());
    csv.Add(t.v_WB.x()).Add(t.v_WB.y()).Add(t.v_WB.z()).Add(t.energy_j);
    csv.Add(t.v_sp_W.x()).Add(t.v_sp_W.y()).Add(t.v_sp_W.z());
    csv.Add(t.power_w).Add(t.soc).Add(t.voltage_v).Add(t.tilt_rad * kDegPerRad).Add(t.energy_idealised_j).EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::output
