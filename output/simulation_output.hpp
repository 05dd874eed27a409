#pragma once
// The data files of one run (docs/design.md section 14): trajectory.csv here, metrics.json in
// output/metrics_json.hpp. Its
// figures are plot/run_figures.hpp's, its replay page replay/replay.hpp's; simulate's whole
// set is workflow/simulation_files.hpp's.

#include <array>
#include <filesystem>
#include <string_view>

#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::output {

/// trajectory.csv's columns (docs/outputs.md), and one sample's row in them: step and uav as
/// whole numbers, t_s = (step + 1) x dt_s, tilt in degrees, the rest as the sample holds it.
inline constexpr std::size_t kTrajectoryColumns = 24;
const std::array<std::string_view, kTrajectoryColumns>& TrajectoryColumnNames();
std::array<double, kTrajectoryColumns> TrajectoryRow(const sim::TrajectorySample& sample, double dt_s);

/// Writes trajectory.csv of a recorded run (one row per UAV per step; the columns of
/// docs/outputs.md) atomically; `dt_s` is the high-level step, which gives t_s.
void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s);

}  // namespace firetrack::output
