#pragma once
// The figures of one run (docs/design.md section 14): the paper's Fig. 2 map (final.png), the
// rigid-body tracking figure and the energy figure, as PNG and SVG, written atomically.

#include <filesystem>

#include "fire/fire_history.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::plot {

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

}  // namespace firetrack::plot
