#pragma once
// The files `firetrack simulate` writes (DESIGN section 14): metrics.json, trajectory.csv,
// final.png and final.svg, the tracking and energy figures, and replay.html (section 18).

#include <filesystem>
#include <string>

#include "core/gains.hpp"
#include "fire/fire_history.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::io {

/// Provenance written beside the metrics.
struct RunProvenance {
  std::string gains_file;       // as given on the command line
  double fire_history_s = 0.0;  // wall time spent building the fire history [s]
};

/// metrics.json text: the DESIGN section 14 keys, per-UAV summaries and the gains used.
std::string MetricsJson(const sim::RunMetrics& m, const core::Gains& gains,
                        const RunProvenance& provenance);

/// Renders the paper's Fig. 2 view of a finished run (tracks when recorded) to PNG and SVG.
void RenderRunFigure(const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                     const sim::Scenario& scenario, const fire::FireHistory& history,
                     const sim::RunResult& result);

/// Renders tracking.png/.svg from a recorded trajectory: horizontal speed, vertical speed
/// (setpoint dashed, flown solid) and altitude of the first, middle and last UAV over the
/// run's first 120 s.
void RenderTrackingFigure(const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                          const sim::RunResult& result);

/// Renders energy.png/.svg: the fleet's energy left over time as the paper's per-step rule
/// counts it and as the batteries do, for the same flight, and the fleet's power under
/// both (a 60 s moving mean). For a run under idealised energy only the first is drawn.
void RenderEnergyFigure(const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                        const sim::RunMetrics& m, const sim::FleetEnergySeries& fleet);

/// Whether and how `simulate` writes replay.html (DESIGN section 18, io/replay.hpp).
struct ReplayOptions {
  bool write = true;  // --no-replay: false
  int stride = 0;     // boundary points every `stride` steps; 0: the size rule's
};

/// Writes metrics.json, trajectory.csv (when recorded), final.png and final.svg into `dir`
/// (which must exist), each atomically; rigid-body runs with a trajectory also get
/// tracking.png and tracking.svg, runs under physical energy energy.png and energy.svg, and
/// runs with a trajectory replay.html unless `replay` says not to.
void WriteSimulationOutputs(const std::filesystem::path& dir, const sim::Scenario& scenario,
                            const core::Gains& gains, const fire::FireHistory& history,
                            const sim::RunResult& result, const RunProvenance& provenance,
                            const ReplayOptions& replay = {});

}  // namespace firetrack::io
