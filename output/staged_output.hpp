#pragma once
// Output directories (docs/design.md section 13, docs/outputs.md "Output directories").
//
// A one-shot command (simulate, evaluate, calibrate, reproduce) builds its files in a
// staging directory and moves them into --out at the end, so that --out holds the complete
// set of files or none of them: on a failure (a full disk, a run error) the staging
// directory is removed and --out is as it was. The staging directory is created when the
// command starts, before any run, so an --out that cannot be written is refused at once.
//
// A resumable command (evolve) keeps its checkpoint in --out itself: it checks --out the
// same way (CheckWritableDirectory), writes each artifact atomically, and writes a `done`
// marker last, which says the set is complete.

#include <filesystem>
#include <string>
#include <vector>

#include "output/signal_cleanup.hpp"

namespace firetrack::output {

class StagedOutput {
 public:
  /// Checks `out` (`key` names the option in messages) and creates the staging directory:
  /// `<out>/.firetrack-staging-PID-XXXXXX` when `out` is an existing directory, else
  /// `<parent>/.<name>.firetrack-staging-PID-XXXXXX` (the missing parents are created, and
  /// removed again if nothing is committed). First it removes what killed runs left in and
  /// beside `out` (RemoveLeftovers); the staging directory and the parents it creates are
  /// registered for removal on a stop signal until Commit (output/signal_cleanup.hpp). Throws
  /// core::InputError(out, 0, key, ...) when `out` is empty, exists and is not a
  /// directory, or cannot be created or written.
  explicit StagedOutput(const std::string& out, std::string key = "--out");
  /// Removes the staging directory (and the parents it created) unless committed.
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where the files go until Commit.
  const std::filesystem::path& dir() const { return stage_; }
  /// The final directory.
  const std::filesystem::path& out() const { return out_; }

  /// Moves the staged files into `out`: the staging directory is renamed to `out` when
  /// `out` did not exist; else each staged file is renamed over its namesake in `out`
  /// (subdirectories merged the same way), which needs no space. Files of an earlier run
  /// that this run did not write stay. Returns the files moved, as named in `out`, sorted.
  /// Throws core::RunError naming the file.
  std::vector<std::filesystem::path> Commit();

 private:
  std::filesystem::path out_;
  std::filesystem::path stage_;
  std::vector<std::filesystem::path> created_parents_;  // outermost first
  std::vector<SignalCleanup> cleanups_;                  // the parents created, then the staging directory
  bool out_existed_ = false;
  bool committed_ = false;
};

/// Makes `dir` (and its missing parents) and checks that a file can be created in it.
/// Throws core::InputError(dir, 0, key, ...) otherwise. For resumable commands.
void CheckWritableDirectory(const std::string& dir, const std::string& key = "--out");

}  // namespace firetrack::output
