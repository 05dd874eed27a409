#pragma once
// The data files of one run (docs/design.md section 14): trajectory.csv here, metrics.json in
// output/metrics_json.hpp. Its
// figures are plot/run_figures.hpp's, its replay page replay/replay.hpp's; simulate's whole
// set is workflow/simulation_files.hpp's.

#include <filesystem>

#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::output {

/// Writes trajectory.csv of a recorded run (one row per UAV per step; the columns of
/// docs/outputs.md) atomically; `dt_s` is the high-level step, which gives t_s.
void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s);

}  // namespace firetrack::output
