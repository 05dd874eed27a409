#pragma once
// The data files of one run (docs/design.md section 14): metrics.json and trajectory.csv. Its
// figures are plot/run_figures.hpp's, its replay page replay/replay.hpp's; simulate's whole
// set is workflow/simulation_files.hpp's.

#include <filesystem>
#include <string>

#include "core/gains.hpp"
#include "fire/fire_history.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::output {

/// Provenance written beside the metrics.
struct RunProvenance {
  std::string gains_file;       // as given on the command line
  double fire_history_s = 0.0;  // wall time spent building the fire history [s]
};

/// metrics.json text: the docs/design.md section 14 keys, per-UAV summaries and the gains used.
std::string MetricsJson(const sim::RunMetrics& m, const core::Gains& gains,
                        const RunProvenance& provenance);

/// Writes trajectory.csv of a recorded run (one row per UAV per step; the columns of
/// docs/outputs.md) atomically; `dt_s` is the high-level step, which gives t_s.
void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s);

}  // namespace firetrack::output
