#pragma once
// report.md of `firetrack reproduce`: formats what sim::SummariseReproduction computed, the
// evolution's outcome and the paper's numbers (report/paper_results.hpp) side by side. It only
// formats: every number comes from its arguments.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "config/experiment_config.hpp"
#include "sim/reproduction.hpp"

namespace firetrack::report {

/// What the evolution gave.
struct EvolutionFacts {
  std::size_t front_size = 0;
  double balanced_coverage = 0.0, balanced_energy = 0.0;
  double front_energy_span = 0.0;  // RE of the front's first member minus its last's
  unsigned long long evaluations = 0;
};

/// Wall times of the parts of the run [s], and how many runs the batch held.
struct ReproductionTimes {
  double training_fires_s = 0.0, evolution_s = 0.0, all_fires_s = 0.0, runs_s = 0.0, figures_s = 0.0, total_s = 0.0;
  std::size_t runs = 0, rigid_body_runs = 0;
};

/// The whole report.md.
std::string ReproductionMarkdown(const config::ExperimentConfig& experiment, const EvolutionFacts& evolution,
                                 const sim::ReproductionSummary& summary, const ReproductionTimes& times);

/// The stem of a run's figure files: "train-1-15uav".
std::string FigureStem(const std::string& scenario, int uav_count);


}  // namespace firetrack::report
