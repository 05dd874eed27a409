#include "optimizer/thread_evaluator.hpp"

#include <stdexcept>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "optimizer/fitness_problem.hpp"

PAGMO_S11N_BFE_IMPLEMENT(firetrack::optimizer::ThreadEvaluator)

namespace firetrack::optimizer {

pagmo::vector_double ThreadEvaluator::operator()(const pagmo::problem& p,
                                                 const pagmo::vector_double& dvs) const {
  const FitnessProblem* udp = p.extract<FitnessProblem>();
  if (udp == nullptr) throw std::invalid_argument("ThreadEvaluator: needs a FitnessProblem");
  const std::size_t dim = p.get_nx();
  const std::size_t nobj = p.get_nf();
  if (dim == 0 || dvs.size() % dim != 0) throw std::invalid_argument("ThreadEvaluator: bad batch size");
  const std::size_t n = dvs.size() / dim;
  pagmo::vector_double fvs(n * nobj);
  auto evaluate = [&](std::size_t i) {
    const pagmo::vector_double x(dvs.begin() + i * dim, dvs.begin() + (i + 1) * dim);
    const pagmo::vector_double f = udp->fitness(x);
    std::copy(f.begin(), f.end(), fvs.begin() + i * nobj);  // placed by index
  };
  const unsigned threads = threads_ > 0 ? threads_ : std::max(1u, std::thread::hardware_concurrency());
  // Always inside an arena of `threads`, so that parallel work inside the fitness function
  // (scenarios of one chromosome) is bounded by it too.
  tbb::task_arena arena(static_cast<int>(threads));
  arena.execute([&] {
    // One individual per task: evaluations are long and of uneven cost; a fitness function
    // may split its own work further (sim::EvaluateMean runs its scenarios as tasks).
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) evaluate(i);
                      },
                      tbb::simple_partitioner());
  });
  return fvs;
}

}  // namespace firetrack::optimizer
