#include "optimizer/nsga2_driver.hpp"

#include <sstream>
#include <stdexcept>

#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/s11n.hpp>

#include <pagmo/batch_evaluators/member_bfe.hpp>

namespace firetrack::optimizer {

namespace {
constexpr unsigned kGenerationsPerCall = 1;  // one generation per evolve() call, checkpointed
}  // namespace

Nsga2Driver::Nsga2Driver(const FitnessProblem& problem, const Nsga2Settings& s, std::string fingerprint,
                         const std::vector<std::vector<double>>& initial)
    : algorithm_(kGenerationsPerCall, s.crossover_probability, s.eta_c, s.mutation_probability, s.eta_m,
                 s.seed),
      fingerprint_(std::move(fingerprint)) {
  if (s.population < 8 || s.population % 4 != 0) {
    throw std::invalid_argument("Nsga2Driver: population must be a multiple of 4 and >= 8, got " +
                                std::to_string(s.population));
  }
  if (initial.size() >= s.population) {
    throw std::invalid_argument("Nsga2Driver: at most population - 1 initial individuals");
  }
  // Every batch goes to the problem's batch_fitness in one call (member_bfe).
  const pagmo::bfe evaluator{pagmo::member_bfe{}};
  algorithm_.set_bfe(evaluator);
  // Random individuals drawn from the seed, evaluated in one batch, then the given ones
  // (evaluated one by one: a batch of one each; there are few).
  population_ = pagmo::population(pagmo::problem(problem), evaluator, s.population - initial.size(), s.seed);
  for (const std::vector<double>& x : initial) population_.push_back(x);
}

Nsga2Driver Nsga2Driver::Deserialize(const std::string& text, std::shared_ptr<const BatchFitness> fitness) {
  Nsga2Driver d;
  try {
    std::istringstream in(text);
    boost::archive::text_iarchive ar(in);
    ar >> d.algorithm_ >> d.population_ >> d.generation_ >> d.fingerprint_ >> d.records_;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("unreadable checkpoint: ") + e.what());
  }
  FitnessProblem* udp = d.population_.get_problem().extract<FitnessProblem>();
  if (udp == nullptr) throw std::runtime_error("unreadable checkpoint: not a firetrack problem");
  udp->Attach(std::move(fitness));
  d.algorithm_.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
  return d;
}

void Nsga2Driver::Evolve() {
  population_ = algorithm_.evolve(population_);
  ++generation_;
}

std::string Nsga2Driver::Serialize() const {
  std::ostringstream out;
  {
    boost::archive::text_oarchive ar(out);
    ar << algorithm_ << population_ << generation_ << fingerprint_ << records_;
  }
  return out.str();
}

}  // namespace firetrack::optimizer
