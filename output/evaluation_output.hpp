#pragma once
// evaluation.csv (docs/design.md section 14): one row per run of an evaluation batch.

#include <filesystem>
#include <string>
#include <vector>

#include "sim/simulation.hpp"

namespace firetrack::output {

/// One row: a run's result and what the batch knew of it.
struct EvaluationRow {
  const sim::RunResult* result = nullptr;
  std::string boundary_target;  // "nearest" | "centroid": the rule the run flew
  std::string set;              // "train", "test" or empty
  std::string gains;            // the gains' label: "balanced", "hand-tuned", a file name
};

/// Writes evaluation.csv: scenario, uav_count, dynamics, energy_model, coverage_final,
/// coverage_mean, energy_remaining, collisions, crashed, then coverage_points_final,
/// min_separation_m, boundary_target, set, gains, failure, tracking_error_mps, max_tilt_deg,
/// physics_hz, airframe, energy_remaining_idealised, energy_remaining_physical, mean_power_w,
/// time_outside_aoi_s, setpoint_reversal_fraction, setpoint_saturation_fraction, tilt_p50_deg,
/// tilt_p90_deg, steady_power_w, unsteady_power_w, field_mode, replicate,
/// energy_remaining_uncrashed.
void WriteEvaluationCsv(const std::filesystem::path& path, const std::vector<EvaluationRow>& rows);

}  // namespace firetrack::output
