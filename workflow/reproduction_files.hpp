#pragma once
// The per-run figures and replay pages `firetrack reproduce` writes beside report.md.

#include <filesystem>
#include <vector>

#include "sim/batch.hpp"
#include "sim/reproduction.hpp"

namespace firetrack::workflow {

/// Renders into `dir` (which must exist) the map (and replay page) of every completed kinematic run of the
/// balanced gains at the nearest-point rule (STEM.png/.svg, FigureStem) and the energy figure
/// of every completed rigid-body run of the main fleet (energy-STEM.png/.svg).
void RenderReproductionFigures(const std::filesystem::path& dir, const sim::RunContext& context,
                               const sim::ReproductionOptions& settings, const sim::ReproductionPlan& plan,
                               const std::vector<sim::RunResult>& results);

}  // namespace firetrack::workflow
