#include "optimizer/fitness_problem.hpp"

#include <stdexcept>

PAGMO_S11N_PROBLEM_IMPLEMENT(firetrack::optimizer::FitnessProblem)

namespace firetrack::optimizer {

FitnessProblem::FitnessProblem(std::vector<double> lower, std::vector<double> upper,
                               unsigned objectives, std::string name,
                               std::shared_ptr<const BatchFitness> fitness)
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
  return batch_fitness(x);
}

pagmo::vector_double FitnessProblem::batch_fitness(const pagmo::vector_double& dvs) const {
  if (!fitness_) throw std::logic_error("FitnessProblem: no fitness function attached");
  const std::size_t dim = lower_.size();
  if (dvs.size() % dim != 0) throw std::invalid_argument("FitnessProblem: bad batch size");
  std::vector<std::vector<double>> batch;
  for (std::size_t i = 0; i < dvs.size(); i += dim) batch.emplace_back(dvs.begin() + i, dvs.begin() + i + dim);
  const std::vector<std::vector<double>> f = (*fitness_)(batch);
  if (f.size() != batch.size()) throw std::logic_error("FitnessProblem: wrong number of fitness vectors");
  pagmo::vector_double out;
  out.reserve(f.size() * objectives_);
  for (const std::vector<double>& fi : f) {
    if (fi.size() != objectives_) throw std::logic_error("FitnessProblem: wrong number of objectives");
    out.insert(out.end(), fi.begin(), fi.end());  // placed by index
  }
  return out;
}

}  // namespace firetrack::optimizer
