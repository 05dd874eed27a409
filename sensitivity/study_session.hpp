#pragma once
// A study's points run in blocks of rows with a checkpoint after each block (docs/design.md
// sections 16 and 17), so that a killed study resumes where it stopped and finishes with
// the same bits, on any thread or rank count: a row's outputs depend on its values alone.
// The session sees the simulation only through a function (rows -> outputs); where the
// checkpoint text goes is the caller's (a StudyStore).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace firetrack::sensitivity {

/// The outputs of one row: per output the mean over its runs and their replicate standard
/// deviation (NaN when unknown), and the runs that failed.
struct RowOutputs {
  std::vector<double> mean;
  std::vector<double> std;
  int failed_runs = 0;
};

/// Rows (one value per factor, NaN: the base value) -> their outputs, by index.
using RowsFunction = std::function<std::vector<RowOutputs>(const std::vector<std::vector<double>>& rows)>;

/// Where the checkpoint lives.
class StudyStore {
 public:
  virtual ~StudyStore() = default;
  /// Replaces the stored checkpoint, atomically.
  virtual void Save(const std::string& text) = 0;
  /// The stored checkpoint's text, or nullopt when there is none.
  virtual std::optional<std::string> Load() const = 0;
  /// The name errors give the checkpoint ("out/checkpoint.txt").
  virtual std::string label() const = 0;
};

class StudySession {
 public:
  /// `fingerprint` names everything the rows' outputs depend on (the study's problem,
  /// design and base point, as text); a checkpoint of another fingerprint is refused.
  /// `rows` is the design to run; `outputs` the number of outputs per row; `block_rows` the
  /// rows run between checkpoints (>= 1).
  StudySession(std::string fingerprint, std::vector<std::vector<double>> rows, std::size_t outputs,
               std::size_t block_rows);

  /// Continues from the checkpoint in `store`. Throws core::InputError(store.label(), ...)
  /// when there is none, it is damaged (core::UnsealText), or it belongs to another study
  /// (another fingerprint, design size or output count).
  void Resume(const StudyStore& store);

  /// The most runs a row can have failed (its jobs); a checkpoint row claiming more is
  /// refused by Resume. Default: no bound.
  void set_max_failed_runs(int runs) { max_failed_runs_ = runs; }

  /// A fingerprint this study had before a change that keeps the design (an output renamed);
  /// Resume refuses a checkpoint of it with `why` rather than as another study's.
  void add_former_fingerprint(std::string fingerprint, std::string why) {
    former_.emplace_back(std::move(fingerprint), std::move(why));
  }

  /// The values each output can take, [lo, hi] (one pair per output); a checkpoint row with a
  /// mean outside (NaN aside: a failed run), or a standard deviation negative or wider than
  /// hi - lo, is refused by Resume. Default: no bound.
  void set_output_domains(std::vector<std::pair<double, double>> domains);

  /// After Resume: evaluates again up to `count` of the resumed rows (the first, the last and
  /// evenly between) and throws core::InputError(label, 0, "--resume", ...) unless each gives
  /// the bits the checkpoint holds. The outputs are deterministic, so an edited checkpoint
  /// whose seal was recomputed, or one of another build, shows; it costs `count` rows' runs.
  void VerifyResumed(const RowsFunction& evaluate, const std::string& label, std::size_t count = 3) const;

  /// Runs the rows not yet done, block by block; after each block saves the checkpoint and
  /// calls `after_block`.
  void Run(const RowsFunction& evaluate, StudyStore& store, const std::function<void(const StudySession&)>& after_block = {});

  std::size_t rows_done() const { return done_; }
  std::size_t row_count() const { return rows_.size(); }
  const std::vector<RowOutputs>& outputs() const { return outputs_; }  // rows_done() entries

  /// The checkpoint text of the rows done so far (sealed).
  std::string Checkpoint() const;

 private:
  std::string fingerprint_;
  std::vector<std::vector<double>> rows_;
  std::vector<std::pair<std::string, std::string>> former_;  // (fingerprint, why) of add_former_fingerprint
  std::size_t output_count_;
  std::size_t block_rows_;
  std::size_t done_ = 0;
  int max_failed_runs_ = -1;  // < 0: no bound
  std::vector<std::pair<double, double>> domains_;  // empty: no bound
  std::vector<RowOutputs> outputs_;
};

}  // namespace firetrack::sensitivity
