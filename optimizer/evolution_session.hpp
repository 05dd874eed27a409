#pragma once
// An NSGA-II evolution as a session (docs/design.md section 11): generation 0, then one generation
// per call, each recorded and checkpointed, so that a run killed anywhere resumes with the
// bits of an uninterrupted one. The session owns the fingerprint (what makes two runs the
// same), the checkpoint's format and the resume checks; where the checkpoint lives is the
// caller's (a CheckpointStore), and so is what a fitness evaluation is (a BatchFitness).

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/gains.hpp"
#include "optimizer/fitness_problem.hpp"
#include "optimizer/nsga2_driver.hpp"

namespace firetrack::optimizer {

/// One individual: its gains and its two objectives, both maximised.
struct Individual {
  core::Gains gains;
  double coverage = 0.0;          // mean FC over the training scenarios
  double energy_remaining = 0.0;  // mean RE over the training scenarios
};

/// One row of generations.csv.
struct GenerationRow {
  int generation = 0;
  unsigned long long evaluations = 0;  // fitness evaluations so far, initial population included
  double hypervolume = 0.0;            // of the front in (FC, RE) against (0, 0)
  double best_coverage = 0.0;          // highest FC in the population
  double best_energy = 0.0;            // highest RE in the population
  double wall_s = 0.0;                 // wall time since the run began, resumes included
};

/// Where a session keeps its checkpoint.
class CheckpointStore {
 public:
  virtual ~CheckpointStore() = default;
  /// The stored checkpoint, or nullopt when there is none.
  virtual std::optional<std::string> Load() const = 0;
  /// Replaces the stored checkpoint, atomically: a crash leaves the old one or the new one.
  virtual void Save(const std::string& text) = 0;
  /// Where it is, for messages.
  virtual std::string label() const = 0;
};

struct EvolutionSettings {
  Nsga2Settings nsga2;
  int generations = 20;                    // generations to reach, >= 1
  std::vector<core::Gains> initial;        // placed in the initial population (a warm start)
  std::vector<std::string> initial_names;  // their names, for the fingerprint
  std::string problem;  // what a fitness evaluation is ("experiment=...;train=...;uavs=...;
                        // steps=...;dt=..."): the first part of the fingerprint
};

/// A stored checkpoint, read and checked (EvolutionSession::ReadCheckpoint), not yet resumed.
struct CheckedCheckpoint {
  std::unique_ptr<Nsga2Driver> driver;  // no fitness attached yet
  std::vector<GenerationRow> rows;      // one per generation, generation 0 first
};

class EvolutionSession {
 public:
  /// A new run: evaluates generation 0 and checkpoints it. Throws std::invalid_argument for
  /// settings NSGA-II cannot run.
  static EvolutionSession Start(const EvolutionSettings& settings, BatchFitness fitness, CheckpointStore& store);
  /// Reads the checkpoint `store` holds and checks it for a resume under `settings`, without
  /// evaluating anything (so a caller can refuse a resume before any work). Throws
  /// core::InputError (the store's label, key "--resume") when there is no checkpoint, or it
  /// is refused by ParseCheckpoint.
  static CheckedCheckpoint ReadCheckpoint(const EvolutionSettings& settings, const CheckpointStore& store);
  /// The checkpoint text `text` (labelled `label` in messages) checked for a resume under
  /// `settings`. Throws core::InputError(label, line, "--resume", ...), `line` the file's
  /// line of the bad field, when its envelope is refused (UnsealCheckpoint: old format,
  /// changed, truncated), its body cannot be read (Nsga2Driver::Deserialize), it belongs to
  /// another run (fingerprint), or its state is not one this run could have reached
  /// (Nsga2Driver::Validate; bounds other than core::Gains'; objectives outside [-1, 0];
  /// records that do not match the generation count, the evaluations or the population).
  static CheckedCheckpoint ParseCheckpoint(const std::string& text, const EvolutionSettings& settings,
                                           const std::string& label);
  /// Continues `checkpoint` (from ReadCheckpoint with the same settings and store) up to
  /// settings.generations (which may exceed the stored run's), with `fitness`.
  static EvolutionSession Resume(const EvolutionSettings& settings, BatchFitness fitness, CheckpointStore& store,
                                 CheckedCheckpoint checkpoint);
  /// ReadCheckpoint, then Resume.
  static EvolutionSession Resume(const EvolutionSettings& settings, BatchFitness fitness, CheckpointStore& store) {
    return Resume(settings, std::move(fitness), store, ReadCheckpoint(settings, store));
  }

  /// Evolves one generation, records it and checkpoints; returns its row.
  const GenerationRow& Evolve();
  /// Evolves until settings.generations, calling `after` once now and after every generation.
  void Run(const std::function<void(const EvolutionSession&)>& after = {});

  bool done() const { return generation() >= settings_.generations; }
  int generation() const { return driver_->generation(); }
  int target_generations() const { return settings_.generations; }
  std::uint64_t evaluations() const { return driver_->evaluations(); }
  /// One row per generation, generation 0 first, earlier invocations of a resumed run included.
  const std::vector<GenerationRow>& generations() const { return rows_; }
  /// Seconds spent in this invocation's evaluations and bookkeeping.
  double elapsed_s() const;
  /// What makes two runs the same; a resume must present the same.
  const std::string& fingerprint() const { return driver_->fingerprint(); }

  /// The current population in pagmo's order.
  std::vector<Individual> Population() const;
  /// Its non-dominated members, ascending FC (optimizer::NonDominated).
  std::vector<Individual> Front() const;
  /// Index into Front() of the balanced member (optimizer::BalancedIndex).
  int BalancedIndex() const;

 private:
  EvolutionSession(const EvolutionSettings& settings, std::unique_ptr<Nsga2Driver> driver, CheckpointStore& store);
  void Record();  // appends this generation's row, to the checkpoint too, and saves it

  EvolutionSettings settings_;
  std::unique_ptr<Nsga2Driver> driver_;
  CheckpointStore* store_;
  std::vector<GenerationRow> rows_;
  std::chrono::steady_clock::time_point started_;
  double wall_before_s_ = 0.0;  // wall time of earlier invocations of a resumed run
};

/// The fingerprint of a run: settings.problem, then NSGA-II's settings and the initial names.
std::string Fingerprint(const EvolutionSettings& settings);

}  // namespace firetrack::optimizer
