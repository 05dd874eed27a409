#include "optimizer/fitness_problem.hpp"

#include <stdexcept>

PAGMO_S11N_PROBLEM_IMPLEMENT(firetrack::optimizer::FitnessProblem)

namespace firetrack::optimizer {

FitnessProblem::FitnessProblem(std::vector<double> lower, std::vector<double> upper,
                               unsigned objectives, std::string name,
                               std::shared_ptr<const FitnessFunction> fitness)
    : lower_(std::move(lower)),
      upper_(std::move(upper)),
      objectives_(objectives),
      name_(std::move(name)),
      fitness_(std::move(fitness)) {
  if (lower_.empty() || lower_.size() != upper_.size()) {
    throw std::invalid_argument("FitnessProblem: bounds must be non-empty and of equal size");
  }
  for (std::size_t i = 0; i < lower_.size(); ++i) {
    if (!(lower_[i] <= upper_[i])) throw std::invalid_argument("FitnessProblem: need lower <= upper");
  }
  if (objectives_ < 1) throw std::invalid_argument("FitnessProblem: need at least one objective");
}

pagmo::vector_double FitnessProblem::fitness(const pagmo::vector_double& x) const {
  if (!fitness_) throw std::logic_error("FitnessProblem: no fitness function attached");
  pagmo::vector_double f = (*fitness_)(x);
  if (f.size() != objectives_) throw std::logic_error("FitnessProblem: wrong number of objectives");
  return f;
}

}  // namespace firetrack::optimizer
