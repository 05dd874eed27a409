#pragma once
// The files `firetrack evolve` writes (docs/design.md section 14): generations.csv, front.csv,
// population.csv, balanced.yaml (output/evolution_output.hpp) and front.png/.svg.

#include <filesystem>

#include "config/experiment_config.hpp"
#include "optimizer/evolution_session.hpp"

namespace firetrack::workflow {

/// Writes generations.csv, front.csv, population.csv, balanced.yaml and front.png/.svg of
/// `session` into `dir` (which must exist), each atomically.
void WriteEvolutionOutputs(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                           const config::ExperimentConfig& experiment);

}  // namespace firetrack::workflow
