#include "workflow/study.hpp"

#include "sim/batch.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "core/error.hpp"
#include "output/atomic_file.hpp"
#include "config/config_reader.hpp"
#include "output/evolution_output.hpp"
#include "output/signal_cleanup.hpp"
#include "output/staged_output.hpp"
#include "output/study_output.hpp"
#include "sensitivity/ishigami.hpp"
#include "sensitivity/noise_floor.hpp"
#include "sensitivity/study_session.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/study.hpp"
#include "workflow/evolution.hpp"
#include "workflow/parallel.hpp"
#include "workflow/progress.hpp"
#include "workflow/study_design.hpp"
#include "workflow/study_files.hpp"

namespace firetrack::workflow {

namespace {

namespace fs = std::filesystem;
using config::StudyConfig;
using config::StudyMethod;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kCheckpointName = "checkpoint.txt";
constexpr double kProgressEvery_s = 2.0;           // progress lines at most this often

/// "LABEL: point P/N, run R/M, E s elapsed, ETA S s": the first run, then at most one line
/// every kProgressEvery_s, and the last run (not every block's end: a fast study has hundreds
/// of blocks in a second).
class StudyProgress {
 public:
  StudyProgress(const ProgressSink& say, std::string label, std::size_t rows, std::size_t jobs_per_point)
      : say_(say), label_(std::move(label)), rows_(rows), jobs_per_point_(jobs_per_point) {}
  void StartBlock(std::size_t rows_done) { rows_done_ = rows_done; }
  void Run(std::size_t done_in_block, std::size_t block_total) {
    ++runs_;
    const double elapsed = SecondsSince(start_);
    const std::size_t total = rows_ * jobs_per_point_, done = rows_done_ * jobs_per_point_ + done_in_block;
    const bool last_run = done_in_block == block_total && done >= total;
    if (elapsed - last_ < kProgressEvery_s && !last_run) return;
    last_ = elapsed;
    const double eta = elapsed / static_cast<double>(runs_) * static_cast<double>(total - std::min(total, done));
    Line(say_) << label_ << ": point " << std::min(rows_, rows_done_ + done_in_block / jobs_per_point_) << "/" << rows_
              << ", run " << done << "/" << total << ", " << static_cast<int>(elapsed) << " s elapsed, ETA "
              << static_cast<int>(eta) << " s";
  }
  std::size_t runs() const { return runs_; }
  double elapsed_s() const { return SecondsSince(start_); }

