#pragma once
// NSGA-II on an experiment's training scenarios, as evolve and reproduce run it: the
// training fires, the threaded executor, the fitness batch, the checkpoint file and the
// session, wired together; the outputs written into the output directory.

#include <filesystem>
#include <string>
#include <vector>

#include "config/experiment_config.hpp"
#include "optimizer/evolution_session.hpp"
#include "workflow/progress.hpp"

namespace firetrack::workflow {

/// Written into `out` last, when every artifact is complete; removed when a run (or a
/// resume) starts. A resumable command's outputs are a complete set only beside it.
inline constexpr const char* kDoneMarker = "done";

struct EvolutionSummary {
  std::vector<optimizer::Individual> front;  // the last generation's non-dominated members, ascending FC
  int balanced = -1;                         // index into front
  unsigned long long evaluations = 0;
  double fire_history_s = 0.0;               // building the training fires
  double evolution_s = 0.0;                  // this invocation's evaluations and bookkeeping
};

/// Runs (or with `resume` continues) NSGA-II on `experiment`, `threads` evaluation threads,
/// into `out` (created if missing, and checked writable before any work; with `resume` the
/// checkpoint must be there, and is read and checked first). Progress lines
/// start with `label` and go to `say`. Each artifact is written atomically, then kDoneMarker.
EvolutionSummary EvolveExperiment(const config::ExperimentConfig& experiment, unsigned threads, bool resume,
                                  const std::filesystem::path& out, const std::string& label,
                                  const ProgressSink& say);

}  // namespace firetrack::workflow
