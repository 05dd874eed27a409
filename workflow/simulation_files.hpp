#pragma once
// The files `firetrack simulate` writes (docs/design.md section 14): metrics.json, trajectory.csv,
// final.png and final.svg, the tracking and energy figures, and replay.html (section 18).

#include <filesystem>

#include "core/gains.hpp"
#include "fire/fire_history.hpp"
#include "output/metrics_json.hpp"
#include "output/simulation_output.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::workflow {

/// Whether and how `simulate` writes replay.html (docs/design.md section 18, replay/replay.hpp).
struct ReplayPage {
  bool write = true;  // --no-replay: false
  int stride = 0;     // boundary points every `stride` steps; 0: the size rule's
};

/// Writes metrics.json, trajectory.csv (when recorded), final.png and final.svg into `dir`
/// (which must exist), each atomically; rigid-body runs with a trajectory also get
/// tracking.png and tracking.svg, runs under physical energy energy.png and energy.svg, and
/// runs with a trajectory replay.html unless `replay` says not to.
void WriteSimulationOutputs(const std::filesystem::path& dir, const sim::Scenario& scenario,
                            const core::Gains& gains, const fire::FireHistory& history,
                            const sim::RunResult& result, const output::RunProvenance& provenance,
                            const ReplayPage& replay = {});

}  // namespace firetrack::workflow
