#pragma once
// A pagmo user-defined problem around a batch fitness function (docs/design.md section 11): pagmo's
// NSGA-II hands every generation's offspring to pagmo::member_bfe, which calls the problem's
// batch_fitness once, so the whole generation becomes one batch of the batch seam.

#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <boost/serialization/split_member.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>

namespace firetrack::optimizer {

/// Decision vectors -> objective vectors (all minimised), result i for vector i. Must be
/// deterministic: the same vectors give the same bits however the batch is run.
using BatchFitness = std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>&)>;

/// Bounds, objective count and a batch fitness function. Only the bounds, the objective count
/// and the name are serialised; after loading a checkpoint the function is attached again.
class FitnessProblem {
 public:
  FitnessProblem() = default;
  /// Throws std::invalid_argument if the bounds differ in size, are empty or lo > hi.
  FitnessProblem(std::vector<double> lower, std::vector<double> upper, unsigned objectives,
                 std::string name, std::shared_ptr<const BatchFitness> fitness);

  // pagmo's problem interface.
  /// One decision vector, as a batch of one.
  pagmo::vector_double fitness(const pagmo::vector_double& x) const;
  /// n decision vectors back to back -> n fitness vectors back to back, in one call of the
  /// batch function. pagmo's bfe wrapper counts the evaluations.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const;
  bool has_batch_fitness() const { return true; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower_, upper_}; }
  pagmo::vector_double::size_type get_nobj() const { return objectives_; }
  std::string get_name() const { return name_; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }

  /// Attaches (or replaces) the fitness function, e.g. after loading a checkpoint.
  void Attach(std::shared_ptr<const BatchFitness> fitness) { fitness_ = std::move(fitness); }

  template <typename Archive>
  void save(Archive& ar, unsigned /*version*/) const {
    ar << lower_ << upper_ << objectives_ << name_;
  }
  /// Never throws: Boost 1.74 leaks an object it loads through a pointer (pagmo's problem
  /// holds this one so) when loading the object's members throws. A damaged archive leaves
  /// the bounds empty here, which pagmo and Nsga2Driver::Validate refuse, and the stream's
  /// error makes the archive's next read throw, outside this object.
  template <typename Archive>
  void load(Archive& ar, unsigned /*version*/) {
    try {
      ar >> lower_ >> upper_ >> objectives_ >> name_;
    } catch (const std::exception&) {
      lower_.clear();
      upper_.clear();
    }
  }
  BOOST_SERIALIZATION_SPLIT_MEMBER()

 private:
  std::vector<double> lower_, upper_;
  unsigned objectives_ = 2;
  std::string name_ = "firetrack";
  std::shared_ptr<const BatchFitness> fitness_;  // not serialised
};

}  // namespace firetrack::optimizer

PAGMO_S11N_PROBLEM_EXPORT_KEY(firetrack::optimizer::FitnessProblem)
