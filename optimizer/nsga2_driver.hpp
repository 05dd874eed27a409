#pragma once
// NSGA-II one generation per call, with its whole state (algorithm with its RNG, population,
// per-generation records) serialisable, so that a killed run resumes bit-identically
// (docs/design.md section 11). No I/O: the caller writes and reads the checkpoint text.
//
// The state is written in firetrack's own line-oriented text (optimizer/checkpoint_text.hpp,
// docs/optimizer.md "The checkpoint file"), never as an archive that a library parses: the
// reader checks every field of it, and only then rebuilds pagmo's objects from the checked
// values (through a Boost archive that it writes itself and pagmo loads), so that no input
// can make the reader die by a signal.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>

#include "optimizer/checkpoint_text.hpp"
#include "optimizer/fitness_problem.hpp"
#include "optimizer/nsga2_settings.hpp"

namespace firetrack::optimizer {

/// The lines of a checkpoint body (1-based) on which Nsga2Driver::Deserialize read each part;
/// 0 for a driver that was not read from a body.
struct CheckpointLines {
  int fingerprint = 0;
  int generation = 0;
  int algorithm = 0;         // "nsga2": its settings
  int algorithm_engine = 0;  // "nsga2_engine"
  int problem = 0;           // "problem": name, genes, objectives, fevals
  int lower = 0, upper = 0;  // the bounds
  int population = 0;        // "population": size and seed
  int population_engine = 0;
  int first_individual = 0;  // individual i is on first_individual + i
  int records = 0;           // "records N"; record g is on records + 1 + g

  int individual(std::size_t i) const { return first_individual + static_cast<int>(i); }
  int record(std::size_t g) const { return records + 1 + static_cast<int>(g); }
};

class Nsga2Driver {
 public:
  /// Evaluates a seeded initial population (generation 0), each batch through the problem's
  /// batch fitness: random individuals drawn from the seed, then the `initial` decision
  /// vectors, to the population size.
  /// Throws std::invalid_argument for settings pagmo's nsga2 rejects, a problem of fewer
  /// than two objectives, or if `initial` does not leave room for at least one random
  /// individual.
  Nsga2Driver(const FitnessProblem& problem, const Nsga2Settings& settings, std::string fingerprint,
              const std::vector<std::vector<double>>& initial = {});

  /// Restores a driver from Serialize() text, with `fitness` attached to its problem (or
  /// none yet: Attach it before Evolve). Throws CheckpointError, naming the line, for the
  /// first field that is not as Serialize writes it: a missing, extra or reordered line or
  /// token, a number in another spelling or out of its range (NSGA-II's probabilities and
  /// distribution indices in pagmo's ranges, seeds below 2^32, a random engine of 624 words
  /// below 2^32 and an index <= 624), a count that its lines do not match, a non-finite
  /// number, bounds with lower >= upper, a population that is not a multiple of 4 of at
  /// least 8, a gene outside the bounds. Memory is taken only for items that are in the
  /// text, and no library parses the text.
  static Nsga2Driver Deserialize(const std::string& text, std::shared_ptr<const BatchFitness> fitness = nullptr);

  /// Throws CheckpointError, naming the line, if the algorithm is not a one-generation nsga2
  /// of `settings` (its random engine's state aside) or the population is of another size or
  /// seed.
  void Validate(const Nsga2Settings& settings) const;

  /// Attaches (or replaces) the problem's fitness function.
  void Attach(std::shared_ptr<const BatchFitness> fitness);

  /// Evolves one generation.
  void Evolve();
  /// The whole state as firetrack's checkpoint text (docs/optimizer.md): every bit of it,
  /// doubles as the hex digits of their bits, one spelling for each value, so that
  /// Serialize(Deserialize(text)) == text.
  std::string Serialize() const;

  int generation() const { return generation_; }
  const pagmo::population& population() const { return population_; }
  const pagmo::nsga2& algorithm() const { return algorithm_; }
  /// Fitness evaluations so far, the initial population included.
  std::uint64_t evaluations() const { return population_.get_problem().get_fevals(); }
  /// What the run is (experiment and settings); a resume must present the same.
  const std::string& fingerprint() const { return fingerprint_; }
  /// Free per-generation records of the caller (e.g. hypervolume), kept in the checkpoint.
  std::vector<std::vector<double>>& records() { return records_; }
  const std::vector<std::vector<double>>& records() const { return records_; }
  /// Where Deserialize read each part (for messages that name the line of a bad field).
  const CheckpointLines& lines() const { return lines_; }

 private:
  Nsga2Driver() = default;

  pagmo::nsga2 algorithm_;
  pagmo::population population_;
  int generation_ = 0;
  std::string fingerprint_;
  std::vector<std::vector<double>> records_;
  Nsga2Settings settings_;  // those algorithm_ and population_ were made (or read) with
  CheckpointLines lines_;
};

}  // namespace firetrack::optimizer