 private:
  const ProgressSink& say_;
  std::string label_;
  std::size_t rows_, jobs_per_point_, rows_done_ = 0, runs_ = 0;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

/// The rows of one block through the batch seam: a sim::StudyEvaluator or the Ishigami function
/// (whose NaN entries, an OAT row's factors at the base point, take `base_values`).
sensitivity::RowsFunction MakeRowsFunction(const sim::StudyEvaluator* evaluator, exec::Executor& executor,
                                           StudyProgress& progress, const std::vector<double>& base_values) {
  if (evaluator != nullptr) {
    return [evaluator, &executor, &progress](const std::vector<std::vector<double>>& rows) {
      const std::vector<sim::PointOutputs> points = evaluator->EvaluateRows(
          rows, executor, [&progress](std::size_t done, std::size_t total, std::size_t) { progress.Run(done, total); });
      std::vector<sensitivity::RowOutputs> out;
      for (const sim::PointOutputs& p : points) out.push_back({p.mean, p.std, p.failed_runs});
      return out;
    };
  }
  return [&executor, &progress, base_values](const std::vector<std::vector<double>>& rows) {
    const exec::JobFunction ishigami = [base_values](std::span<const double> x) {
      const auto at = [&](std::size_t i) { return std::isnan(x[i]) && i < base_values.size() ? base_values[i] : x[i]; };
      return std::vector<double>{sensitivity::Ishigami(at(0), at(1), at(2))};
    };
    const std::vector<exec::JobResult> done = executor.Map(
        std::vector<exec::Payload>(rows.begin(), rows.end()), ishigami,
        [&progress](std::size_t d, std::size_t total, std::size_t) { progress.Run(d, total); });
    exec::ThrowOnError(done, true);
    std::vector<sensitivity::RowOutputs> out;
    for (const exec::JobResult& r : done) out.push_back({r.values, {kNaN}, 0});
    return out;
  };
}

// Whether `out` holds a finished study's files: its done marker (written last) and the data
// and report it follows.
bool StudyFilesComplete(const fs::path& out) {
  for (const char* name : {kDoneMarker, "problem.json", "samples.csv", "results.csv", "indices.csv", "report.md"}) {
    if (!fs::is_regular_file(out / name)) return false;
  }
  return true;
}

// The study's fingerprints under its outputs' former names (sim::RenamedStudyOutputs), each with
// the reason a checkpoint of it is refused: its values are in the former unit.
void AddFormerFingerprints(sensitivity::StudySession& session, const StudyConfig& c, const Design& design,
                           const std::vector<std::string>& outputs) {
  for (const sim::RenamedStudyOutput& r : sim::RenamedStudyOutputs()) {
    std::vector<std::string> former = outputs;
    bool renamed = false;
    for (std::string& name : former) {
      // The output itself, or one of its per-model names (max_tilt_deg_rigid_body).
      if (name != r.now && !name.starts_with(std::string(r.now) + "_")) continue;
      name.replace(0, std::string_view(r.now).size(), r.former);
      renamed = true;
    }
    if (!renamed) continue;
    session.add_former_fingerprint(Fingerprint(c, design, former),
                                   std::string("the checkpoint was written when the output '") + r.now + "' was '" +
                                       r.former + "'; it is now " + r.why +
                                       ", so the points done cannot be resumed: start again without --resume");
  }
}

}  // namespace

// Resumed points flown again to check the checkpoint against its run (first, middle, last).
constexpr std::size_t kVerifiedRows = 3;

StudySummary RunStudy(const StudyConfig& c, unsigned threads, bool resume, const fs::path& out, const std::string& label,
                      const ProgressSink& say, const std::atomic<bool>* stop) {
  const bool simulation = c.model == config::StudyModel::kSimulation;
  std::optional<sim::StudyBase> base;
  if (simulation) base = MakeBase(c);
  const Design design = MakeDesign(c, BaseValues(c, base ? &*base : nullptr));
  if (base) CheckDesign(c, *base, design);  // every sample, before any work
  const std::vector<std::string> outputs = base ? sim::StudyOutputNames(*base) : c.outputs;
  const std::size_t jobs_per_point = base ? sim::StudyJobsPerPoint(*base) : 1;
  output::FileCheckpoint store(out / kCheckpointName);
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(threads, say);
  exec::Executor& executor = *executor_owner;
  sensitivity::StudySession session(Fingerprint(c, design, outputs), design.run_rows, outputs.size(),
                                    BlockRows(design, jobs_per_point, executor.concurrency()));
  session.set_max_failed_runs(static_cast<int>(jobs_per_point));
  AddFormerFingerprints(session, c, design, outputs);
  if (base) session.set_output_domains(sim::StudyOutputDomains(*base));
  if (resume) session.Resume(store);  // read and checked before anything is built or written
  output::CheckWritableDirectory(out.string());
  // The fires, built once and shared by every run on every thread.
  std::unique_ptr<sim::StudyEvaluator> evaluator;
  if (base) evaluator = std::make_unique<sim::StudyEvaluator>(*base);
  if (resume && session.rows_done() > 0) {  // the checkpoint against its run, before anything is written
    StudyProgress check(say, label + " (checking the checkpoint)", kVerifiedRows, jobs_per_point);
    session.VerifyResumed(MakeRowsFunction(evaluator.get(), executor, check, design.oat_base), store.label(), kVerifiedRows);
  }
  // A finished study resumed: nothing to run, so nothing is written (a new report.md would
  // only change its wall time and thread count to this invocation's).
  if (resume && session.rows_done() == design.run_rows.size() && StudyFilesComplete(out)) {
    Line(say) << label << ": complete, " << design.run_rows.size() << " points; nothing to resume, every file left as it was";
    return StudySummary{design.run_rows.size(), session.rows_done(), 0, 0.0, false};
  }
  output::EnsureDirectory(out);
  output::RemoveLeftovers(out);  // temporaries of a run killed before it could clean up
  output::RemoveFile(out / kDoneMarker);
  StudySummary summary{design.run_rows.size(), session.rows_done(), 0, 0.0};
  if (resume) Line(say) << label << ": resuming after point " << session.rows_done() << "/" << summary.rows;
  StudyProgress progress(say, label, design.run_rows.size(), jobs_per_point);
  progress.StartBlock(session.rows_done());
  sensitivity::RowsFunction rows = MakeRowsFunction(evaluator.get(), executor, progress, design.oat_base);
  if (stop != nullptr) {
    // A raised flag ends the study before its next block: the checkpoint holds every block done.
    rows = [stop, inner = std::move(rows)](const std::vector<std::vector<double>>& block) {
      if (stop->load()) throw sim::BatchStopped();
      return inner(block);
    };
  }
  session.Run(rows, store,
              [&progress](const sensitivity::StudySession& s) { progress.StartBlock(s.rows_done()); });
  summary.runs = progress.runs();
  summary.wall_s = progress.elapsed_s();
  output::StudyOutcome o;
  o.config = &c;
  o.factors = Factors(c);
  o.samples = design.physical;
  o.outputs = outputs;
  for (const sensitivity::RowOutputs& r : session.outputs()) {
    o.mean.push_back(r.mean);
    o.std.push_back(r.std);
    o.failed_runs.push_back(r.failed_runs);
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) o.indices.push_back(Analyze(c, design, o, i));
  o.oat_base = design.oat_base;
  o.base_description = BaseDescription(c, base ? &*base : nullptr);
  o.jobs_per_point = static_cast<int>(jobs_per_point);
  o.wall_s = summary.wall_s;
  o.threads = static_cast<unsigned>(executor.concurrency());
  WriteStudyOutputs(out, o);
  output::WriteFileAtomic(out / kDoneMarker, "firetrack sensitivity: complete, " + std::to_string(summary.rows) + " points\n");
  return summary;
}

}  // namespace firetrack::workflow
