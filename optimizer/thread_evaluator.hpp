#pragma once
// A pagmo batch fitness evaluator on a TBB thread pool: every decision vector of a batch is
// evaluated independently and its fitness placed at its own index, so the result does not
// depend on the thread count (DESIGN section 11).

#include <pagmo/bfe.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <pagmo/types.hpp>

namespace firetrack::optimizer {

class ThreadEvaluator {
 public:
  /// `threads` workers; 0 means one per hardware thread.
  explicit ThreadEvaluator(unsigned threads = 0) : threads_(threads) {}

  /// pagmo's batch evaluation: dvs holds n decision vectors back to back; returns n
  /// fitness vectors back to back. Calls the problem's user-defined fitness directly, so
  /// that only pagmo's bfe wrapper counts the evaluations.
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const;

  std::string get_name() const { return "firetrack thread evaluator"; }
  unsigned threads() const { return threads_; }
  void set_threads(unsigned threads) { threads_ = threads; }

  template <typename Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar & threads_;
  }

 private:
  unsigned threads_;
};

}  // namespace firetrack::optimizer

PAGMO_S11N_BFE_EXPORT_KEY(firetrack::optimizer::ThreadEvaluator)
