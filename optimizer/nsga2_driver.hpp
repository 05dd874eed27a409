#pragma once
// NSGA-II one generation per call, with its whole state (algorithm with its RNG, population,
// per-generation records) serialisable, so that a killed run resumes bit-identically
// (docs/design.md section 11). No I/O: the caller writes and reads the checkpoint text.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>

#include "optimizer/fitness_problem.hpp"

namespace firetrack::optimizer {

struct Nsga2Settings {
  unsigned population = 20;              // a multiple of 4, >= 8 (pagmo's nsga2)
  double crossover_probability = 0.95;   // [0, 1)
  double eta_c = 10.0;                   // SBX distribution index, [1, 100]
  double mutation_probability = 0.05;    // [0, 1]
  double eta_m = 50.0;                   // polynomial mutation distribution index, [1, 100]
  unsigned seed = 1;                     // seeds both the population and the algorithm
};

class Nsga2Driver {
 public:
  /// Evaluates a seeded initial population (generation 0), each batch through the problem's
  /// batch fitness: random individuals drawn from the seed, then the `initial` decision
  /// vectors, to the population size.
  /// Throws std::invalid_argument for settings pagmo's nsga2 rejects, or if `initial` does
  /// not leave room for at least one random individual.
  Nsga2Driver(const FitnessProblem& problem, const Nsga2Settings& settings, std::string fingerprint,
              const std::vector<std::vector<double>>& initial = {});

  /// Restores a driver from Serialize() text, with `fitness` attached to its problem (or
  /// none yet: Attach it before Evolve). Throws std::runtime_error on unreadable text: one
  /// that is not such an archive, ends early, or holds a count or length larger than the
  /// text itself (so a damaged length field cannot ask for gigabytes); the message never
  /// quotes a library's exception text alone.
  static Nsga2Driver Deserialize(const std::string& text, std::shared_ptr<const BatchFitness> fitness = nullptr);

  /// Throws std::runtime_error naming the first way a deserialized state is not one that
  /// Nsga2Driver(problem, settings, ...) and Evolve() calls produce: an algorithm other than
  /// a one-generation nsga2 of `settings` (its random engine's state aside), a population of
  /// another size, a problem whose cached dimensions or bounds differ from its own, genes
  /// outside the bounds or non-finite, fitness vectors of another length or non-finite.
  void Validate(const Nsga2Settings& settings) const;

  /// Attaches (or replaces) the problem's fitness function.
  void Attach(std::shared_ptr<const BatchFitness> fitness);

  /// Evolves one generation.
  void Evolve();
  /// The whole state as portable text (a Boost text archive: doubles round-trip exactly).
  std::string Serialize() const;

  int generation() const { return generation_; }
  const pagmo::population& population() const { return population_; }
  /// Fitness evaluations so far, the initial population included.
  std::uint64_t evaluations() const { return population_.get_problem().get_fevals(); }
  /// What the run is (experiment and settings); a resume must present the same.
  const std::string& fingerprint() const { return fingerprint_; }
  /// Free per-generation records of the caller (e.g. hypervolume), kept in the checkpoint.
  std::vector<std::vector<double>>& records() { return records_; }
  const std::vector<std::vector<double>>& records() const { return records_; }

 private:
  Nsga2Driver() = default;

  pagmo::nsga2 algorithm_;
  pagmo::population population_;
  int generation_ = 0;
  std::string fingerprint_;
  std::vector<std::vector<double>> records_;
};

}  // namespace firetrack::optimizer
