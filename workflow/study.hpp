#pragma once
// A sensitivity study as `firetrack sensitivity` runs it (docs/design.md section 17): the design
// from the sampler (sensitivity/), the base point read into a sim::StudyEvaluator (or the
// Ishigami function), the threaded executor, the checkpointed session, the estimators, and
// the files written into the output directory.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/study_config.hpp"
#include "output/study_output.hpp"
#include "sim/study.hpp"
#include "workflow/requests.hpp"
#include "workflow/study_design.hpp"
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
/// byte-identical. A raised `stop` ends the study before its next block with
/// sim::BatchStopped, its checkpoint holding every block done (`resume` continues it).
StudySummary RunStudy(const config::StudyConfig& study, unsigned threads, bool resume, const std::filesystem::path& out,
                      const std::string& label, const ProgressSink& say, const std::atomic<bool>* stop = nullptr);

/// The study `sensitivity` would run for `request` (its --trajectories, --base-samples,
/// --points, --steps and --replicates applied and checked); its out, threads and resume are
/// not used. Throws core::InputError naming the file, line and key.
config::StudyConfig ReadStudyRequest(const SensitivityRequest& request);

/// A study opened for a library caller (Python's firetrack.Study, docs/python.md): its design
/// and base point as RunStudy builds them, the outputs of any rows on demand (a SALib or pymoo
/// sample of the user's own), and firetrack's analysis of outputs the caller has.
class OpenStudy {
 public:
  /// Builds the base (its fire histories) and the design; core::InputError like RunStudy.
  explicit OpenStudy(config::StudyConfig study);
  ~OpenStudy();

  const config::StudyConfig& config() const { return config_; }
  const Design& design() const { return design_; }
  const std::vector<std::string>& outputs() const { return outputs_; }
  /// problem.json's text (output::ProblemJson): SALib's problem dictionary and call recipe.
  std::string ProblemJson() const;

  /// The outputs of `rows` (physical values in the parameters' order; integer parameters are
  /// rounded as the design's are; NaN keeps the base point's value), on `threads` threads (0:
  /// one per core), in blocks between which a raised `stop` ends the call with
  /// sim::BatchStopped. A value outside its parameter's bounds, or a row the scenarios cannot
  /// fly, throws core::InputError naming the row and the parameter before any run.
  /// `progress` gets (rows done, rows).
  std::vector<sim::PointOutputs> Evaluate(std::vector<std::vector<double>> rows, unsigned threads,
                                          const std::function<void(std::size_t, std::size_t)>& progress = {},
                                          const std::atomic<bool>* stop = nullptr) const;

  /// firetrack's indices (Morris, Sobol or OAT, with their noise floors) of every output from
  /// the design's rows' means and replicate standard deviations ([row][output]; std may be
  /// empty: no noise floor), as the study's report computes them.
  std::vector<output::StudyOutputIndices> Analyze(const std::vector<std::vector<double>>& mean,
                                                  const std::vector<std::vector<double>>& std) const;

 private:
  output::StudyOutcome OutcomeOf() const;  // the design's part of an outcome, no outputs yet
  void CheckRows(std::vector<std::vector<double>>& rows) const;  // Evaluate's checks; NaN -> base, rounding

  config::StudyConfig config_;
  std::optional<sim::StudyBase> base_;
  Design design_;
  std::vector<std::string> outputs_;
  std::unique_ptr<sim::StudyEvaluator> evaluator_;
};

}  // namespace firetrack::workflow
