#pragma once
// A sensitivity study as `firetrack sensitivity` runs it (docs/design.md section 17): the design
// from the sampler (sensitivity/), the base point read into a sim::StudyEvaluator (or the
// Ishigami function), the threaded executor, the checkpointed session, the estimators, and
// the files written into the output directory.

#include <cstddef>
#include <filesystem>
#include <string>

#include "config/study_config.hpp"
#include "workflow/progress.hpp"

namespace firetrack::workflow {

struct StudySummary {
  std::size_t rows = 0;          // points of the design
  std::size_t rows_resumed = 0;  // of them, read back from the checkpoint
  std::size_t runs = 0;          // jobs run by this invocation
  double wall_s = 0.0;           // this invocation's runs
  bool wrote_files = true;       // false: a finished study resumed, every file left as it was
};

/// Runs (or with `resume` continues) `study` on `threads` threads into `out`: every sample
/// is checked against the scenarios and airframes before any run (core::InputError naming
/// the study file), `out` is checked writable, the checkpoint (with `resume`) read and
/// checked first. Progress lines start with `label` and go to `say`. Each artifact is written atomically,
/// then the done marker (workflow/evolution.hpp). Resuming a finished study (every point in
/// the checkpoint, its files and done marker there) writes nothing: every file stays
/// byte-identical.
StudySummary RunStudy(const config::StudyConfig& study, unsigned threads, bool resume, const std::filesystem::path& out,
                      const std::string& label, const ProgressSink& say);

}  // namespace firetrack::workflow
