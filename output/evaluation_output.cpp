#include "output/evaluation_output.hpp"

#include <numbers>

#include "core/text.hpp"
#include "output/csv_writer.hpp"

namespace firetrack::output {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

void WriteEvaluationCsv(const std::filesystem::path& path, const std::vector<EvaluationRow>& rows) {
  CsvWriter csv({"scenario", "uav_count", "dynamics", "energy_model", "coverage_final", "coverage_mean",
                 "energy_remaining", "collisions", "crashed", "coverage_points_final", "min_separation_m",
                 "boundary_target", "set", "gains", "failure", "tracking_error_mps", "max_tilt_deg", "physics_hz",
                 "airframe", "energy_remaining_idealised", "energy_remaining_physical", "mean_power_w",
                 "time_outside_aoi_s", "setpoint_reversal_fraction", "setpoint_saturation_fraction",
                 "tilt_p50_deg", "tilt_p90_deg", "steady_power_w", "unsteady_power_w", "field_mode", "replicate",
                 "energy_remaining_uncrashed"});
  for (const EvaluationRow& row : rows) {
    const sim::RunMetrics& m = row.result->metrics;
    csv.Add(m.scenario).Add(m.uav_count).Add(sim::DynamicsName(m.dynamics)).Add(sim::EnergyModelName(m.energy_model));
    csv.Add(m.coverage_final).Add(m.coverage_mean).Add(m.energy_remaining).Add(m.collisions).Add(m.crashed);
    csv.Add(m.coverage_points_final).Add(m.min_separation_m);
    csv.Add(row.boundary_target).Add(row.set).Add(core::EscapeInvalidUtf8(row.gains)).Add(row.result->failure);
    csv.Add(m.tracking_error_mps).Add(m.max_tilt_rad * kDegPerRad).Add(m.physics_hz).Add(m.airframe);
    csv.Add(m.energy_remaining_idealised).Add(m.energy_remaining_physical).Add(m.mean_power_w);
    csv.Add(m.time_outside_aoi_s).Add(m.setpoint_reversal_fraction).Add(m.setpoint_saturation_fraction);
    csv.Add(m.tilt_p50_rad * kDegPerRad).Add(m.tilt_p90_rad * kDegPerRad).Add(m.steady_power_w).Add(m.unsteady_power_w);
    csv.Add(sim::FieldModeName(m.field_mode)).Add(m.replicate);
    csv.Add(m.energy_remaining_uncrashed);
    csv.EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::output
